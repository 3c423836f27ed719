//! Bad input exits 2 with one error line naming the file and the place at fault (a usage
//! error: clap's short block under it, its possible values and usage), without a panic,
//! and leaves an existing output file untouched.

use std::path::Path;

use crate::util::{boresight, fixture};

/// Runs `args` with `-o OUT` where OUT already exists; checks exit 2, one error on stderr
/// (its first line; clap's block at most 8 lines) containing every `needles`, and OUT
/// unchanged.
fn fails(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out.csv");
    std::fs::write(&out, "precious\n").expect("write");
    let assert = boresight().args(args).arg("-o").arg(&out).assert().code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    let lines: Vec<&str> = stderr.trim_end().lines().collect();
    assert!(lines[0].starts_with("boresight: error: "), "{stderr}");
    assert_eq!(
        lines.iter().filter(|l| l.contains("error:")).count(),
        1,
        "one error: {stderr}"
    );
    let usage = stderr.contains("For more information, try '--help'.");
    assert!(lines.len() == 1 || (usage && lines.len() <= 8), "{stderr}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{stderr}"
    );
    for n in needles {
        assert!(stderr.contains(n), "{n:?} not in {stderr:?}");
    }
    assert_eq!(
        std::fs::read_to_string(&out).expect("still there"),
        "precious\n"
    );
    let leftovers: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left behind");
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.display().to_string()
}

#[test]
fn bad_inputs_name_the_fault() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let empty = write(d, "empty.csv", "");
    fails(&["trajectory", &empty], &["empty.csv", "empty"]);
    let short = write(d, "short.csv", "md,inc,azi\n0,0,0\n10,1\n");
    fails(&["trajectory", &short], &["short.csv", "line 3"]);
    let garbage = write(d, "garbage.csv", "md,inc,azi\n0,0,0\n10,x1,2\n");
    fails(
        &["trajectory", &garbage],
        &["garbage.csv", "line 3", "inc", "x1"],
    );
    let xml = write(
        d,
        "bad.xml",
        "<trajectorys>\n <trajectory>\n  <trajectoryStation>\n   <md uom=\"m\">10</md>\n   <incl uom=\"dega\">n/a</incl>\n",
    );
    fails(
        &["trajectory", &xml],
        &["bad.xml", "line 5", "<incl>", "n/a"],
    );
    let cut = write(d, "cut.xml", "<trajectorys>\n <trajectory>\n");
    fails(
        &["trajectory", &cut],
        &["cut.xml", "ends inside an element"],
    );
    let missing = write(d, "missing.csv", "md,inclination\n0,0\n");
    fails(&["trajectory", &missing], &["missing.csv", "azi"]);
    let inc = write(d, "inc.csv", "md,inc,azi\n0,0,0\n10,190,0\n");
    fails(&["trajectory", &inc], &["inc.csv", "line 3", "190"]);
    let order = write(d, "order.csv", "md,inc,azi\n0,0,0\n10,1,0\n5,1,0\n");
    fails(
        &["trajectory", &order],
        &["order.csv", "line 4", "does not increase"],
    );
    let rev = write(d, "rev.csv", "md,inc,azi\n0,90,0\n10,90,180\n");
    fails(&["trajectory", &rev], &["rev.csv", "line 3", "180"]);
    let raw_bad = write(
        d,
        "raw.csv",
        "md,gx,gy,gz,bx,by,bz\n100,0,0,1,20000,0,40000\n130,0,0,1,abc,0,40000\n",
    );
    fails(&["solve", &raw_bad], &["raw.csv", "line 3", "bx", "abc"]);
    let raw_cols = write(d, "rawcols.csv", "md,gx,gy,gz,bx,by\n100,0,0,1,20000,0\n");
    fails(&["solve", &raw_cols], &["rawcols.csv", "bz"]);
    let toml = write(d, "probe.toml", "[magnetometer]\nbeta3 = 1.0\n");
    fails(
        &[
            "solve",
            &fixture("solve/stations.csv"),
            "--calibration",
            &toml,
        ],
        &["probe.toml", "beta3", "line 2"],
    );
    let nan_toml = write(d, "nan.toml", "[accelerometer]\nbias = [0.0, nan, 0.0]\n");
    fails(
        &[
            "solve",
            &fixture("solve/stations.csv"),
            "--calibration",
            &nan_toml,
        ],
        &["nan.toml", "accelerometer.bias"],
    );
    fails(
        &[
            "solve",
            &fixture("solve/stations.csv"),
            "--declination",
            "abc",
        ],
        &["--declination", "abc"],
    );
    fails(
        &[
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "--at",
            "1e9",
        ],
        &["--at", "outside"],
    );
    fails(
        &[
            "solve",
            &fixture("solve/stations.csv"),
            "--site",
            "95,0",
            "--date",
            "2026-01-01",
        ],
        &["latitude"],
    );
    fails(&["solve", "/no/such/file.csv"], &["/no/such/file.csv"]);
}

