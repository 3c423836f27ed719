//! The process's memory pages: small ones for the short commands, huge ones (transparent
//! huge pages) once a command knows its input is large.
//!
//! The allocator advises its memory for huge pages; the kernel's `madvise` mode then gives
//! them to the process unless it turns them off for itself. A short command touches a
//! little of many pages (each thread's heap, each column), and the kernel zeroes a whole
//! 2 MB page at its first touch: with huge pages throughout, a scan of 10 short wells
//! peaked at 51 MB of RSS against 14 MB, and the whole-field scan at 84-98 MB against
//! 37 MB, for the same time. A 100 k-station error-model trajectory instead faulted
//! 15,128-15,216 small pages to Parquet and 261-268 with huge pages, its CPU 157-198 ->
//! 131-145 ms (docs/benchmarks.md#the-error-model-trajectory).

/// Stations from which a survey's commands take huge pages.
pub(crate) const LARGE_SURVEY: usize = 20_000;

/// Turns transparent huge pages off for the process (at its start). Where the kernel
/// refuses, nothing changes.
pub(crate) fn small() {
    #[cfg(target_os = "linux")]
    let _ = rustix::thread::disable_transparent_huge_pages(true);
}

/// Turns them back on, for a command whose input is large: the pages it touches from
/// here on may be huge ones.
pub(crate) fn huge() {
    #[cfg(target_os = "linux")]
    let _ = rustix::thread::disable_transparent_huge_pages(false);
}
