//! The basin's CSV (one row per start and law, the columns of maths §11.2),
//! its per-cell summary, and the limits refused up front with the estimate.

use crate::common;

use circumnav::field::LawKind;
use circumnav::sim::basin::{self, BasinError, BasinGrid};
use circumnav::sim::batch::Precision;

#[test]
fn csv_has_one_row_per_start_and_law() {
    let s = common::preset("seed-obstacles");
    let g = BasinGrid::new(BasinGrid::default_extent(&s), 6, 4).expect("grid");
    let laws = [LawKind::GvfSum, LawKind::Lyapunov];
    let b = basin::compute(&s, &laws, &g, Precision::F32, None, None).expect("basin");
    let mut out = Vec::new();
    basin::write_csv(&b, &mut out).expect("write");
    let text = String::from_utf8(out).expect("utf8");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("law,x,y,heading_deg,verdict,convergence_time_s,min_obstacle_distance")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 6 * 6 * 4 * 2);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 7, "{r:?}");
        let law = if i < 144 { "gvf-sum" } else { "lyapunov" };
        assert_eq!(r[0], law);
        assert!(["converged", "collided", "not-converged"].contains(&r[4]));
        assert_eq!(r[4] == "converged", !r[5].is_empty(), "{r:?}");
        let d: f64 = r[6].parse().expect("distance");
        assert_eq!(r[4] == "collided", d < 0.0, "{r:?}");
        let h: f64 = r[3].parse().expect("heading");
        assert_eq!(h, 90.0 * (i % 4) as f64);
    }
    // No obstacles: the last column is empty.
    let s = common::preset("seed-pulse");
    let b = basin::compute(&s, &laws[..1], &g, Precision::F32, None, None).expect("basin");
    let mut out = Vec::new();
    basin::write_csv(&b, &mut out).expect("write");
    let text = String::from_utf8(out).expect("utf8");
    assert!(text.lines().skip(1).all(|l| l.ends_with(',')));
}

#[test]
fn cell_summary_share_and_median() {
    let s = common::preset("seed-pulse");
    let g = BasinGrid::new(BasinGrid::default_extent(&s), 4, 6).expect("grid");
    let b = basin::compute(
        &s,
        &[LawKind::GvfNormalized],
        &g,
        Precision::F64,
        None,
        None,
    )
    .expect("basin");
    let b = &b[0];
    for iy in 0..4 {
        for ix in 0..4 {
            let cell = b.cell(ix, iy);
            assert_eq!(cell.len(), 6);
            let mut t: Vec<f64> = cell.iter().filter_map(|o| o.convergence_time_s).collect();
            t.sort_by(f64::total_cmp);
            let sum = b.summary(ix, iy);
            assert_eq!(sum.converged_share, t.len() as f64 / 6.0);
            match t.len() {
                0 => assert_eq!(sum.median_convergence_time_s, None),
                n if n % 2 == 1 => assert_eq!(sum.median_convergence_time_s, Some(t[n / 2])),
                n => assert_eq!(
                    sum.median_convergence_time_s,
                    Some(0.5 * (t[n / 2 - 1] + t[n / 2]))
                ),
            }
        }
    }
}

#[test]
fn limits_are_refused_with_the_estimate() {
    let e = [0.0, 1.0, 0.0, 1.0];
    assert!(matches!(BasinGrid::new(e, 0, 8), Err(BasinError::Grid(0))));
    assert!(matches!(
        BasinGrid::new(e, 1025, 8),
        Err(BasinError::Grid(1025))
    ));
    assert!(BasinGrid::new(e, 1024, 8).is_ok());
    assert!(matches!(
        BasinGrid::new(e, 8, 0),
        Err(BasinError::Headings(0))
    ));
    assert!(matches!(
        BasinGrid::new(e, 8, 361),
        Err(BasinError::Headings(361))
    ));
    assert!(BasinGrid::new(e, 8, 360).is_ok());
    for bad in [
        [1.0, 1.0, 0.0, 1.0],
        [2.0, 1.0, 0.0, 1.0],
        [0.0, 1.0, 3.0, -1.0],
    ] {
        assert!(matches!(
            BasinGrid::new(bad, 8, 8),
            Err(BasinError::Extent(_))
        ));
    }
    assert!(matches!(
        BasinGrid::new([0.0, f64::NAN, 0.0, 1.0], 8, 8),
        Err(BasinError::Extent(_))
    ));
    // 1024² × 360 starts × 3000 steps ≈ 1.13e12.
    let g = BasinGrid::new(e, 1024, 360).expect("grid");
    let err = g.check_size(1, 3000, false).expect_err("too big");
    assert!(err.to_string().contains("1.132e12"), "{err}");
    // 256² × 8 × 3000 ≈ 1.6e9 steps, fine; its CSV (524,288 rows) too.
    let g = BasinGrid::new(e, 256, 8).expect("grid");
    assert!(g.check_size(3, 3000, true).is_ok());
    // 1024² × 360 rows ≈ 3.4e10 bytes of CSV, with few steps.
    let g = BasinGrid::new(e, 1024, 360).expect("grid");
    assert!(matches!(
        g.check_size(1, 1, true),
        Err(BasinError::CsvTooBig { .. })
    ));
    assert!(g.check_size(1, 1, false).is_ok());
}
