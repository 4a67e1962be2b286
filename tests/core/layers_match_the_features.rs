//! The layers match the features, read from the source (the builds of each
//! feature alone are `scripts/test.sh`'s): the picture's plain data
//! (`src/picture`) knows no GPU, egui or rerun, so the recorder draws it
//! without the app; the recorder knows nothing of the renderer or the app;
//! commands and their flags live only in `src/cli`, and no library error
//! (nothing outside `src/cli` and `src/main.rs`) names a command-line flag;
//! every colour the app's panels draw comes from the palette.

use std::path::{Path, PathBuf};

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("read src") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The code lines of a file (comments, doc comments and test modules
/// left out), with their line numbers.
fn code_lines(path: &Path) -> Vec<(usize, String)> {
    let text = std::fs::read_to_string(path).expect("read a source file");
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            break;
        }
        if t.starts_with("//") {
            continue;
        }
        out.push((i + 1, line.to_owned()));
    }
    out
}

fn rel(p: &Path) -> String {
    p.strip_prefix(src()).unwrap_or(p).display().to_string()
}

/// `(file:line, line)` of each code line under `dir` that contains any of
/// `needles`.
fn uses(dir: &Path, needles: &[&str]) -> Vec<String> {
    let mut hits = Vec::new();
    for f in rust_files(dir) {
        for (n, line) in code_lines(&f) {
            if needles.iter().any(|w| line.contains(w)) {
                hits.push(format!("{}:{n}: {}", rel(&f), line.trim()));
            }
        }
    }
    hits
}

#[test]
fn the_pictures_data_needs_no_gpu_egui_or_rerun() {
    let hits = uses(
        &src().join("picture"),
        &[
            "crate::render",
            "crate::ui",
            "crate::record",
            "eframe",
            "egui",
            "wgpu",
            "rerun",
        ],
    );
    assert!(
        hits.is_empty(),
        "src/picture reaches up:\n{}",
        hits.join("\n")
    );
}

#[test]
fn the_recorder_needs_neither_the_renderer_nor_the_app() {
    let hits = uses(
        &src().join("record"),
        &["crate::render", "crate::ui", "eframe", "egui", "wgpu"],
    );
    assert!(
        hits.is_empty(),
        "src/record needs the app:\n{}",
        hits.join("\n")
    );
}

#[test]
fn commands_and_their_flags_live_in_cli() {
    let mut hits = Vec::new();
    for f in rust_files(&src()) {
        let r = rel(&f);
        if r.starts_with("cli") || r == "main.rs" {
            continue;
        }
        for (n, line) in code_lines(&f) {
            if line.contains("clap::") || line.contains("#[arg(") || line.contains("#[command(") {
                hits.push(format!("{r}:{n}: {}", line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "clap outside src/cli:\n{}",
        hits.join("\n")
    );
}

/// Whether a line holds a string literal with a long flag in it
/// (`"--grid"`, `"lower --grid or"`); another program's command line
/// quoted in backticks (`` `vulkaninfo --summary` ``) is not ours.
fn names_a_flag(line: &str) -> bool {
    let (mut in_str, mut in_tick) = (false, false);
    let b = line.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' if in_str => i += 1,
            b'"' => in_str = !in_str,
            b'`' if in_str => in_tick = !in_tick,
            b'-' if in_str
                && !in_tick
                && b.get(i + 1) == Some(&b'-')
                && b.get(i + 2).is_some_and(u8::is_ascii_lowercase) =>
            {
                return true;
            }
            _ => {}
        }
        i += 1;
    }
    false
}

#[test]
fn no_library_error_names_a_flag() {
    assert!(names_a_flag(r#"format!("--grid {n}: {e}")"#));
    assert!(!names_a_flag(r#"let a = b--c; "x-y""#));
    assert!(!names_a_flag(r#""(`vulkaninfo --summary` lists them)""#));
    let mut hits = Vec::new();
    for f in rust_files(&src()) {
        let r = rel(&f);
        if r.starts_with("cli") || r == "main.rs" {
            continue;
        }
        let lines = code_lines(&f);
        for (k, (n, line)) in lines.iter().enumerate() {
            // A string continued from the line before (`\` at its end).
            let continued = k > 0 && lines[k - 1].1.trim_end().ends_with('\\');
            let line = if continued {
                format!("\"{}", line.trim_start())
            } else {
                line.clone()
            };
            if names_a_flag(&line) {
                hits.push(format!("{r}:{n}: {}", line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "library strings that name a command-line flag:\n{}",
        hits.join("\n")
    );
}

#[test]
fn the_apps_colours_come_from_the_palette() {
    let mut hits = Vec::new();
    for name in ["controls.rs", "app.rs", "plots.rs", "world_view.rs"] {
        let f = src().join("ui").join(name);
        for (n, line) in code_lines(&f) {
            let literal = [
                "Color32::from_",
                "Color32::WHITE",
                "Color32::BLACK",
                "Color32::YELLOW",
            ]
            .iter()
            .any(|w| line.contains(w))
                || line.contains("Color32::RED")
                || line.contains("Color32::GREEN")
                || line.contains("Color32::GRAY")
                || line.contains("Rgba([");
            if literal {
                hits.push(format!("ui/{name}:{n}: {}", line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "colours not from the palette:\n{}",
        hits.join("\n")
    );
}
