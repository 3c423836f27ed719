//! Files written whole or not at all, that survive a crash: a temporary file beside the
//! target, flushed to disk while it is written and at the end, renamed over the target, and
//! the folder flushed (docs/reference/exit-codes.md).

use std::io::Write;
use std::path::Path;

use crate::error::{FormatError, Result};

/// Bytes handed to the disk while a file is still being written: the final fsync of
/// [`persist`] then waits for the last few MB only, not for the whole file.
const SYNC_EVERY: u64 = 8 << 20;

/// A file writer that has a helper thread flush what has been written so far (fdatasync)
/// every [`SYNC_EVERY`] bytes, so that the disk writes the file while the table is still
/// being encoded. Measured on the 1M-station trajectory (README, Performance): the promise
/// of a file that survives a crash cost 90 ms of a 180 ms run with one fsync at the end.
/// The helper starts with the first [`SYNC_EVERY`] bytes: a small file (a clearance
/// summary) has its one fsync at the end and no thread.
pub(crate) struct EarlySync<'a> {
    file: &'a mut std::fs::File,
    since: u64,
    helper: Helper,
}

/// The flushing thread: not yet started, running (its channel and handle), or not to be
/// had (no second handle or no thread: the file is then flushed once at the end).
enum Helper {
    NotStarted,
    Running(std::sync::mpsc::SyncSender<()>, std::thread::JoinHandle<()>),
    Unavailable,
}

impl<'a> EarlySync<'a> {
    pub(crate) fn new(file: &'a mut std::fs::File) -> Self {
        Self {
            file,
            since: 0,
            helper: Helper::NotStarted,
        }
    }

    /// Asks the helper (started the first time) to flush what has been written.
    fn kick(&mut self) {
        if matches!(self.helper, Helper::NotStarted) {
            self.helper = match self.file.try_clone() {
                Ok(clone) => {
                    let (tx, rx) = std::sync::mpsc::sync_channel::<()>(1);
                    std::thread::Builder::new()
                        .name("boresight-sync".into())
                        .spawn(move || {
                            while rx.recv().is_ok() {
                                let _ = clone.sync_data();
                            }
                        })
                        .map_or(Helper::Unavailable, |worker| Helper::Running(tx, worker))
                }
                Err(_) => Helper::Unavailable,
            };
        }
        if let Helper::Running(kick, _) = &self.helper {
            // A flush still running takes this one's bytes too.
            let _ = kick.try_send(());
        }
    }

    /// Stops the helper (its last flush done); the caller's fsync covers the rest.
    pub(crate) fn finish(self) {
        if let Helper::Running(kick, worker) = self.helper {
            drop(kick);
            let _ = worker.join();
        }
    }
}

impl Write for EarlySync<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.file.write(buf)?;
        self.since += n as u64;
        if self.since >= SYNC_EVERY {
            self.since = 0;
            self.kick();
        }
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

impl std::fmt::Debug for EarlySync<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EarlySync")
            .field("since", &self.since)
            .finish()
    }
}

/// The temporary files of a target are named after it: `.<name>.<random>.boresight.tmp`.
const TEMP_SUFFIX: &str = ".boresight.tmp";

/// The part of a temporary file's name before its random characters: the target's name
/// (cut to leave room in a file name of 255 bytes).
fn temp_prefix(path: &Path) -> String {
    let name = path
        .file_name()
        .map_or_else(|| "out".to_string(), |n| n.to_string_lossy().into_owned());
    let mut end = name.len().min(200);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    format!(".{}.", &name[..end])
}

