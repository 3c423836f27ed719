//! Writing results: the format from the extension, `-` for CSV on standard output, and
//! never a partial file: a temporary file beside the target is renamed over it at the end.

use std::io::{BufWriter, Write};
use std::path::Path;

use anyhow::{Context, Result};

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
            .context("writing to standard output")?;
        return Ok(());
    }
    let format = Format::from_path(path)?;
    let named = || path.display().to_string();
    let mut tmp = temp_beside(path)?;
    match format {
        Format::Csv | Format::Json => {
            let mut out = BufWriter::with_capacity(1 << 20, tmp.as_file_mut());
            let written = if format == Format::Csv {
                table.write_csv(&mut out, precision)
            } else {
                table.write_json(&mut out, precision)
            };
            written.and_then(|()| out.flush()).with_context(named)?;
        }
        Format::Parquet => table.into_parquet(tmp.as_file_mut()).with_context(named)?,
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
        .with_context(|| {
            format!(
                "{}: cannot create a file in {}",
                path.display(),
                dir.display()
            )
        })
}

/// Writes `bytes` to `path` whole, or not at all.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = temp_beside(path)?;
    tmp.write_all(bytes)
        .with_context(|| path.display().to_string())?;
    persist(tmp, path)
}

/// Renames a finished temporary file over `path`, with the permissions an ordinary new
/// file gets (a temporary file is private), or those of the file it replaces.
pub fn persist(tmp: tempfile::NamedTempFile, path: &Path) -> Result<()> {
    let existing = std::fs::metadata(path).map(|m| m.permissions()).ok();
    tmp.persist(path)
        .map_err(|e| anyhow::anyhow!("{}: {}", path.display(), e.error))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = existing.map_or(0o644, |p| p.mode() & 0o7777);
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode))
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    }
    #[cfg(not(unix))]
    let _ = existing;
    Ok(())
}