#[test]
fn unknown_output_extension_is_refused() {
    boresight()
        .args([
            "trajectory",
            &fixture("reference/iscwsa1_mwd_rev5_wellpath_cov.csv"),
            "-o",
            "out.xlsx",
        ])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("out.xlsx"));
}

/// Bad logs through `process`: exit 2, one line naming the file and the place at fault.
#[test]
fn bad_logs_name_the_fault() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let good = std::fs::read(crate::util::fixtures().join("logs/demo_json.mcap")).expect("log");
    let empty = write(d, "empty.mcap", "");
    fails(&["process", &empty], &["empty.mcap", "empty"]);
    let not_mcap = write(d, "zip.mcap", "PK\u{3}\u{4} not an mcap");
    fails(&["process", &not_mcap], &["zip.mcap", "not a probe log"]);
    // Cut inside the header records, before any channel: no accelerometer channel.
    let cut = d.join("cut.mcap");
    std::fs::write(&cut, &good[..40]).expect("write");
    fails(
        &["process", &cut.display().to_string()],
        &["cut.mcap", "accelerometer"],
    );
    // A damaged chunk in the middle of the log (broken JSON on one topic is in the
    // reader's tests, on an uncompressed log).
    let mut broken = good.clone();
    let at = broken.len() / 2;
    broken[at] ^= 0x5a;
    let broken_path = d.join("broken.mcap");
    std::fs::write(&broken_path, &broken).expect("write");
    // The chunk is compressed: the flip shows up as a decompression or CRC error.
    let assert = boresight()
        .arg("process")
        .arg(&broken_path)
        .args(["-o", "-"])
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("broken.mcap") && stderr.contains("byte"),
        "{stderr}"
    );
    // A garbage field and a short row in a CSV log.
    let garbage = write(
        d,
        "g.csv",
        "time_s,gx,gy,gz,bx,by,bz,md_m\n0,0,0,1,1,2,3,100\n0.1,0,zz,1,1,2,3,100\n",
    );
    fails(&["process", &garbage], &["g.csv", "line 3", "gy", "zz"]);
    let short = write(d, "s.csv", "time_s,gx,gy,gz,bx,by,bz,md_m\n0,0,0,1,1,2,3\n");
    fails(&["process", &short], &["s.csv", "line 2"]);
    let columns = write(d, "c.csv", "time_s,gx,gy,gz,bx,by\n0,0,0,1,1,2\n");
    fails(&["process", &columns], &["c.csv", "bz"]);
    // A stand run has no depth: process says so.
    let stand = d.join("stand.csv");
    boresight()
        .args([
            "simulate",
            "--stand",
            "3",
            "--stop-seconds",
            "5",
            "--rate",
            "10",
            "-o",
        ])
        .arg(&stand)
        .assert()
        .success();
    fails(
        &["process", &stand.display().to_string()],
        &["stand.csv", "no depth"],
    );
    fails(
        &[
            "process",
            &fixture("logs/demo.csv"),
            "--stations",
            "every:x",
        ],
        &["--stations"],
    );
    fails(
        &["process", &fixture("logs/demo.csv"), "--accel-topic"],
        &["--accel-topic"],
    );
}
