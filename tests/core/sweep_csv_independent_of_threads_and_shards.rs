//! The same sweep gives the same CSV byte for byte on 1 and 2 threads, and
//! shards joined by `circumnav merge` give exactly the unsharded file.

use std::path::{Path, PathBuf};
use std::process::Command;

fn sweep(args: &[&str], csv: &Path) {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("sweep")
        .args(args)
        .arg("--csv")
        .arg(csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{e}"));
    d
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn one_and_two_threads_give_the_same_bytes() {
    let d = dir("threads");
    for preset in ["loiter-ratio", "gains-grid"] {
        let (a, b) = (
            d.join(format!("{preset}-1.csv")),
            d.join(format!("{preset}-2.csv")),
        );
        sweep(&[preset, "--threads", "1"], &a);
        sweep(&[preset, "--threads", "2"], &b);
        assert!(
            read(&a) == read(&b),
            "{preset}: CSV differs between 1 and 2 threads"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn shards_merge_into_the_unsharded_file() {
    let d = dir("shards");
    let whole = d.join("whole.csv");
    sweep(&["loiter-ratio"], &whole);
    let n = 3;
    let parts: Vec<PathBuf> = (0..n)
        .map(|i| {
            let p = d.join(format!("part{i}.csv"));
            sweep(&["loiter-ratio", "--shard", &format!("{i}/{n}")], &p);
            p
        })
        .collect();
    let merged = d.join("merged.csv");
    // Inputs in any order.
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("merge")
        .args([&parts[2], &parts[0], &parts[1]])
        .arg("-o")
        .arg(&merged)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        read(&whole) == read(&merged),
        "merged shards differ from the unsharded CSV"
    );

    // A missing shard is an error, and nothing is written.
    let incomplete = d.join("incomplete.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("merge")
        .args([&parts[0], &parts[1]])
        .arg("-o")
        .arg(&incomplete)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing"));
    assert!(!incomplete.exists());
    let _ = std::fs::remove_dir_all(&d);
}
