//! The progress bar, driven by a fake clock into a buffer: nothing in the
//! first second, then the bar; redrawn at most every 100 ms; cleared at the
//! end (and only if it was drawn). No test here depends on how fast the
//! machine is: the clock says how much time has passed.

use std::cell::{Cell, RefCell};
use std::io::Write;
use std::rc::Rc;
use std::time::Duration;

use circumnav::progress::{Clock, Progress, REDRAW_EVERY, SHOW_AFTER, render};

/// A clock the test sets by hand.
#[derive(Clone, Default)]
struct FakeClock(Rc<Cell<Duration>>);

impl FakeClock {
    fn set_ms(&self, ms: u64) {
        self.0.set(Duration::from_millis(ms));
    }
    fn clock(&self) -> Clock {
        let c = self.0.clone();
        Box::new(move || c.get())
    }
}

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

impl Screen {
    fn text(&self) -> String {
        String::from_utf8_lossy(&self.0.borrow()).into_owned()
    }
    /// Bars drawn so far (each starts with `\r[`).
    fn draws(&self) -> usize {
        self.text().matches("\r[").count()
    }
}

fn bar(total: u64) -> (FakeClock, Screen, Progress) {
    let clock = FakeClock::default();
    clock.set_ms(5_000); // any origin: only differences count
    let screen = Screen::default();
    let p = Progress::with_output(total, Box::new(screen.clone()), clock.clock());
    (clock, screen, p)
}

#[test]
fn nothing_in_the_first_second_then_the_bar() {
    assert_eq!(SHOW_AFTER, Duration::from_secs(1));
    let (clock, screen, mut p) = bar(3000);
    for (ms, done) in [(0, 0), (500, 100), (999, 200)] {
        clock.set_ms(5_000 + ms);
        p.update(done, done as f64 * 0.1);
        assert_eq!(screen.text(), "", "{ms} ms: too early");
    }
    // "1.2 s have passed".
    clock.set_ms(6_200);
    p.update(1500, 150.0);
    let want = format!(
        "\r{}",
        render(1500, 3000, 150.0, Duration::from_millis(1200))
    );
    assert_eq!(screen.text(), want);
    assert!(
        want.contains(" 50%  t = 150.0 s  step 1500/3000  1.2 s"),
        "{want}"
    );
}

#[test]
fn redrawn_at_most_every_100_ms() {
    assert_eq!(REDRAW_EVERY, Duration::from_millis(100));
    let (clock, screen, mut p) = bar(1000);
    clock.set_ms(6_200);
    p.update(10, 1.0);
    assert_eq!(screen.draws(), 1);
    // 1.25 s and 1.299 s: within 100 ms of the last drawing.
    for (ms, done) in [(6_250, 20), (6_299, 30)] {
        clock.set_ms(ms);
        p.update(done, 0.0);
        assert_eq!(screen.draws(), 1, "{ms}: throttled");
    }
    clock.set_ms(6_300);
    p.update(40, 4.0);
    assert_eq!(screen.draws(), 2, "100 ms later: drawn again");
    assert!(
        screen
            .text()
            .ends_with(&render(40, 1000, 4.0, Duration::from_millis(1300)))
    );
    // Many updates in one instant draw once.
    clock.set_ms(7_000);
    for done in 41..200 {
        p.update(done, 0.0);
    }
    assert_eq!(screen.draws(), 3);
}

#[test]
fn cleared_at_the_end_only_if_drawn() {
    let (clock, screen, mut p) = bar(1000);
    clock.set_ms(5_500);
    p.update(10, 1.0);
    p.finish();
    drop(p);
    assert_eq!(
        screen.text(),
        "",
        "a short run leaves nothing on the terminal"
    );

    let (clock, screen, mut p) = bar(1000);
    clock.set_ms(6_500);
    p.update(10, 1.0);
    let drawn = screen.text();
    let width = drawn.chars().count() - 1;
    p.finish();
    let cleared = format!("{drawn}\r{:width$}\r", "");
    assert_eq!(
        screen.text(),
        cleared,
        "the line is blanked and the cursor back"
    );
    // Finishing again, or dropping, writes nothing more.
    p.finish();
    drop(p);
    assert_eq!(screen.text(), cleared);

    // Dropped without finish: cleared too.
    let (clock, screen, mut p) = bar(1000);
    clock.set_ms(6_500);
    p.update(10, 1.0);
    drop(p);
    assert!(screen.text().ends_with('\r') && screen.text().contains("\r      "));
}

#[test]
fn a_shorter_line_leaves_no_tail() {
    let (clock, screen, mut p) = bar(1000);
    clock.set_ms(6_200);
    p.update(6, 1234.5);
    let wide = render(6, 1000, 1234.5, Duration::from_millis(1200));
    // A smaller t: a shorter text, padded with spaces to the widest line.
    clock.set_ms(6_400);
    p.update(7, 0.0);
    let short = render(7, 1000, 0.0, Duration::from_millis(1400));
    assert!(short.chars().count() < wide.chars().count());
    let pad = wide.chars().count() - short.chars().count();
    assert!(
        screen.text().ends_with(&format!("\r{short}{:pad$}", "")),
        "{:?}",
        screen.text()
    );
}
