//! `circumnav field` with good input exits 0 and writes a PNG of the asked
//! size (and nothing else) — for a field and for the activation curves.

use std::process::Command;

fn run(tag: &str, args: &[&str], size: [u32; 2]) {
    let dir = std::env::temp_dir().join(format!("circumnav-field-ok-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let png = dir.join("f.png");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("field")
        .args(args)
        .arg("--png")
        .arg(&png)
        .output()
        .expect("run circumnav");
    assert!(
        out.status.success(),
        "{tag}: {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&png).expect("a PNG").to_rgba8();
    assert_eq!([img.width(), img.height()], size, "{tag}");
    let names: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names.len(), 1, "{tag}: {names:?}");
    // Not a blank picture: the viridis arrows or the curves are there.
    let coloured = img
        .pixels()
        .filter(|p| {
            let [r, g, b, _] = p.0;
            r.max(g).max(b) - r.min(g).min(b) > 60
        })
        .count();
    assert!(coloured > 500, "{tag}: only {coloured} coloured pixels");
}

#[test]
fn field_png() {
    run(
        "field",
        &[
            "seed-obstacles",
            "--law",
            "gvf-normalized",
            "--part",
            "total",
            "--grid",
            "20",
            "--size",
            "320x240",
            "--time",
            "20",
            "--trajectory",
            "--unit-arrows",
            "--color-scale",
            "linear",
            "--extent",
            "-20,30,-20,25",
        ],
        [320, 240],
    );
}

#[test]
fn activation_png() {
    run(
        "activation",
        &["seed-obstacles", "--activation", "--size", "300x200"],
        [300, 200],
    );
}
