//! Inputs a new user tried, inside the documented limits, that broke the
//! program: each now flies or is refused naming its key.
//! - a superellipse with a huge `n` panicked in `PathGeometry::project`:
//!   `n` is now refused above 100 (naming `path.n`), and n = 100 flies and
//!   projects everywhere without a panic;
//! - `[formation.radio] delay_s = 1e9` aborted on an 80 GB allocation: a
//!   delay longer than the timeout is now an error naming it, and a delay
//!   of 1e9 with a longer timeout flies;
//! - a typed φ without a zero set near the target was flown as the unit
//!   circle: now an error naming `path.phi`;
//! - contradictory formations: errors (two leads for one pair; a loop of
//!   leads that does not close; delay > timeout) or warnings (a lead of 0:
//!   two vehicles asked for one place; one edge listed twice alike), as
//!   `sim::sanity` says why.

use crate::common;

use circumnav::field::path::PathGeometry;
use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::Precision;
use circumnav::sim::{Scenario, WarningKind, World, feasibility_warnings};
use common::formation::still_target;
use glam::DVec2;

fn parse(text: &str) -> Result<Scenario, String> {
    Scenario::from_toml_str(text, "limits", "limits").map_err(|e| e.to_string())
}

#[track_caller]
fn refused(text: &str, key: &str) -> String {
    let e = parse(text).expect_err("must be refused");
    assert!(e.contains(key), "the error does not name {key}: {e}");
    e
}

fn with_path(path: &str) -> String {
    still_target("\"gvf-sum\"", 20.0, "").replace(
        "[guidance]\nstandoff_radius = 4.285714285714286",
        &format!("[path]\n{path}\n[guidance]"),
    )
}

#[test]
fn superellipse_huge_n_is_refused_and_n_100_flies() {
    for n in ["1e5", "1e9", "100.5"] {
        let e = refused(
            &with_path(&format!(
                "shape = \"superellipse\"\na = 20.0\nb = 10.0\nn = {n}"
            )),
            "path.n",
        );
        assert!(e.contains("100"), "{e}");
    }
    let s = parse(&with_path(
        "shape = \"superellipse\"\na = 20.0\nb = 10.0\nn = 100.0",
    ))
    .expect("n = 100 is allowed");
    // Every point of a grid three sizes wide projects, finite, no panic.
    let g = s.geometry();
    for i in -30..=30 {
        for j in -30..=30 {
            let d = DVec2::new(f64::from(i) * 2.0, f64::from(j) * 1.0);
            if let Some(p) = g.project(d) {
                assert!(p.distance.is_finite(), "{d}: {p:?}");
            }
        }
    }
    let mut w = World::new(&s);
    w.run_to_end();
    assert!(w.flights()[0].vehicle.position.is_finite());
    // And its basin finishes (it used to panic in a worker and hang).
    let grid = BasinGrid::new(BasinGrid::default_extent(&s), 6, 2).expect("grid");
    let b = basin::compute(&s, &s.laws, &grid, Precision::F32, None, None).expect("basin");
    assert_eq!(b[0].outcomes.len(), 72);
}

#[test]
fn project_never_panics_on_a_superellipse_near_the_limit() {
    let p = circumnav::field::path::Path::new(
        circumnav::field::path::Shape::Superellipse {
            a: 1.0,
            b: 1.0,
            n: 100.0,
        },
        0.3,
    )
    .expect("path");
    let g = PathGeometry::new(&p).expect("geometry");
    for k in 0..2000 {
        let a = f64::from(k) * 0.0131;
        let r = 0.2 + f64::from(k % 37) * 0.05;
        let _ = g.project(DVec2::new(r * a.cos(), r * a.sin()));
    }
}

#[test]
fn radio_delay_longer_than_timeout_is_an_error_and_1e9_flies() {
    let f = |radio: &str| {
        still_target(
            "\"gvf-sum\"",
            5.0,
            &format!("[formation]\nvehicles = 3\n[formation.radio]\n{radio}\n"),
        )
    };
    let e = refused(&f("delay_s = 1e9"), "formation.radio.delay_s");
    assert!(e.contains("timeout"), "{e}");
    refused(
        &f("delay_s = 2.0\ntimeout_s = 1.5"),
        "formation.radio.delay_s",
    );
    // Equal is fine (news exactly timeout old is still used).
    parse(&f("delay_s = 1.5\ntimeout_s = 1.5")).expect("delay = timeout");
    // The documented maxima together fly (and allocate nothing huge).
    let s = parse(&f("delay_s = 1e9\ntimeout_s = 1e9")).expect("both 1e9");
    let mut w = World::new(&s);
    w.run_to_end();
    // No news arrives within 5 s: no correction at all.
    for fl in w.flights() {
        let c = fl.formation_command().expect("formation");
        assert_eq!(c.correction, 0.0);
    }
}

