//! `circumnav field` without `--law` draws the scenario's first law (as a
//! recording's quiver does): `circumnav field trefoil --png t.png` works
//! (it exited 2: trefoil flies only gvf-parametric, and the default was
//! gvf-normalized), every preset draws, and the CSV of the default is the
//! first law's.

use std::process::{Command, Output};

fn circumnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .expect("run circumnav")
}

fn scratch(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-first-law-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

#[test]
fn every_preset_draws_its_first_law_by_default() {
    let dir = scratch("png");
    for (name, _) in circumnav::presets::SCENARIO_PRESETS {
        let png = dir.join(format!("{name}.png"));
        let out = circumnav(&[
            "field",
            name,
            "--grid",
            "8",
            "--size",
            "96x96",
            "--png",
            png.to_str().expect("utf-8 path"),
        ]);
        assert!(
            out.status.success(),
            "{name}: {:?}: {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(png.exists(), "{name}: no PNG");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_default_is_the_first_law() {
    let dir = scratch("csv");
    let csv = |name: &str, law: Option<&str>| -> String {
        let path = dir.join(format!("{name}-{}.csv", law.unwrap_or("default")));
        let mut args = vec![
            "field",
            name,
            "--grid",
            "6",
            "--csv",
            path.to_str().expect("utf-8"),
        ];
        if let Some(law) = law {
            args.extend(["--law", law]);
        }
        let out = circumnav(&args);
        assert!(
            out.status.success(),
            "{name} {law:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read_to_string(&path).expect("the CSV")
    };
    assert_eq!(csv("trefoil", None), csv("trefoil", Some("gvf-parametric")));
    assert_eq!(csv("figure8", None), csv("figure8", Some("gvf-normalized")));
    assert_eq!(csv("seed-pulse", None), csv("seed-pulse", Some("gvf-sum")));
    assert_ne!(csv("seed-pulse", None), csv("seed-pulse", Some("lyapunov")));
    let _ = std::fs::remove_dir_all(&dir);
}
