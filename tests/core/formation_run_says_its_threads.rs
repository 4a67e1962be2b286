//! `circumnav run` flies a formation scenario's laws on a thread each (a
//! law's formation flies together): it says so on stderr ("3 laws, 6
//! vehicles each, on 2 threads"), at most one thread per law, and its JSON
//! and CSV are byte-identical whatever `--threads` is.

use std::process::Command;

/// stdout and stderr of a successful run.
fn circumnav(args: &[&str]) -> (Vec<u8>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{stderr}");
    (out.stdout, stderr)
}

#[test]
fn threads_are_said_and_change_no_byte() {
    let dir = std::env::temp_dir().join(format!(
        "circumnav-formation-threads-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let mut outputs = Vec::new();
    for (threads, says) in [
        ("1", "on 1 thread"),
        ("2", "on 2 threads"),
        ("8", "on 3 threads"),
    ] {
        let csv = dir.join(format!("t{threads}.csv"));
        let csv_arg = csv.display().to_string();
        let (json, stderr) = circumnav(&[
            "run",
            "formation-6-lossy",
            "--duration",
            "60",
            "--threads",
            threads,
            "--json",
            "--csv",
            &csv_arg,
        ]);
        let line = format!("flying 600 steps: 3 laws, 6 vehicles each, {says}");
        assert!(
            stderr.contains(&line),
            "--threads {threads}: want {line:?} in {stderr:?}"
        );
        let csv = std::fs::read(&csv).unwrap_or_else(|e| panic!("{e}"));
        outputs.push((json, csv));
    }
    let _ = std::fs::remove_dir_all(&dir);
    for (i, o) in outputs.iter().enumerate().skip(1) {
        assert!(o.0 == outputs[0].0, "JSON differs ({i})");
        assert!(o.1 == outputs[0].1, "CSV differs ({i})");
    }
}