#[test]
fn typed_phi_without_a_zero_set_names_path_phi() {
    let e = refused(
        &with_path("shape = \"expression\"\nphi = \"x^2 + y^2 + 1\""),
        "path.phi",
    );
    assert!(e.contains("x^2 + y^2 + 1"), "{e}");
    // One that has a zero set is fine.
    parse(&with_path(
        "shape = \"expression\"\nphi = \"x^2 + y^2 - 25\"",
    ))
    .expect("a circle");
}

fn edges(list: &[(u64, u64, f64)]) -> String {
    let mut t = "[formation]\nvehicles = 3\ngraph = \"edges\"\n".to_owned();
    for (a, b, l) in list {
        t += &format!("[[formation.edges]]\nfrom = {a}\nto = {b}\nlead_deg = {l:?}\n");
    }
    still_target("\"gvf-sum\"", 5.0, &t)
}

fn edge_warnings(s: &Scenario) -> Vec<String> {
    feasibility_warnings(s)
        .into_iter()
        .filter(|w| w.code == WarningKind::FormationEdges)
        .map(|w| w.message)
        .collect()
}

#[test]
fn contradictory_formations_are_errors() {
    // The same edge twice with different leads.
    refused(
        &edges(&[(0, 1, 120.0), (1, 2, 120.0), (0, 1, 90.0)]),
        "formation.edges[2].lead_deg",
    );
    // 0→1 and 1→0 both leading by 120°: λ0 − λ1 = 120° and −120°.
    refused(
        &edges(&[(0, 1, 120.0), (1, 0, 120.0)]),
        "formation.edges[1].lead_deg",
    );
    // A loop whose leads add to 240°, not a whole turn.
    refused(
        &edges(&[(0, 1, 120.0), (1, 2, 120.0), (2, 0, 0.0)]),
        "formation.edges[2].lead_deg",
    );
    // Listed both ways consistently (120° and −120°), or a loop that
    // closes (3 × 120° = 360°): fine.
    let ok = parse(&edges(&[(0, 1, 120.0), (1, 0, -120.0), (1, 2, 120.0)])).expect("consistent");
    assert_eq!(edge_warnings(&ok).len(), 1, "{:?}", edge_warnings(&ok));
    let ring = parse(&edges(&[(0, 1, 120.0), (1, 2, 120.0), (2, 0, 120.0)])).expect("closes");
    assert!(
        edge_warnings(&ring).is_empty(),
        "{:?}",
        edge_warnings(&ring)
    );
}

#[test]
fn a_lead_of_zero_is_a_warning() {
    // Flying it is well defined (two vehicles share a place), so it flies,
    // with a word.
    let s = parse(&edges(&[(0, 1, 0.0), (1, 2, 120.0)])).expect("flies");
    let w = edge_warnings(&s);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("vehicles 0 and 1"), "{w:?}");
    // Implied by two edges adding up to a whole turn (240° + 120°: 0 and
    // 2 at one place), or by two leads over one vehicle (0 leads 1 by
    // 120°, 2 leads 1 by 120°).
    let s = parse(&edges(&[(0, 1, 240.0), (1, 2, 120.0)])).expect("flies");
    let w = edge_warnings(&s);
    assert!(w.len() == 1 && w[0].contains("vehicles 0 and 2"), "{w:?}");
    let s = parse(&edges(&[(0, 1, 120.0), (2, 1, 120.0)])).expect("flies");
    let w = edge_warnings(&s);
    assert!(w.len() == 1 && w[0].contains("vehicles 0 and 2"), "{w:?}");
}

#[test]
fn a_default_band_that_holds_the_start_is_said() {
    // An ellipse 1e9 long and 2000 wide: the default ε off circles is
    // 0.05 × its size = 5e7, so the start (−10, 0), 1000 from the curve
    // (the semi-axis b), is inside the band at once.
    let text = with_path("shape = \"ellipse\"\na = 5e8\nb = 1e3");
    let s = parse(&text).expect("flies");
    let w: Vec<_> = feasibility_warnings(&s)
        .into_iter()
        .filter(|w| w.code == WarningKind::EpsilonHoldsStart)
        .collect();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].message.contains("5e7") || w[0].message.contains("50000000"),
        "{w:?}"
    );
    // Given, or on a path the start is far from, there is nothing to say.
    let given = parse(&text.replace("dt_s = 0.1", "dt_s = 0.1\nepsilon = 10.0")).expect("flies");
    assert!(
        feasibility_warnings(&given)
            .iter()
            .all(|w| w.code != WarningKind::EpsilonHoldsStart)
    );
    let far = parse(&with_path("shape = \"ellipse\"\na = 40.0\nb = 20.0")).expect("flies");
    assert!(
        feasibility_warnings(&far)
            .iter()
            .all(|w| w.code != WarningKind::EpsilonHoldsStart)
    );
}
