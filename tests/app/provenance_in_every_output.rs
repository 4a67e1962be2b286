//! The basin CSV, the field CSV and the singular points' JSON carry the
//! provenance `run`'s CSV carries (version, commit, the scenario's
//! SHA-256), so a file found later says what made it.

use std::path::{Path, PathBuf};
use std::process::Command;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-provenance-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn circumnav(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .expect("run circumnav");
    assert!(
        out.status.success(),
        "circumnav {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn first_line(p: &Path) -> String {
    std::fs::read_to_string(p)
        .expect("the file")
        .lines()
        .next()
        .unwrap_or_default()
        .to_owned()
}

#[test]
fn basin_field_and_singular_outputs_carry_runs_provenance() {
    let d = dir();
    let path = |name: &str| d.join(name).to_str().expect("path").to_owned();
    circumnav(&["run", "seed-obstacles", "--csv", &path("run.csv")]);
    let run = first_line(&d.join("run.csv"));
    assert!(
        run.starts_with("# circumnav ") && run.contains(" scenario_sha256 "),
        "{run}"
    );

    circumnav(&[
        "basin",
        "seed-obstacles",
        "--law",
        "gvf-sum",
        "--grid",
        "4",
        "--headings",
        "2",
        "--csv",
        &path("basin.csv"),
    ]);
    assert_eq!(first_line(&d.join("basin.csv")), run);

    circumnav(&[
        "field",
        "seed-obstacles",
        "--law",
        "gvf-sum",
        "--grid",
        "4",
        "--csv",
        &path("field.csv"),
    ]);
    assert_eq!(first_line(&d.join("field.csv")), run);

    let json: serde_json::Value = serde_json::from_str(&circumnav(&[
        "singular",
        "seed-obstacles",
        "--law",
        "gvf-sum",
        "--json",
    ]))
    .expect("JSON");
    let report: serde_json::Value =
        serde_json::from_str(&circumnav(&["run", "seed-obstacles", "--json"])).expect("JSON");
    assert_eq!(json["provenance"], report["provenance"]);
    assert!(json["points"].as_array().is_some_and(|p| !p.is_empty()));
    let _ = std::fs::remove_dir_all(&d);
}
