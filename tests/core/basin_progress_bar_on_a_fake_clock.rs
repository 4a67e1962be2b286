//! A long basin shows a progress bar counting its starts: `while_counting`
//! flies the basin on a thread of its own while the calling thread draws
//! the bar (the finished starts of every law over all of them, the time
//! left at the rate so far, no simulated time), then draws the final
//! count and clears the line. The clock is fake and moves 1.1 s at each
//! reading (past the first second, and past the redraw interval), so the
//! bar draws at every look whatever the machine's speed; the work is a
//! real basin.

use std::cell::{Cell, RefCell};
use std::io::Write;
use std::rc::Rc;
use std::sync::atomic::AtomicU64;
use std::time::Duration;

use circumnav::field::LawKind;
use circumnav::progress::{Clock, Progress, render_count, while_counting};
use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::Precision;

use crate::common;

/// A writer whose bytes the test can read.
#[derive(Clone, Default)]
struct Screen(Rc<RefCell<Vec<u8>>>);

impl Write for Screen {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// A clock that has moved 1.1 s more at each reading, from 5 s.
fn ticking() -> Clock {
    let t = Rc::new(Cell::new(Duration::from_secs(5)));
    Box::new(move || {
        let now = t.get() + Duration::from_millis(1100);
        t.set(now);
        now
    })
}

#[test]
fn a_basin_draws_its_starts_then_clears_the_line() {
    let s = common::preset("seed-pulse");
    let laws = [LawKind::GvfSum, LawKind::Lyapunov];
    let grid =
        BasinGrid::new(BasinGrid::default_extent(&s), 8, 4).unwrap_or_else(|e| panic!("{e}"));
    let total = grid.starts_len() * laws.len() as u64;
    let screen = Screen::default();
    let mut bar =
        Progress::with_output(total, Box::new(screen.clone()), ticking()).counting("starts");
    let done = AtomicU64::new(0);
    let basins = while_counting(&mut bar, &done, Duration::from_millis(1), || {
        basin::compute(&s, &laws, &grid, Precision::F32, Some(&done), None)
    })
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(basins.len(), 2);
    let text = String::from_utf8_lossy(&screen.0.borrow()).into_owned();
    let lines: Vec<&str> = text.split('\r').filter(|l| l.starts_with('[')).collect();
    assert!(!lines.is_empty(), "no bar drawn: {text:?}");
    for l in &lines {
        assert!(l.contains(&format!("/{total} starts")), "{l:?}");
        assert!(!l.contains("t = "), "a basin has no simulated time: {l:?}");
    }
    // The last drawing is the whole count, then the line is blanked.
    let last = lines[lines.len() - 1].trim_end();
    assert!(
        last.contains(&format!("100%  {total}/{total} starts")),
        "{last:?}"
    );
    assert!(text.ends_with('\r'), "not cleared: {text:?}");
    let width = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    assert!(text.ends_with(&format!("\r{:width$}\r", "")), "{text:?}");
}

#[test]
fn the_count_shows_the_time_left() {
    let half = render_count(512, 2048, "starts", Duration::from_secs(3));
    assert!(
        half.contains(" 25%  512/2048 starts  3.0 s, about 9.0 s left"),
        "{half}"
    );
    let full = render_count(2048, 2048, "starts", Duration::from_secs(12));
    assert!(full.ends_with("100%  2048/2048 starts  12.0 s"), "{full}");
    assert!(render_count(0, 0, "starts", Duration::ZERO).contains("100%"));
}
