//! A one-line progress bar on stderr: shown only when stderr is a terminal
//! and the `CI` variable is not set, and only once the run has taken more
//! than a second, so short runs, pipes, logs and CI stay quiet.
//!
//! The bar reads time from a clock it is given and writes to a writer it is
//! given ([`Progress::with_output`]), so what it draws, and when, can be
//! checked with a fake clock instead of a fast or slow machine.

use std::ffi::OsStr;
use std::io::{IsTerminal as _, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Wait this long before drawing anything.
pub const SHOW_AFTER: Duration = Duration::from_secs(1);
/// Redraw at most this often.
pub const REDRAW_EVERY: Duration = Duration::from_millis(100);
/// Width of the bar in characters.
const WIDTH: usize = 30;

/// A source of elapsed time: any call returns the time since a fixed origin
/// of the caller's choosing (only differences are used).
pub type Clock = Box<dyn Fn() -> Duration>;

/// The real clock: time since this call.
pub fn wall_clock() -> Clock {
    let origin = Instant::now();
    Box::new(move || origin.elapsed())
}

/// Whether a bar belongs on stderr: it must be a terminal, and the `CI`
/// variable (`ci`, its value if set) must be unset, whatever its value.
pub fn draws_on(stderr_is_terminal: bool, ci: Option<&OsStr>) -> bool {
    stderr_is_terminal && ci.is_none()
}

/// Progress over a known number of steps.
pub struct Progress {
    /// Where the bar goes (`None`: it is never drawn).
    out: Option<Box<dyn Write>>,
    clock: Clock,
    start: Duration,
    last_draw: Option<Duration>,
    /// The widest line drawn, so clearing covers it.
    drawn_width: usize,
    total: u64,
    /// What is counted (`None`: simulation steps, with their time).
    unit: Option<&'static str>,
}

impl Progress {
    /// A bar over `total` steps on stderr, on the wall clock; silent unless
    /// stderr is a terminal and `CI` is unset ([`draws_on`]).
    pub fn new(total: u64) -> Self {
        let ci = std::env::var_os("CI");
        if draws_on(std::io::stderr().is_terminal(), ci.as_deref()) {
            Self::with_output(total, Box::new(std::io::stderr()), wall_clock())
        } else {
            Self::silent(total)
        }
    }

    /// A bar that never draws.
    pub fn silent(total: u64) -> Self {
        Self {
            out: None,
            clock: Box::new(|| Duration::ZERO),
            start: Duration::ZERO,
            last_draw: None,
            drawn_width: 0,
            total,
            unit: None,
        }
    }

    /// The same bar counting `unit` (e.g. `"starts"`) instead of
    /// simulation steps: it shows `done/total unit` and the time left at
    /// the rate so far, and no simulated time.
    #[must_use]
    pub fn counting(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// A bar over `total` steps drawn on `out`, timed by `clock` (read now
    /// for the start, then at each update).
    pub fn with_output(total: u64, out: Box<dyn Write>, clock: Clock) -> Self {
        let start = clock();
        Self {
            out: Some(out),
            clock,
            start,
            last_draw: None,
            drawn_width: 0,
            total,
            unit: None,
        }
    }

    /// Whether the bar can draw at all (a terminal, or a writer given).
    pub fn is_enabled(&self) -> bool {
        self.out.is_some()
    }

    /// Reports `done` steps, at simulated time `t_s`: draws the bar if the
    /// run has taken more than [`SHOW_AFTER`] and the last drawing is at
    /// least [`REDRAW_EVERY`] old. One clock reading when enabled, nothing
    /// when not.
    pub fn update(&mut self, done: u64, t_s: f64) {
        let Some(out) = &mut self.out else {
            return;
        };
        let now = (self.clock)();
        let elapsed = now.saturating_sub(self.start);
        if elapsed < SHOW_AFTER {
            return;
        }
        if self
            .last_draw
            .is_some_and(|last| now.saturating_sub(last) < REDRAW_EVERY)
        {
            return;
        }
        self.last_draw = Some(now);
        let line = match self.unit {
            None => render(done, self.total, t_s, elapsed),
            Some(unit) => render_count(done, self.total, unit, elapsed),
        };
        let width = line.chars().count();
        // Pad to the widest line so far, so a shorter line leaves no tail.
        let pad = self.drawn_width.saturating_sub(width);
        self.drawn_width = self.drawn_width.max(width);
        // A broken stderr must not stop the run: the bar is best effort.
        let _ = write!(out, "\r{line}{:pad$}", "");
        let _ = out.flush();
    }

    /// Clears the line if anything was drawn (and then draws nothing more
    /// until the next update is due).
    pub fn finish(&mut self) {
        let Some(out) = &mut self.out else {
            return;
        };
        if self.last_draw.take().is_some() {
            let _ = write!(out, "\r{:width$}\r", "", width = self.drawn_width);
            let _ = out.flush();
            self.drawn_width = 0;
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

/// The bar's text, e.g. `[#######.......]  42%  t = 126.0 s  step 1260/3000  3.1 s`.
pub fn render(done: u64, total: u64, t_s: f64, elapsed: Duration) -> String {
    let frac = if total == 0 {
        1.0
    } else {
        (done as f64 / total as f64).clamp(0.0, 1.0)
    };
    let filled = (frac * WIDTH as f64).round() as usize;
    format!(
        "[{}{}] {:3.0}%  t = {t_s:.1} s  step {done}/{total}  {:.1} s",
        "#".repeat(filled),
        ".".repeat(WIDTH - filled),
        frac * 100.0,
        elapsed.as_secs_f64()
    )
}

/// A counting bar's text, e.g.
/// `[#######.......]  42%  860/2048 starts  3.1 s, about 4.3 s left`.
pub fn render_count(done: u64, total: u64, unit: &str, elapsed: Duration) -> String {
    let frac = if total == 0 {
        1.0
    } else {
        (done as f64 / total as f64).clamp(0.0, 1.0)
    };
    let filled = (frac * WIDTH as f64).round() as usize;
    let spent = elapsed.as_secs_f64();
    let left = if frac > 0.0 && frac < 1.0 {
        format!(", about {:.1} s left", spent * (1.0 - frac) / frac)
    } else {
        String::new()
    };
    format!(
        "[{}{}] {:3.0}%  {done}/{total} {unit}  {spent:.1} s{left}",
        "#".repeat(filled),
        ".".repeat(WIDTH - filled),
        frac * 100.0,
    )
}

/// Runs `work` on a thread of its own while this thread keeps `bar` up to
/// date with the count `done` that the work raises, looking every `poll`;
/// then draws the final count, clears the bar and returns what the work
/// returned (a panic in the work is passed on).
pub fn while_counting<R: Send>(
    bar: &mut Progress,
    done: &AtomicU64,
    poll: Duration,
    work: impl FnOnce() -> R + Send,
) -> R {
    std::thread::scope(|scope| {
        let worker = scope.spawn(work);
        while !worker.is_finished() {
            bar.update(done.load(Ordering::Relaxed), 0.0);
            std::thread::sleep(poll);
        }
        bar.update(done.load(Ordering::Relaxed), 0.0);
        bar.finish();
        match worker.join() {
            Ok(r) => r,
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bar_fills_with_progress() {
        let half = render(50, 100, 5.0, Duration::from_secs(2));
        assert!(half.starts_with(&format!("[{}{}]", "#".repeat(15), ".".repeat(15))));
        assert!(half.contains(" 50%"), "{half}");
        let full = render(100, 100, 10.0, Duration::ZERO);
        assert!(full.contains("100%"), "{full}");
        assert!(render(0, 0, 0.0, Duration::ZERO).contains("100%"));
    }

    #[test]
    fn only_on_a_terminal_outside_ci() {
        assert!(draws_on(true, None));
        assert!(!draws_on(false, None), "a pipe");
        assert!(!draws_on(true, Some(OsStr::new("true"))), "CI=true");
        assert!(!draws_on(true, Some(OsStr::new(""))), "CI set, even empty");
        assert!(!Progress::silent(10).is_enabled());
    }
}
