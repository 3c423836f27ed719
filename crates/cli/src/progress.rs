//! Progress on stderr (indicatif): shown only after the first second, so that a run that
//! ends sooner never draws one, and never when stderr is not a terminal (indicatif's own
//! rule), so that logs and pipes stay clean.

use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The bar's look: the percentage and the time left.
const BAR: &str = "{bar:30} {percent:>3}% {msg}, {elapsed} so far, ~{eta} left";

/// A bar of `length` steps, drawn after the first second.
pub fn delayed_bar(length: u64, message: &'static str) -> ProgressBar {
    let progress = ProgressBar::with_draw_target(Some(length), ProgressDrawTarget::hidden());
    progress.set_style(
        ProgressStyle::with_template(BAR).unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    progress.set_message(message);
    let handle = progress.clone();
    std::thread::spawn(move || {
        std::thread::sleep(Duration::from_secs(1));
        if !handle.is_finished() {
            handle.set_draw_target(ProgressDrawTarget::stderr());
            handle.enable_steady_tick(Duration::from_millis(120));
        }
    });
    progress
}

/// A spinner that counts `what`, for work whose end is unknown (a log that does not say
/// its time span); set on a bar with `unset_length`.
pub fn counting_style(what: &str) -> ProgressStyle {
    ProgressStyle::with_template(&format!(
        "{{spinner}} {{msg}} {{human_pos}} {what}, {{elapsed}}"
    ))
    .unwrap_or_else(|_| ProgressStyle::default_spinner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bar_says_the_percentage_and_the_time_left() {
        assert!(BAR.contains("{percent") && BAR.contains("{eta}"));
        let bar = delayed_bar(1000, "reading");
        assert_eq!(bar.length(), Some(1000));
        bar.inc(250);
        assert_eq!(bar.position(), 250);
        bar.finish_and_clear();
    }
}
