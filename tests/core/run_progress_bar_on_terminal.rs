//! A plain `circumnav run` draws a progress bar on stderr once it has taken
//! more than a second, when stderr is a terminal (a pseudo-terminal from
//! util-linux `script`); never on a pipe, never with `CI` set.
//!
//! Nothing here depends on how fast the machine is: the runs are far too
//! long to end by themselves (10⁸ steps); the terminal case waits for the
//! bar to appear, then types Ctrl-C; the other cases let more than the
//! bar's one second pass before interrupting, and no bar may come.

use crate::common;

use std::process::Command;

use common::child::{BAR, piped_run, quote, terminal_run};

const FLYING: &str = "flying 100000000 steps: 3 laws on 2 threads";

fn line() -> String {
    format!(
        "exec {} run seed-pulse --duration 10000000 --threads 2",
        quote(env!("CARGO_BIN_EXE_circumnav"))
    )
}

#[test]
fn a_bar_on_a_terminal_then_the_report() {
    let out = terminal_run(&line(), &[], FLYING, true);
    let transcript = out.stdout;
    assert_eq!(out.status.code(), Some(130), "{transcript:?}");
    let bar_at = transcript
        .rfind(BAR)
        .unwrap_or_else(|| panic!("{transcript:?}"));
    // Ctrl-C: the report of the steps flown comes after the bar.
    let report_at = transcript
        .find("interrupted by Ctrl-C after ")
        .unwrap_or_else(|| panic!("{transcript:?}"));
    assert!(bar_at < report_at, "{transcript:?}");
    assert!(
        transcript[report_at..].contains("convergence (s)"),
        "{transcript:?}"
    );
}

#[test]
fn no_bar_with_ci_set() {
    let out = terminal_run(&line(), &[("CI", "1")], FLYING, false);
    assert_eq!(out.status.code(), Some(130), "{:?}", out.stdout);
    assert!(
        out.stdout.contains("interrupted by Ctrl-C after "),
        "{:?}",
        out.stdout
    );
    assert!(!out.stdout.contains(BAR), "CI is set: {:?}", out.stdout);
}

#[test]
fn no_bar_on_a_pipe() {
    let out = piped_run(
        Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .args([
                "run",
                "seed-pulse",
                "--duration",
                "10000000",
                "--threads",
                "2",
            ])
            .env_remove("CI"),
        FLYING,
    );
    assert_eq!(out.status.code(), Some(130), "{}", out.stderr);
    assert!(
        out.stdout.contains("interrupted by Ctrl-C after "),
        "{}",
        out.stdout
    );
    assert!(
        !out.stderr.contains(BAR),
        "stderr is a pipe: {}",
        out.stderr
    );
}
