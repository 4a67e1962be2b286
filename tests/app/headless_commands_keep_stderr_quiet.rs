//! The front door, as a new user meets it: `circumnav field seed-pulse
//! --png f.png` needs no other flag (gvf-normalized's total field, the
//! recording's default), and the headless commands that draw on the GPU
//! print nothing from the Vulkan loader or the window-system libraries on
//! stderr — here without `XDG_RUNTIME_DIR`, as under ssh, cron or in a
//! container, where Mesa's device-select layer made libwayland print
//! `XDG_RUNTIME_DIR is invalid or not set` twice per command.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-quiet-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// `circumnav ARGS` as a shell with no login session runs it.
fn headless(args: &[&str], png: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .arg("--png")
        .arg(png)
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("NODEVICE_SELECT")
        .output()
        .expect("run circumnav")
}

#[track_caller]
fn quiet_and_written(out: &Output, png: &Path, what: &str) -> image::RgbaImage {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{what}: {:?}: {stderr}", out.status);
    assert!(stderr.is_empty(), "{what}: stderr is not empty:\n{stderr}");
    image::open(png)
        .unwrap_or_else(|e| panic!("{what}: no PNG: {e}"))
        .to_rgba8()
}

#[test]
fn field_with_only_a_png_is_quiet() {
    let dir = scratch("field");
    let png = dir.join("f.png");
    let out = headless(&["field", "seed-pulse"], &png);
    let img = quiet_and_written(&out, &png, "field seed-pulse --png");
    assert_eq!([img.width(), img.height()], [800, 800]);
    assert!(out.stdout.is_empty(), "field prints nothing");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_plot_is_quiet() {
    let dir = scratch("sweep");
    let png = dir.join("lr.png");
    let out = headless(&["sweep", "loiter-ratio"], &png);
    quiet_and_written(&out, &png, "sweep loiter-ratio --png");
    let _ = std::fs::remove_dir_all(&dir);
}
