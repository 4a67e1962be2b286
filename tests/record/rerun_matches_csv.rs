//! The recording's numbers are the CLI's: the logged radial error equals the
//! `--csv` column bit for bit, one row per simulation step (N rows; the
//! initial state is not a sample).

use crate::rerun_common;

use std::collections::BTreeMap;

use rerun_common::*;

#[test]
fn radial_error_equals_the_csv_bit_for_bit() {
    let dir = Scratch::new("rerun-csv");
    let rrd = dir.path("run.rrd");
    let csv = dir.path("run.csv");
    let out = circumnav(
        &[
            "run",
            "seed-pulse",
            "--rrd",
            rrd.to_str().expect("path"),
            "--csv",
            csv.to_str().expect("path"),
        ],
        &[],
    );
    assert!(out.status.success(), "circumnav failed: {}", stderr(&out));
    assert_verified(&rrd);

    let text = std::fs::read_to_string(&csv).expect("read the CSV");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("CSV column {name} in {header:?}"))
    };
    let (law_col, t_col, err_col) = (col("law"), col("t"), col("radial_error"));
    let mut from_csv: BTreeMap<String, Vec<(i64, u64)>> = BTreeMap::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let t: f64 = f[t_col].parse().expect("t");
        let e: f64 = f[err_col].parse().expect("radial_error");
        let rows = from_csv.entry(f[law_col].to_owned()).or_default();
        let k = rows.len() as i64 + 1;
        assert_eq!(t, k as f64 * 0.1, "CSV row {k} of {} is t_k", f[law_col]);
        rows.push((k, e.to_bits()));
    }

    let rec = read(&rrd);
    assert_eq!(
        rec.radial_error_bits.keys().collect::<Vec<_>>(),
        from_csv.keys().collect::<Vec<_>>(),
        "the same laws"
    );
    for (law, rows) in &from_csv {
        assert_eq!(rows.len() as u64, SEED_PULSE_STEPS, "{law}: CSV rows");
        let logged = &rec.radial_error_bits[law];
        assert_eq!(
            logged.len(),
            rows.len(),
            "{law}: one logged row per CSV row"
        );
        for (a, b) in logged.iter().zip(rows) {
            assert_eq!(
                a,
                b,
                "{law} step {}: logged {} vs CSV {}",
                b.0,
                f64::from_bits(a.1),
                f64::from_bits(b.1)
            );
        }
    }
}
