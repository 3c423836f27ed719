use std::path::{Path, PathBuf};

use assert_cmd::Command;

pub fn boresight() -> Command {
    Command::cargo_bin("boresight").expect("binary built")
}

pub fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

pub fn fixture(rel: &str) -> String {
    fixtures().join(rel).display().to_string()
}

/// A CSV with a header and numeric or text cells; `#` lines skipped.
pub struct Csv {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    pub fn parse(text: &str) -> Csv {
        let mut lines = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.is_empty());
        let header = lines
            .next()
            .expect("header")
            .split(',')
            .map(str::to_string)
            .collect();
        let rows = lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        Csv { header, rows }
    }

    pub fn read(path: &Path) -> Csv {
        Csv::parse(&std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path:?}: {e}")))
    }

    pub fn col(&self, name: &str) -> Vec<f64> {
        let i = self.index(name);
        self.rows
            .iter()
            .map(|r| {
                r[i].parse()
                    .unwrap_or_else(|e| panic!("{name} {}: {e}", r[i]))
            })
            .collect()
    }

    pub fn text(&self, name: &str) -> Vec<String> {
        let i = self.index(name);
        self.rows.iter().map(|r| r[i].clone()).collect()
    }

    fn index(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }
}

/// |a − b| the short way round a 360° circle.
pub fn circular(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// `boresight check A B` with tolerances at the last bits: the two files (any formats)
/// hold the same numbers.
pub fn assert_same_numbers(a: &Path, b: &Path) {
    boresight()
        .arg("check")
        .arg(a)
        .arg(b)
        .args(["--tol-pos", "1e-15", "--tol-angle", "1e-15"])
        .assert()
        .success();
}
