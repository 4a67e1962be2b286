//! Singular points (maths §11.3): kind and index against hand-worked
//! Jacobians — star nodes (discriminant 0), near-zero determinants, and
//! the figure-8s' crossings and lobes under gvf-sum.

use circumnav::field::path::{Path, Shape};
use circumnav::field::singular::{self, SearchGrid, SingularKind, SingularPoint, kind_of};
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use glam::DVec2;

#[test]
fn kinds_of_hand_jacobians() {
    use SingularKind as K;
    // Star nodes: J = ∓I, tr² − 4 det = 4 − 4 = 0 (a node, not a focus).
    assert_eq!(kind_of(-1.0, 0.0, 0.0, -1.0), K::StableNode);
    assert_eq!(kind_of(2.0, 0.0, 0.0, 2.0), K::UnstableNode);
    // A shear of a star node: [[−1, 1], [0, −1]], det 1, tr −2, disc 0.
    assert_eq!(kind_of(-1.0, 1.0, 0.0, -1.0), K::StableNode);
    // det < 0: saddle; [[0, 1], [−1, 0]]: centre; complex with tr < 0.
    assert_eq!(kind_of(1.0, 0.0, 0.0, -1.0), K::Saddle);
    assert_eq!(kind_of(0.0, 1.0, -1.0, 0.0), K::Centre);
    assert_eq!(kind_of(-1.0, 2.0, -2.0, -1.0), K::StableFocus);
    assert_eq!(kind_of(1.0, -2.0, 2.0, 1.0), K::UnstableFocus);
    // Near-zero determinants: |det| ≤ 1e-8 |J|² is degenerate; 1e-7 is not.
    assert_eq!(kind_of(1.0, 0.0, 0.0, 1e-9), K::Degenerate);
    assert_eq!(kind_of(1.0, 0.0, 0.0, -1e-9), K::Degenerate);
    assert_eq!(kind_of(1.0, 0.0, 0.0, 1e-7), K::UnstableNode);
    assert_eq!(kind_of(1.0, 0.0, 0.0, -1e-7), K::Saddle);
    // Rank one: [[1, 1], [1, 1]], det 0.
    assert_eq!(kind_of(1.0, 1.0, 1.0, 1.0), K::Degenerate);
    assert_eq!(kind_of(0.0, 0.0, 0.0, 0.0), K::Degenerate);
}

fn grid(h: f64, cells: u32) -> SearchGrid {
    SearchGrid {
        extent: [-h, h, -h, h],
        cells,
    }
}

#[track_caller]
fn one(points: &[SingularPoint], at: DVec2, index: i32, kind: SingularKind) {
    let p = points
        .iter()
        .find(|p| (p.position - at).length() < 1e-6)
        .unwrap_or_else(|| panic!("no singular point at {at}: {points:?}"));
    assert_eq!((p.index, p.kind), (index, kind), "at {at}: {p:?}");
}

#[test]
fn synthetic_fields_with_known_zeros() {
    // F = −(p − c): a stable star node at c, index +1.
    let c = DVec2::new(0.7, -1.3);
    let star = |p: DVec2| -(p - c);
    let pts = singular::find(&star, &grid(4.0, 16));
    assert_eq!(pts.len(), 1, "{pts:?}");
    one(&pts, c, 1, SingularKind::StableNode);
    // F = (x² − 1, y): zeros (±1, 0), J = [[2x, 0], [0, 1]]: at (1, 0) an
    // unstable node (+1), at (−1, 0) a saddle (−1).
    let f = |p: DVec2| DVec2::new(p.x * p.x - 1.0, p.y);
    let pts = singular::find(&f, &grid(3.0, 24));
    assert_eq!(pts.len(), 2, "{pts:?}");
    one(&pts, DVec2::new(1.0, 0.0), 1, SingularKind::UnstableNode);
    one(&pts, DVec2::new(-1.0, 0.0), -1, SingularKind::Saddle);
    // F = (x, 1e-9 y): index +1, but a determinant of 1e-9: degenerate.
    let flat = |p: DVec2| DVec2::new(p.x, 1e-9 * p.y);
    let pts = singular::find(&flat, &grid(2.0, 8));
    assert_eq!(pts.len(), 1, "{pts:?}");
    one(&pts, DVec2::ZERO, 1, SingularKind::Degenerate);
}

