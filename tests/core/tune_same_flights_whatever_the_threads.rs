//! A tuning is seeded and deterministic: its CSV (every flight, in order)
//! is the same bytes on one thread, on two, and on rayon's default pool
//! sized by `RAYON_NUM_THREADS`, for an objective and for a front; another
//! seed flies other points.

use std::process::Command;

fn tune_csv(tag: &str, args: &[&str], env: Option<(&str, &str)>) -> String {
    let dir = std::env::temp_dir().join(format!("circumnav-tune-threads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join(format!("{tag}.csv"));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_circumnav"));
    cmd.args(["tune", "seed-pulse", "--law", "gvf-normalized"])
        .args(["--param", "guidance.g", "--param", "guidance.h=0:4"])
        .args(["--evaluations", "60", "--particles", "12"])
        .args(args)
        .arg("--csv")
        .arg(&csv);
    if let Some((k, v)) = env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{tag}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_file(&csv);
    text
}

#[test]
fn the_csv_is_the_same_on_any_number_of_threads() {
    for goal in [
        &[
            "--objective",
            "steady_rms_error + 0.01 * steady_turn_rate_sign_flips_per_s",
        ][..],
        &[
            "--pareto",
            "steady_rms_error,steady_turn_rate_sign_flips_per_s",
        ][..],
    ] {
        let one = tune_csv("one", &[goal, &["--threads", "1"]].concat(), None);
        let two = tune_csv("two", &[goal, &["--threads", "2"]].concat(), None);
        let env = tune_csv("env", goal, Some(("RAYON_NUM_THREADS", "3")));
        assert_eq!(one.lines().count(), 2 + 60, "{goal:?}");
        assert!(one == two && one == env, "{goal:?}: the CSVs differ");
        let other = tune_csv("seed", &[goal, &["--seed", "2"]].concat(), None);
        let body = |t: &str| t.lines().skip(1).collect::<Vec<_>>().join("\n");
        assert_ne!(
            body(&one),
            body(&other),
            "{goal:?}: another seed, other flights"
        );
    }
}
