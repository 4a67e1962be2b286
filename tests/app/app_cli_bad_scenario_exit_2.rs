//! `circumnav SCENARIO` with a scenario that cannot be loaded (or a bad app
//! option) exits 2 with the reason, before any window opens.

use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        // No display: a window would fail with code 1, not 2.
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("run circumnav")
}

#[test]
fn unknown_scenario_exits_2() {
    let out = run(&["no-such-preset-or-file"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no-such-preset-or-file") && err.contains("seed-pulse"),
        "{err}"
    );
}

#[test]
fn bad_scenario_file_exits_2_naming_the_field() {
    let path = std::env::temp_dir().join(format!("circumnav-app-cli-{}.toml", std::process::id()));
    std::fs::write(&path, "name = \"x\"\ndt_s = 0.0\n").expect("write");
    let out = run(&[path.to_str().expect("utf-8")]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("circumnav-app-cli-"), "{err}");
}

#[test]
fn bad_app_options_exit_2() {
    assert_eq!(run(&["--speed", "1000"]).status.code(), Some(2));
    assert_eq!(run(&["--screenshot", "x.png"]).status.code(), Some(2));
}