fn config(shape: Shape, h: f64) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            g: 1.0,
            h,
            l: 1.0,
            plane_offset: 1.0,
            orbit: Orbit::Ccw,
            ..Default::default()
        },
        path: Some(Path::new(shape, 0.0).expect("path")),
        vehicle_speed: 1.0,
        ..Default::default()
    }
}

#[test]
fn gerono_figure_8_under_gvf_sum() {
    // gvf-sum is (−Gφ I + Hs R90)∇φ, and that matrix has det G²φ² + H² > 0:
    // it vanishes exactly where ∇φ = 0. Gerono a = 20,
    // φ = x⁴/a² − x² + y²: ∇φ = (4x³/a² − 2x, 2y) = 0 at (0, 0) and
    // (±a/√2, 0).
    // At the crossing φ ≈ y² − x², ∇φ ≈ (−2x, 2y), so J = Hs[[0, −2],
    // [−2, 0]] (the φ∇φ term is cubic): det −4: a saddle, index −1.
    // At (±a/√2, 0): φ = −a²/4 = −100, Hessian diag(12x²/a² − 2, 2) =
    // diag(4, 2), J = (100 I + R90)·diag(4, 2) = [[400, −2], [4, 200]]:
    // tr 600, det 80008, tr² − 4 det = 39968 > 0: an unstable node, +1.
    let cfg = config(Shape::Gerono { a: 20.0 }, 1.0);
    let target = TargetState::default();
    let pts = singular::find_in(
        &cfg,
        LawKind::GvfSum.law(),
        Part::Law,
        &target,
        &grid(30.0, 64),
    );
    let x = 20.0 / 2f64.sqrt();
    assert_eq!(pts.len(), 3, "{pts:?}");
    one(&pts, DVec2::ZERO, -1, SingularKind::Saddle);
    one(&pts, DVec2::new(x, 0.0), 1, SingularKind::UnstableNode);
    one(&pts, DVec2::new(-x, 0.0), 1, SingularKind::UnstableNode);
}

#[test]
fn cassini_figure_8_under_gvf_sum() {
    // Cassini a = b = 10 (the lemniscate): ∇φ = 0 at (0, 0) and the foci
    // (±a, 0). Near the crossing φ ≈ 2(y² − x²): a saddle, −1. At a focus
    // φ = −a⁴/b² = −100, Hessian = diag(8, 8) (hxx = (2(P + Q) +
    // 8(x² − a²))/b² = 2·4a²/a² = 8, hyy = 2(P + Q)/b² = 8), so with
    // G = 1, H = 30: J = 8(100 I + 30 R90) = [[800, −240], [240, 800]]:
    // eigenvalues 8(100 ± 30i): an unstable focus, +1 (H = 30 keeps the
    // discriminant, −230400, well clear of 0 for the numerical Jacobian).
    let cfg = config(Shape::Cassini { a: 10.0, b: 10.0 }, 30.0);
    let target = TargetState {
        position: DVec2::new(2.0, -1.0),
        velocity: DVec2::ZERO,
    };
    let pts = singular::find_in(
        &cfg,
        LawKind::GvfSum.law(),
        Part::Law,
        &target,
        &grid(20.0, 64),
    );
    let c = target.position;
    assert_eq!(pts.len(), 3, "{pts:?}");
    one(&pts, c, -1, SingularKind::Saddle);
    one(
        &pts,
        c + DVec2::new(10.0, 0.0),
        1,
        SingularKind::UnstableFocus,
    );
    one(
        &pts,
        c + DVec2::new(-10.0, 0.0),
        1,
        SingularKind::UnstableFocus,
    );
}
