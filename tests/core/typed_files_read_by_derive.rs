//! Scenario and sweep files read by serde's derives: a sweep's inline
//! `[base]` is placed at its line in the sweep file and said once; `[path]`
//! is a tagged table (keys of another shape named with their shape, keys
//! the shape needs named as such); `[guidance]` may be left out off circles.

use std::process::Command;

use circumnav::sim::Scenario;

const SWEEP: &str = r#"name = "t"
metric = "steady_rms_error"

[[axes]]
param = "guidance.g"
values = [0.5, 1.0]

[base]
dt_s = 0.1
duration_s = 10

[base.vehicle]
speed = 1
turn_rate_max_deg_s = 30
start = [5, 0]

[base.guidance]
standoff_radius = 5
g = "fast"

[[base.target.legs]]
speed = 0
duration_s = 1
"#;

const FLIGHT: &str = "dt_s = 0.1\nduration_s = 10\n[vehicle]\nspeed = 1\nturn_rate_max_deg_s = 30\nstart = [5, 0]\n[[target.legs]]\nspeed = 0\nduration_s = 1\n";

#[test]
fn a_bad_base_value_is_said_once_at_its_line_in_the_sweep_file() {
    let dir = std::env::temp_dir().join(format!("circumnav-basesweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join("s.toml");
    std::fs::write(&file, SWEEP).unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("sweep")
        .arg(&file)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    // `g = "fast"` is on line 19 of the sweep file.
    assert_eq!(SWEEP.lines().nth(18), Some("g = \"fast\""));
    assert!(
        err.contains("`guidance.g`") && err.contains("line 19"),
        "{err}"
    );
    assert_eq!(
        err.matches("\"fast\"").count(),
        1,
        "said more than once: {err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn read(text: &str) -> Result<Scenario, String> {
    Scenario::from_toml_str(text, "t.toml", "t").map_err(|e| e.to_string())
}

#[test]
fn guidance_may_be_left_out_off_circles_but_not_on_one() {
    let ellipse = format!("{FLIGHT}[path]\nshape = \"ellipse\"\na = 5\nb = 3\n");
    let s = read(&ellipse).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.guidance.g, 1.0);
    let e = read(FLIGHT).expect_err("a circle needs its radius");
    assert!(e.contains("`guidance.standoff_radius`"), "{e}");
}

#[test]
fn path_keys_are_named_by_the_file_and_their_shape() {
    let other = read(&format!(
        "{FLIGHT}[path]\nshape = \"ellipse\"\na = 5\nb = 3\nn = 3\n"
    ))
    .expect_err("n is the superellipse's");
    assert!(
        other.contains("`path.n`") && other.contains("belongs to superellipse"),
        "{other}"
    );
    let missing =
        read(&format!("{FLIGHT}[path]\nshape = \"ellipse\"\na = 5\n")).expect_err("b is required");
    assert!(
        missing.contains("`path.b`") && missing.contains("required for shape `ellipse`"),
        "{missing}"
    );
    let typed = read(&format!(
        "{FLIGHT}[path]\nshape = \"ellipse\"\na = 5\nb = \"x\"\n"
    ))
    .expect_err("b is a number");
    assert!(
        typed.contains("`path.b`") && typed.contains("line 13"),
        "{typed}"
    );
}

#[test]
fn written_files_read_back_bit_for_bit_on_every_shape() {
    for (kind, extra) in [
        ("ellipse", "a = 5\nb = 3\n"),
        ("superellipse", "a = 5\nb = 3\nn = 6\n"),
        ("line", "offset = 2\n"),
        (
            "lissajous",
            "ax = 8\nay = 4\nfx = 1\nfy = 2\nphase_deg = 30\n",
        ),
        ("expression", "phi = \"x^2 + y^2 - 9\"\n"),
    ] {
        let text = format!("{FLIGHT}[path]\nshape = \"{kind}\"\norientation_deg = 17\n{extra}");
        let s = read(&text).unwrap_or_else(|e| panic!("{kind}: {e}"));
        let written = s.to_toml_string();
        assert!(
            written.contains(&format!("shape = \"{kind}\"")),
            "{written}"
        );
        let back = read(&written).unwrap_or_else(|e| panic!("{kind}: {e}\n{written}"));
        assert_eq!(back, s, "{kind}:\n{written}");
    }
}
