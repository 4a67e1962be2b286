//! `circumnav field` rejects bad input with exit code 2, a message naming
//! the problem, and nothing written (not even a partial file).

use std::path::{Path, PathBuf};
use std::process::Command;

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-field-cli-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn entries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

fn expect_input_error(tag: &str, args: &[&str], png: Option<&str>, needle: &str) {
    let dir = fresh_dir(tag);
    let png = png.map_or_else(|| dir.join("out.png"), PathBuf::from);
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("field")
        .args(args)
        .arg("--png")
        .arg(&png)
        .output()
        .expect("run circumnav");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{tag}: exit code; stderr: {stderr}"
    );
    assert!(
        stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{tag}: stderr lacks {needle:?}: {stderr}"
    );
    assert!(!png.exists(), "{tag}: {} was written", png.display());
    assert!(
        entries(&dir).is_empty(),
        "{tag}: left behind {:?}",
        entries(&dir)
    );
}

const OK: [&str; 5] = ["seed-pulse", "--law", "gvf-sum", "--part", "total"];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    OK.iter().copied().chain(extra.iter().copied()).collect()
}

#[test]
fn grid_zero() {
    expect_input_error("grid0", &with(&["--grid", "0"]), None, "--grid 0");
}

#[test]
fn grid_above_limit() {
    expect_input_error("grid-big", &with(&["--grid", "2049"]), None, "1 to 2048");
}

#[test]
fn size_zero() {
    expect_input_error("size0", &with(&["--size", "0x100"]), None, "--size");
}

#[test]
fn size_malformed() {
    expect_input_error("size-bad", &with(&["--size", "800"]), None, "WxH");
}

#[test]
fn size_above_adapter_limit() {
    // Within the command's own ceiling, above what lavapipe allows (16384).
    expect_input_error(
        "size-adapter",
        &with(&["--size", "40000x16"]),
        None,
        "on this adapter",
    );
}

#[test]
fn unwritable_png_path() {
    expect_input_error(
        "unwritable",
        &OK,
        Some("/nonexistent-circumnav-dir/sub/out.png"),
        "cannot write the PNG file",
    );
}

#[test]
fn unknown_law() {
    expect_input_error(
        "law",
        &["seed-pulse", "--law", "gvf-magic", "--part", "total"],
        None,
        "unknown law \"gvf-magic\"",
    );
}

#[test]
fn unknown_part() {
    expect_input_error(
        "part",
        &["seed-pulse", "--law", "gvf-sum", "--part", "spin"],
        None,
        "unknown part \"spin\"",
    );
}

#[test]
fn gvf_part_with_lyapunov() {
    expect_input_error(
        "lyap-part",
        &["seed-pulse", "--law", "lyapunov", "--part", "circulation"],
        None,
        "does not exist for law `lyapunov`",
    );
}

#[test]
fn bad_extent() {
    expect_input_error("extent", &with(&["--extent", "5,-5,0,1"]), None, "x0 < x1");
}

#[test]
fn unknown_color_scale() {
    expect_input_error(
        "scale",
        &with(&["--color-scale", "cubic"]),
        None,
        "linear or log",
    );
}

#[test]
fn unknown_scenario() {
    expect_input_error(
        "scenario",
        &["no-such-preset", "--law", "gvf-sum", "--part", "total"],
        None,
        "no-such-preset",
    );
}
