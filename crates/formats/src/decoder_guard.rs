//! A third-party decoder's panic as an error. polars-parquet asserts and unwraps on some
//! damaged files (a footer's thrift field of the wrong type, a page body shorter than its
//! header says); boresight's promise is that no input panics, so a Parquet file is decoded
//! inside [`guarded`], and what would have been a panic is an error naming the file.

use std::any::Any;
use std::cell::Cell;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    /// Whether this thread is inside [`guarded`]: its panics are reported as errors, so the
    /// panic hook says nothing of them.
    static GUARDED: Cell<bool> = const { Cell::new(false) };
}

static QUIET_HOOK: Once = Once::new();

/// Runs `decode`; a panic inside it becomes `Err` with the panic's message. The process's
/// panic hook is wrapped once so that it stays silent for these panics only: every other
/// panic, on any thread, is reported as before.
pub(crate) fn guarded<T>(decode: impl FnOnce() -> T) -> Result<T, String> {
    QUIET_HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !GUARDED.with(Cell::get) {
                previous(info);
            }
        }));
    });
    let was = GUARDED.with(|g| g.replace(true));
    let result = panic::catch_unwind(AssertUnwindSafe(decode));
    GUARDED.with(|g| g.set(was));
    result.map_err(|payload| message(payload.as_ref()))
}

fn message(payload: &(dyn Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "the decoder stopped".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_inside_is_an_error_with_its_message() {
        assert_eq!(guarded(|| 2 + 2), Ok(4));
        let out: Result<(), String> = guarded(|| panic!("bad page {}", 3));
        assert_eq!(out, Err("bad page 3".to_string()));
        // Nested guards restore the outer state.
        let nested = guarded(|| guarded(|| panic!("inner")).is_err());
        assert_eq!(nested, Ok(true));
        assert!(!GUARDED.with(Cell::get));
    }
}
