//! A one-line progress bar on stderr: shown only when stderr is a terminal
//! and only once the run has taken more than a second, so short runs and
//! logs stay quiet.

use std::io::{IsTerminal as _, Write as _};
use std::time::{Duration, Instant};

/// Wait this long before drawing anything.
const SHOW_AFTER: Duration = Duration::from_secs(1);
/// Redraw at most this often.
const REDRAW_EVERY: Duration = Duration::from_millis(100);
/// Width of the bar in characters.
const WIDTH: usize = 30;

/// Progress over a known number of steps.
pub struct Progress {
    enabled: bool,
    start: Instant,
    last_draw: Option<Instant>,
    total: u64,
}

impl Progress {
    /// A bar over `total` steps; silent unless stderr is a terminal.
    pub fn new(total: u64) -> Self {
        Self::with_terminal(total, std::io::stderr().is_terminal())
    }

    /// A bar over `total` steps that draws only if `terminal` is true.
    pub fn with_terminal(total: u64, terminal: bool) -> Self {
        Self {
            enabled: terminal,
            start: Instant::now(),
            last_draw: None,
            total,
        }
    }

    /// Reports `done` steps, at simulated time `t_s`; cheap when nothing is
    /// drawn.
    pub fn update(&mut self, done: u64, t_s: f64) {
        if !self.enabled || !done.is_multiple_of(64) {
            return;
        }
        let now = Instant::now();
        if now.duration_since(self.start) < SHOW_AFTER {
            return;
        }
        if self
            .last_draw
            .is_some_and(|last| now.duration_since(last) < REDRAW_EVERY)
        {
            return;
        }
        self.last_draw = Some(now);
        let line = render(done, self.total, t_s, now.duration_since(self.start));
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r{line}");
        let _ = err.flush();
    }

    /// Clears the line if anything was drawn.
    pub fn finish(&mut self) {
        if self.last_draw.take().is_some() {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r{:width$}\r", "", width = WIDTH + 60);
            let _ = err.flush();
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
    fn silent_when_not_a_terminal() {
        let mut p = Progress::with_terminal(10, false);
        p.update(0, 0.0);
        assert!(p.last_draw.is_none());
    }
}
