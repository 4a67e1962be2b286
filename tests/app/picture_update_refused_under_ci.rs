//! Reference pictures (the golden scene, the window snapshot) never
//! rewrite themselves under CI: with `CI` set, `UPDATE_GOLDEN` /
//! `UPDATE_SNAPSHOTS` are ignored with a message and the picture is
//! compared; without `CI` they rewrite it. Checked on the decision itself
//! and end to end, in a child process (this test binary, running its
//! ignored child test) against a reference in a temporary folder.

use crate::picture_support;

use std::path::PathBuf;
use std::process::Command;

use image::{Rgba, RgbaImage};
use picture_support::{Update, check_against, update_decision};

const REFERENCE_VAR: &str = "CIRCUMNAV_PICTURE_REFERENCE";

#[test]
fn the_decision() {
    use Update::*;
    for (update, ci, want) in [
        (None, None, Compare),
        (None, Some("true"), Compare),
        (Some("1"), None, Rewrite),
        (Some("yes"), Some(""), Rewrite),
        (Some("1"), Some("0"), Rewrite),
        (Some("0"), None, Compare),
        (Some("false"), Some("true"), Compare),
        (Some("1"), Some("true"), RefusedUnderCi),
        (Some("force"), Some("1"), RefusedUnderCi),
    ] {
        assert_eq!(
            update_decision(update, ci),
            want,
            "UPDATE={update:?} CI={ci:?}"
        );
    }
}

/// Checks a black image against the reference the parent names.
#[test]
#[ignore = "run as a child process by `update_refused_under_ci_done_without`"]
fn child_checks_a_black_image() {
    let reference = PathBuf::from(std::env::var(REFERENCE_VAR).expect("the reference's path"));
    let black = RgbaImage::from_pixel(32, 32, Rgba([0, 0, 0, 255]));
    check_against(&reference, &black, "UPDATE_GOLDEN");
}

#[test]
fn update_refused_under_ci_done_without() {
    let dir = std::env::temp_dir().join(format!("circumnav-update-ci-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let reference = dir.join("reference.png");
    RgbaImage::from_pixel(32, 32, Rgba([255, 255, 255, 255]))
        .save(&reference)
        .expect("write the reference");
    let white = std::fs::read(&reference).expect("read the reference");
    let child = |update: Option<&str>, ci: Option<&str>| {
        let mut c = Command::new(std::env::current_exe().expect("this test binary"));
        c.args([
            "--ignored",
            "--exact",
            // The test's name in this binary: module path and function.
            "picture_update_refused_under_ci::child_checks_a_black_image",
            "--nocapture",
        ])
        .env(REFERENCE_VAR, &reference)
        .env_remove("UPDATE_GOLDEN")
        .env_remove("CI");
        if let Some(u) = update {
            c.env("UPDATE_GOLDEN", u);
        }
        if let Some(v) = ci {
            c.env("CI", v);
        }
        let out = c.output().expect("run the child");
        (
            out.status.success(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let files = || {
        let mut v: Vec<String> = std::fs::read_dir(&dir)
            .expect("list")
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };

    // Plain: compared, differs, fails; the reference is untouched.
    let (ok, _) = child(None, None);
    assert!(!ok, "a black image passed against a white reference");
    assert_eq!(std::fs::read(&reference).expect("read"), white);

    // UPDATE_GOLDEN under CI: ignored with a message, compared, fails;
    // nothing written beside the reference.
    let (ok, err) = child(Some("1"), Some("true"));
    assert!(!ok, "under CI the update was not refused: {err}");
    assert!(
        err.contains("UPDATE_GOLDEN is ignored because CI is set"),
        "no message: {err}"
    );
    assert_eq!(
        std::fs::read(&reference).expect("read"),
        white,
        "the reference changed under CI"
    );
    assert_eq!(files(), ["reference.png"]);

    // UPDATE_GOLDEN without CI: rewritten.
    let (ok, err) = child(Some("1"), None);
    assert!(ok, "the update failed: {err}");
    let now = image::open(&reference).expect("read").to_rgba8();
    assert_eq!(now.get_pixel(0, 0).0, [0, 0, 0, 255], "not rewritten");
    assert_eq!(files(), ["reference.png"]);
    let _ = std::fs::remove_dir_all(&dir);
}