/// Removes the temporary files a killed run left beside `path`: those named after it that
/// no live writer holds (each writer holds a lock on its own, which the system lets go
/// when the writer dies).
fn remove_stale(dir: &Path, path: &Path) {
    let prefix = temp_prefix(path);
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if !(name.starts_with(&prefix) && name.ends_with(TEMP_SUFFIX)) {
            continue;
        }
        let stale = std::fs::File::open(entry.path()).is_ok_and(|f| f.try_lock().is_ok());
        if stale {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// A temporary file in the target's folder (so that the final rename stays on one file
/// system), named after the target and locked while it is written; it disappears if the
/// run fails before [`persist`], and a later write to the same target removes it if the
/// run was killed. It is created as an ordinary new file is (its mode from the umask).
pub fn temp_beside(path: &Path) -> Result<tempfile::NamedTempFile> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    remove_stale(dir, path);
    let prefix = temp_prefix(path);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(TEMP_SUFFIX);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    if !dir.is_dir() {
        return Err(FormatError::invalid(
            path,
            format!("the folder {} does not exist", dir.display()),
        ));
    }
    let tmp = builder.tempfile_in(dir).map_err(|e| {
        // tempfile's message ends with the temporary file's name, which the user never
        // gave: the target and its folder are what to fix.
        let io = std::io::Error::from(e.kind()).to_string();
        FormatError::invalid(
            path,
            format!("cannot create a file in {}: {io}", dir.display()),
        )
    })?;
    // Held until the file is renamed over the target or dropped: the mark of a live writer.
    tmp.as_file()
        .try_lock()
        .map_err(|e| FormatError::io(tmp.path(), std::io::Error::other(e.to_string())))?;
    Ok(tmp)
}

/// Writes `bytes` to `path` whole, or not at all.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = temp_beside(path)?;
    tmp.write_all(bytes).map_err(|e| FormatError::io(path, e))?;
    persist(tmp, path)
}

/// Puts a finished temporary file at `path` so that a reader of `path` sees the old file or
/// the new one, never none and never part of one, also after a crash just after the tool
/// reports success: the new file has its final permissions (those an ordinary new file
/// gets, or those of the file it replaces), is flushed to
/// disk (`fsync`), renamed over the old one (atomic on POSIX), and the folder is flushed so
/// that the rename itself survives a power cut.
///
/// The fsync costs time on large outputs (measured on the 1M-station trajectory, see the
/// README's performance table); an earlier version renamed the old file aside to avoid
/// ext4's implicit flush, but that left a moment with no file at `path`.
pub fn persist(tmp: tempfile::NamedTempFile, path: &Path) -> Result<()> {
    let existing = std::fs::metadata(path)
        .ok()
        .filter(std::fs::Metadata::is_file)
        .map(|m| m.permissions());
    // A new file keeps the mode it was created with (an ordinary new file's); one that
    // replaces a file takes that file's.
    if let Some(permissions) = existing {
        tmp.as_file()
            .set_permissions(permissions)
            .map_err(|e| FormatError::io(path, e))?;
    }
    tmp.as_file()
        .sync_all()
        .map_err(|e| FormatError::io(path, e))?;
    let dir = tmp
        .path()
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| ".".into());
    tmp.persist(path)
        .map_err(|e| FormatError::io(path, e.error))?;
    sync_dir(&dir).map_err(|e| FormatError::io(&dir, e))
}

/// Flushes a folder's entries (the rename just made) to disk. Opening a directory to fsync
/// it is a POSIX idiom; other systems have no such call and get nothing.
fn sync_dir(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    std::fs::File::open(dir)?.sync_all()?;
    #[cfg(not(unix))]
    let _ = dir;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::write_table;
    use crate::table::Table;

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

    #[test]
    fn a_table_larger_than_the_flush_step_is_written_whole() {
        let dir = tempfile::tempdir().expect("tempdir"); // ok: test
        let path = dir.path().join("big.csv");
        let n = 1_500_000;
        let mut table = Table::default();
        table.push(
            "md",
            crate::Values::F64((0..n).map(|i| f64::from(i) * 0.1 + 1e-3).collect()),
        );
        write_table(table.clone(), &path, None).expect("write"); // ok: test
        let bytes = std::fs::read(&path).expect("read"); // ok: test
        assert!(bytes.len() as u64 > 2 * SYNC_EVERY, "{} bytes", bytes.len());
        let back = crate::csv_table(&path, &bytes).expect("table"); // ok: test
        assert_eq!(back, table);
        assert_eq!(names(dir.path()), vec!["big.csv".to_string()]);
    }
}
