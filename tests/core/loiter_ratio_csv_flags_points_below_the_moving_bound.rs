//! `circumnav sweep loiter-ratio --csv`: the points maths §5 warns about, and
//! only those, carry the warning in the CSV.
//!
//! The preset (maths §8): v = 5, ω_max = 0.35 rad/s, a target moving east at
//! 1 for ever, no wind, so |c| = 1 on every point. The bounds, by hand:
//! - `r < R_min`: never, the ratios start at 1;
//! - `|c| ≥ v`: never, 1 < 5;
//! - `r < (v + |c|)²/(v ω_max) = 36/(5 ω_max)`, i.e. with `R_min = 5/ω_max`,
//!   `r/R_min < 36/25 = 1.44`.
//!
//! The ratios are `1 + i/39` for `i = 0..39`; `1 + i/39 < 1.44` ⇔
//! `i < 17.16`: points 0–17 (ratios 1 to 1.4359) are flagged, 18–39
//! (1.4615 to 2) are not.

use std::process::Command;

#[test]
fn exactly_the_ratios_below_1_44_are_flagged() {
    let dir = std::env::temp_dir().join(format!("circumnav-loiter-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("lr.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(["sweep", "loiter-ratio", "--csv"])
        .arg(&csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(&dir);
    let mut lines = text.lines().skip(1); // the provenance comment
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
    };
    let (point, ratio, law, warnings) = (
        col("point"),
        col("standoff_ratio"),
        col("law"),
        col("warnings"),
    );
    let mut flagged = std::collections::BTreeSet::new();
    let mut rows = 0;
    for line in lines {
        let row: Vec<&str> = line.split(',').collect();
        assert_eq!(row.len(), header.len(), "{line}");
        rows += 1;
        let i: usize = row[point].parse().unwrap_or_else(|e| panic!("{line}: {e}"));
        let x: f64 = row[ratio].parse().unwrap_or_else(|e| panic!("{line}: {e}"));
        assert_close(x, 1.0 + i as f64 / 39.0, &format!("ratio of point {i}"));
        let codes: Vec<&str> = row[warnings].split(';').filter(|c| !c.is_empty()).collect();
        if x < 1.44 {
            assert_eq!(
                codes,
                ["moving-orbit-needs-more-turn-rate"],
                "point {i} ({}), r/R_min = {x} < 1.44",
                row[law]
            );
            flagged.insert(i);
        } else {
            assert!(
                codes.is_empty(),
                "point {i} ({}), r/R_min = {x} ≥ 1.44 warns: {codes:?}",
                row[law]
            );
        }
    }
    assert_eq!(rows, 40 * 3, "40 points, three laws");
    assert_eq!(flagged, (0..=17).collect(), "points flagged");
}

#[track_caller]
fn assert_close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1e-12, "{what}: {a} vs {b}");
}
