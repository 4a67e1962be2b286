//! Issue 13's reports: `circumnav run formation-3 --json` has
//! `laws[i].formation` with the §12 metrics and each vehicle's §7 ones; the
//! CSV has one row per step per law per vehicle with each edge's phase
//! error; the text table has the formation rows; a scenario without a
//! formation keeps its JSON without `formation`.

use std::process::Command;

fn circumnav(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn json_csv_and_table_carry_the_formation() {
    let dir = std::env::temp_dir().join(format!("circumnav-formation-rep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("f3.csv");
    let csv_arg = csv.display().to_string();
    let json = circumnav(&[
        "run",
        "formation-3",
        "--duration",
        "30",
        "--json",
        "--csv",
        &csv_arg,
    ]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}"));
    let laws = v["laws"].as_array().unwrap_or_else(|| panic!("no laws"));
    assert_eq!(laws.len(), 3, "one entry per law");
    for l in laws {
        let f = &l["formation"];
        for key in [
            "formation_time_s",
            "steady_phase_rms_deg",
            "steady_phase_max_deg",
            "min_separation",
        ] {
            // Present, as a number or (not yet measured) null: `get` alone
            // is Some for a null too.
            assert!(
                f.as_object().is_some_and(|o| o.contains_key(key))
                    && (f[key].is_f64() || f[key].is_null()),
                "no {key} in {f}"
            );
        }
        // 30 s: the steady window (from 22.6 s here) has started, so its
        // figures are numbers; and the vehicles have flown apart.
        assert!(f["steady_phase_rms_deg"].is_f64(), "{f}");
        assert!(f["steady_phase_max_deg"].is_f64(), "{f}");
        assert!(f["min_separation"].as_f64().is_some_and(|d| d > 0.0), "{f}");
        assert!(f["order_ok"].is_boolean());
        let vehicles = f["vehicles"]
            .as_array()
            .unwrap_or_else(|| panic!("no vehicles"));
        assert_eq!(vehicles.len(), 3);
        // Vehicle 0's figures are the law's own.
        assert_eq!(vehicles[0]["steady_rms_error"], l["steady_rms_error"]);
        assert_eq!(vehicles[0]["samples"], 300);
    }
    let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
    let mut lines = text.lines();
    assert!(lines.next().is_some_and(|l| l.starts_with("# circumnav ")));
    let header = lines.next().unwrap_or_default();
    assert!(header.starts_with("t,law,vehicle,x,y"), "{header}");
    assert!(
        header.ends_with(",e_0_1_deg,e_0_2_deg,e_1_2_deg"),
        "{header}"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 300 * 3 * 3, "steps × laws × vehicles");
    let cols = header.split(',').count();
    assert!(rows.iter().all(|r| r.split(',').count() == cols));
    // Step-major, then law, then vehicle.
    let key = |r: &str| r.split(',').take(3).collect::<Vec<_>>().join(",");
    assert_eq!(key(rows[0]), "0.1,gvf-sum,0");
    assert_eq!(key(rows[2]), "0.1,gvf-sum,2");
    assert_eq!(key(rows[3]), "0.1,gvf-normalized,0");
    assert_eq!(key(rows[9]), "0.2,gvf-sum,0");
    // The three vehicles of a law share that step's edge errors.
    let edges = |r: &str| {
        r.rsplitn(4, ',')
            .take(3)
            .map(str::to_owned)
            .collect::<Vec<_>>()
    };
    assert_eq!(edges(rows[0]), edges(rows[1]));

    let table = circumnav(&["run", "formation-3", "--duration", "30"]);
    for label in [
        "formation time (s)",
        "steady phase rms (°)",
        "order ok",
        "vehicle 2 steady rms error",
    ] {
        assert!(table.contains(label), "no {label} in\n{table}");
    }

    let plain = circumnav(&["run", "seed-pulse", "--duration", "30", "--json"]);
    assert!(!plain.contains("formation"), "{plain}");
}
