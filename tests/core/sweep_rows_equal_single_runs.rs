//! A sweep's rows are exactly what `circumnav run` reports for the same
//! settings: each point's scenario, written out and flown on its own, gives
//! the same metrics bit for bit.

use std::process::Command;

use circumnav::sweep::{load_sweep, metrics};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
}

#[test]
fn loiter_ratio_rows_match_single_runs() {
    let dir = std::env::temp_dir().join(format!("circumnav-sweep-rows-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("lr.csv");
    let out = bin()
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
    let mut lines = text.lines().skip(1);
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 40 * 3);
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };

    let sweep = load_sweep("loiter-ratio").unwrap_or_else(|e| panic!("{e}"));
    for point in [0usize, 13, 39] {
        let s = sweep.scenario(point).unwrap_or_else(|e| panic!("{e}"));
        // The start follows the swept radius: x = −35 − r.
        assert_eq!(
            Some(s.vehicle.start.x),
            s.guidance.standoff_radius.map(|r| -35.0 - r)
        );
        let file = dir.join(format!("point{point}.toml"));
        std::fs::write(&file, s.to_toml_string()).unwrap_or_else(|e| panic!("{e}"));
        let out = bin()
            .arg("run")
            .arg(&file)
            .arg("--json")
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report: serde_json::Value =
            serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
        // serde_json's default float parser may miss by an ulp: read the
        // numbers' text from the output and parse it exactly.
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        let sections: Vec<&str> = stdout.split("\"law\": \"").skip(1).collect();
        for (li, law) in report["laws"]
            .as_array()
            .unwrap_or_else(|| panic!("no laws"))
            .iter()
            .enumerate()
        {
            let row = &rows[point * 3 + li];
            assert_eq!(row[col("point")], point.to_string());
            assert_eq!(row[col("law")], law["law"].as_str().unwrap_or_default());
            for m in metrics().map(|d| d.key) {
                let cell = row[col(m)];
                let text = sections[li]
                    .split(&format!("\"{m}\": "))
                    .nth(1)
                    .and_then(|t| t.split([',', '\n']).next())
                    .unwrap_or_else(|| panic!("no {m} in the JSON"));
                match law[m].as_f64().map(|_| {
                    text.parse::<f64>()
                        .unwrap_or_else(|e| panic!("{text}: {e}"))
                }) {
                    None => assert!(
                        cell.is_empty(),
                        "point {point} {m}: null in run, {cell} in sweep"
                    ),
                    Some(v) => {
                        let c: f64 = cell
                            .parse()
                            .unwrap_or_else(|e| panic!("point {point} {m}: {cell}: {e}"));
                        assert_eq!(
                            c.to_bits(),
                            v.to_bits(),
                            "point {point} {} {m}: sweep {c}, run {v}",
                            row[col("law")]
                        );
                    }
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
