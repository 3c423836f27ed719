use std::path::PathBuf;

use boresight_solver::angle::wrap_pi;

/// The repository's fixtures folder.
pub fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// |a − b| in degrees, the short way round (for azimuths and toolfaces).
pub fn angle_diff_deg(a_rad: f64, b_deg: f64) -> f64 {
    wrap_pi(a_rad - b_deg.to_radians()).to_degrees().abs()
}

/// A CSV of numbers with `#` comment lines and one header line.
pub struct NumberTable {
    pub comments: Vec<String>,
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl NumberTable {
    pub fn read(path: &std::path::Path) -> NumberTable {
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        let mut comments = Vec::new();
        let mut header = Vec::new();
        let mut rows = Vec::new();
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            if let Some(c) = line.strip_prefix('#') {
                comments.push(c.trim().to_string());
            } else if header.is_empty() {
                header = line.split(',').map(|s| s.trim().to_string()).collect();
            } else {
                rows.push(
                    line.split(',')
                        .map(|s| s.trim().parse().unwrap_or_else(|e| panic!("{s}: {e}")))
                        .collect(),
                );
            }
        }
        NumberTable {
            comments,
            header,
            rows,
        }
    }

    pub fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }
}
