//! Three inputs the reading layer once answered badly (issue 17): a 100 kB
//! `phi` was refused but echoed whole; a whole-number key given `2.5` said
//! "expected i64"; a Lissajous with `fy = 3.14159` blamed `path.fx`.

use circumnav::sim::Scenario;

const BASE: &str = r#"
dt_s = 0.05
duration_s = 10
[guidance]
standoff_radius = 10
[vehicle]
speed = 1
turn_rate_max_deg_s = 30
start = [0, -20]
[target]
[[target.legs]]
speed = 0
duration_s = 1
"#;

fn refused(extra: &str) -> String {
    Scenario::from_toml_str(&format!("{BASE}{extra}"), "t.toml", "t")
        .expect_err("refused")
        .to_string()
}

#[test]
fn a_huge_phi_is_refused_in_one_short_line() {
    let phi = "x^2 + y^2 - 1 ".repeat(100_000 / 14);
    let e = refused(&format!(
        "[path]\nshape = \"expression\"\nphi = \"{phi}\"\n"
    ));
    assert!(e.contains("`path.phi`"), "{e}");
    assert!(e.len() < 600, "{} bytes: {}", e.len(), &e[..600]);
    assert!(
        e.contains(&format!("({} characters)", phi.chars().count())),
        "{e}"
    );
}

#[test]
fn a_fraction_for_a_whole_number_says_whole_number() {
    let e = refused("[estimate]\nseed = 2.5\n");
    assert!(e.contains("`estimate.seed`"), "{e}");
    assert!(e.contains("expected a whole number"), "{e}");
    assert!(!e.contains("i64"), "{e}");
    let e = refused("[formation]\nvehicles = 2.5\n");
    assert!(
        e.contains("`formation.vehicles`") && e.contains("a whole number"),
        "{e}"
    );
}

#[test]
fn a_lissajous_blames_the_frequency_that_is_not_whole() {
    let liss = |fx: &str, fy: &str| {
        refused(&format!(
            "[path]\nshape = \"lissajous\"\nax = 10\nay = 5\nfx = {fx}\nfy = {fy}\n"
        ))
    };
    let e = liss("1", "3.14159");
    assert!(e.contains("`path.fy` = 3.14159"), "{e}");
    let e = liss("3.14159", "1");
    assert!(e.contains("`path.fx` = 3.14159"), "{e}");
}
