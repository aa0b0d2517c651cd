//! The progress bar of a long run.

use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Shows a bar only once a run has lasted a second, never when quiet, and
/// never on a stderr that is not a terminal (indicatif's stderr target).
pub struct Progress {
    bar: ProgressBar,
    enabled: bool,
    shown: bool,
    start: Instant,
}

impl Progress {
    /// A bar of `total` steps labelled `label` (drawn only if `enabled`).
    pub fn new(total: usize, enabled: bool, label: &str) -> Self {
        Self::with_template(
            total,
            enabled,
            label,
            "{msg:>8} [{bar:40}] {pos}/{len} steps ({eta})",
        )
    }

    /// A bar of `total` units drawn with indicatif's `template`.
    pub fn with_template(total: usize, enabled: bool, label: &str, template: &str) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(template) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(label.to_string());
        Self {
            bar,
            enabled,
            shown: false,
            start: Instant::now(),
        }
    }

    /// Step `k`, redrawn every 128 steps.
    pub fn tick(&mut self, k: usize) {
        if !k.is_multiple_of(128) {
            return;
        }
        self.set(k);
    }

    /// Position `k` of the total.
    pub fn set(&mut self, k: usize) {
        if self.enabled && !self.shown && self.start.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar.set_position(k as u64);
    }

    /// Clears the bar.
    pub fn finish(self) {
        self.bar.finish_and_clear();
    }
}
