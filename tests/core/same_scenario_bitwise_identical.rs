//! Same scenario in, bit-identical numbers out: metrics and time series of two
//! runs agree to the bit, and so does the CLI's CSV.

use crate::common;

use circumnav::sim::World;

fn fly(name: &str) -> World {
    let mut w = World::new(&common::preset(name));
    w.record_series();
    w.run_to_end();
    w
}

#[test]
fn two_runs_agree_bit_for_bit() {
    for name in ["seed-pulse", "seed-obstacles", "seed-text"] {
        let (a, b) = (fly(name), fly(name));
        assert_eq!(format!("{:?}", a.metrics()), format!("{:?}", b.metrics()));
        for (fa, fb) in a.flights().iter().zip(b.flights()) {
            assert_eq!(fa.series().len(), 3000);
            for (x, y) in fa.series().iter().zip(fb.series()) {
                assert_eq!(x.position.x.to_bits(), y.position.x.to_bits());
                assert_eq!(x.position.y.to_bits(), y.position.y.to_bits());
                assert_eq!(x.heading.to_bits(), y.heading.to_bits());
                assert_eq!(x.radial_error.to_bits(), y.radial_error.to_bits());
            }
        }
    }
}

#[test]
fn the_csv_is_identical_across_runs() {
    let dir = std::env::temp_dir().join(format!("circumnav-bitwise-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = |name: &str| {
        let path = dir.join(name);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .args(["run", "seed-obstacles", "--csv"])
            .arg(&path)
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(&path).unwrap_or_else(|e| panic!("{e}"))
    };
    let (a, b) = (csv("a.csv"), csv("b.csv"));
    assert!(a == b, "CSV differs between two runs");
    let _ = std::fs::remove_dir_all(&dir);
}
