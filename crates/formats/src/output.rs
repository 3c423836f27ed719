//! Writing results: the format from the extension, `-` for CSV on standard output, and
//! never a partial file: a temporary file beside the target is renamed over it at the end.

use std::io::{BufWriter, Write};
use std::path::Path;

use crate::error::{FormatError, Result};
use crate::table::{Format, Table};

/// Writes `table` to `path` (or CSV to standard output for `-`). Takes the table by value:
/// Parquet columns are handed to polars without a copy.
pub fn write_table(table: Table, path: &Path, precision: Option<usize>) -> Result<()> {
    if path == Path::new("-") {
        let stdout = std::io::stdout();
        let mut out = BufWriter::new(stdout.lock());
        table
            .write_csv(&mut out, precision)
            .and_then(|()| out.flush())
            .map_err(|e| FormatError::io("standard output", e))?;
        return Ok(());
    }
    let format = Format::from_path(path)?;
    let mut tmp = temp_beside(path)?;
    match format {
        Format::Csv | Format::Json => {
            let mut out = BufWriter::with_capacity(1 << 20, tmp.as_file_mut());
            let written = if format == Format::Csv {
                table.write_csv(&mut out, precision)
            } else {
                table.write_json(&mut out, precision)
            };
            written
                .and_then(|()| out.flush())
                .map_err(|e| FormatError::io(path, e))?;
        }
        Format::Parquet => table.into_parquet(tmp.as_file_mut(), path)?,
    }
    persist(tmp, path)
}

/// A temporary file in the target's folder (so that the final rename stays on one file
/// system); it disappears if the run fails before [`persist`].
pub fn temp_beside(path: &Path) -> Result<tempfile::NamedTempFile> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    tempfile::Builder::new()
        .prefix(".boresight-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(|e| {
            FormatError::invalid(
                path,
                format!("cannot create a file in {}: {e}", dir.display()),
            )
        })
}

/// Writes `bytes` to `path` whole, or not at all.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = temp_beside(path)?;
    tmp.write_all(bytes).map_err(|e| FormatError::io(path, e))?;
    persist(tmp, path)
}

/// Renames a finished temporary file over `path`, with the permissions an ordinary new
/// file gets (a temporary file is private), or those of the file it replaces.
///
/// A file already at `path` is first renamed aside and removed once the new one is in
/// place: renaming straight over it makes ext4 write the new file out before the rename
/// returns (its safeguard for replace-by-rename), 20-50 ms for a 60 MB table here, which
/// is more than the whole trajectory computation.
pub fn persist(tmp: tempfile::NamedTempFile, path: &Path) -> Result<()> {
    let existing = std::fs::metadata(path).ok();
    let aside = match &existing {
        Some(m) if m.is_file() => {
            let dir = tmp.path().parent().unwrap_or(Path::new(".")); // ok: a file's path
            tempfile::Builder::new()
                .prefix(".boresight-old-")
                .tempfile_in(dir)
                .ok()
                .map(|t| t.into_temp_path())
                .filter(|aside| std::fs::rename(path, aside).is_ok())
        }
        _ => None,
    };
    if let Err(e) = tmp.persist(path) {
        if let Some(aside) = &aside {
            let _ = std::fs::rename(aside, path); // put the old file back
        }
        return Err(FormatError::io(path, e.error));
    }
    if let Some(aside) = aside {
        let _ = aside.close(); // removes the old file
    }
    let existing = existing.map(|m| m.permissions());
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = existing.map_or(0o644, |p| p.mode() & 0o7777);
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode))
            .map_err(|e| FormatError::io(path, e))?;
    }
    #[cfg(not(unix))]
    let _ = existing;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .expect("dir") // ok: test
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn a_file_is_replaced_whole_and_nothing_is_left_beside_it() {
        let dir = tempfile::tempdir().expect("tempdir"); // ok: test
        let path = dir.path().join("out.csv");
        write_bytes(&path, b"first").expect("write"); // ok: test
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600)).expect("chmod"); // ok: test
        }
        write_bytes(&path, b"second").expect("write"); // ok: test
        assert_eq!(std::fs::read(&path).expect("read"), b"second"); // ok: test
        assert_eq!(names(dir.path()), vec!["out.csv".to_string()]);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&path).expect("meta").permissions().mode(); // ok: test
            assert_eq!(mode & 0o777, 0o600);
        }
        // A directory in the way is not moved aside: the rename fails and says so.
        let blocked = dir.path().join("blocked");
        std::fs::create_dir(&blocked).expect("mkdir"); // ok: test
        std::fs::write(blocked.join("inside"), b"x").expect("write"); // ok: test
        assert!(write_bytes(&blocked, b"data").is_err());
        assert!(blocked.join("inside").exists());
        assert_eq!(
            names(dir.path()),
            vec!["blocked".to_string(), "out.csv".to_string()]
        );
    }
}
