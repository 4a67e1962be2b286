//! gvf-sum's whole vector (maths §2, Eq. 4) `G V_conv + H V_circ + L V_tv` at
//! points off the circle, against hand values, from the scalar code and from
//! the batch evaluator in f64 and in f32 on both code paths (the AVX2+FMA
//! kernel, where the CPU has it, and the generic one).
//!
//! Horizontal parts: `V_conv = −2 α1 d` with `α1 = ρ² − r²`;
//! `V_circ = (2 d_y, −2 d_x)` clockwise, negated counter-clockwise;
//! `V_tv = ((d·ċ)/ρ²) d`.

use circumnav::field::batch::{BatchSpec, Kernel};
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use glam::DVec2;

struct Case {
    what: &'static str,
    r: f64,
    g: f64,
    h: f64,
    l: f64,
    orbit: Orbit,
    cdot: DVec2,
    d: DVec2,
    want: DVec2,
}

fn cases() -> [Case; 4] {
    [
        // d = (2, 0), r = 1, G = H = L = 1, cw, still: α1 = 4 − 1 = 3,
        // V_conv = −2·3·(2, 0) = (−12, 0), V_circ = (0, −4), V_tv = 0:
        // V = (−12, −4).
        Case {
            what: "outside, still target",
            r: 1.0,
            g: 1.0,
            h: 1.0,
            l: 1.0,
            orbit: Orbit::Cw,
            cdot: DVec2::ZERO,
            d: DVec2::new(2.0, 0.0),
            want: DVec2::new(-12.0, -4.0),
        },
        // The same with ċ = (0.5, 0): d·ċ = 1, 1/4 · (2, 0) = (0.5, 0):
        // V = (−11.5, −4).
        Case {
            what: "outside, target moving east",
            r: 1.0,
            g: 1.0,
            h: 1.0,
            l: 1.0,
            orbit: Orbit::Cw,
            cdot: DVec2::new(0.5, 0.0),
            d: DVec2::new(2.0, 0.0),
            want: DVec2::new(-11.5, -4.0),
        },
        // d = (0, 0.5), r = 1, G = 0.5, H = 2, L = 3, cw, ċ = (1, 1):
        // α1 = 0.25 − 1 = −0.75, V_conv = −2·(−0.75)·(0, 0.5) = (0, 0.75),
        // G V_conv = (0, 0.375); V_circ = (2·0.5, −0) = (1, 0), H V_circ =
        // (2, 0); d·ċ = 0.5, 0.5/0.25 = 2, V_tv = (0, 1), L V_tv = (0, 3):
        // V = (2, 3.375).
        Case {
            what: "inside, all three gains",
            r: 1.0,
            g: 0.5,
            h: 2.0,
            l: 3.0,
            orbit: Orbit::Cw,
            cdot: DVec2::new(1.0, 1.0),
            d: DVec2::new(0.0, 0.5),
            want: DVec2::new(2.0, 3.375),
        },
        // Counter-clockwise: the circulation flips, H V_circ = (−2, 0):
        // V = (−2, 3.375).
        Case {
            what: "inside, ccw",
            r: 1.0,
            g: 0.5,
            h: 2.0,
            l: 3.0,
            orbit: Orbit::Ccw,
            cdot: DVec2::new(1.0, 1.0),
            d: DVec2::new(0.0, 0.5),
            want: DVec2::new(-2.0, 3.375),
        },
    ]
}

#[test]
fn gvf_sum_gives_the_hand_values_on_every_code_path() {
    for c in cases() {
        let cfg = FieldConfig {
            guidance: GuidanceParams {
                standoff_radius: Some(c.r),
                g: c.g,
                h: c.h,
                l: c.l,
                plane_offset: 1.0,
                orbit: c.orbit,
                ..Default::default()
            },
            vehicle_speed: 1.0,
            ..Default::default()
        };
        let target = TargetState {
            position: DVec2::new(-3.0, 2.0),
            velocity: c.cdot,
        };
        let p = target.position + c.d;
        let law = cfg
            .part(LawKind::GvfSum.law(), Part::Law, &target, p)
            .unwrap_or_default();
        assert!(
            (law - c.want).length() <= 1e-12 * c.want.length(),
            "{}: scalar {law}, by hand {}",
            c.what,
            c.want
        );
        let unit = c.want / c.want.length();
        for part in [Part::Law, Part::Total] {
            let want = if part == Part::Law { c.want } else { unit };
            let spec = BatchSpec {
                config: &cfg,
                target,
                law: LawKind::GvfSum.law(),
                part,
            };
            for kernel in [Kernel::Auto, Kernel::Generic] {
                // 9 copies of the point: one group of eight and a tail.
                let (mut ox, mut oy) = (vec![0.0; 9], vec![0.0; 9]);
                spec.eval_with(kernel, &[p.x; 9], &[p.y; 9], &mut ox, &mut oy)
                    .unwrap_or_else(|e| panic!("{e}"));
                let (x32, y32) = (p.x as f32, p.y as f32);
                let (mut fx, mut fy) = (vec![0.0f32; 9], vec![0.0f32; 9]);
                spec.eval_with(kernel, &[x32; 9], &[y32; 9], &mut fx, &mut fy)
                    .unwrap_or_else(|e| panic!("{e}"));
                for i in 0..9 {
                    let what = format!("{} {part:?} {kernel:?} [{i}]", c.what);
                    let got = DVec2::new(ox[i], oy[i]);
                    assert!(
                        (got - want).length() <= 1e-12 * want.length(),
                        "{what}: f64 {got}, by hand {want}"
                    );
                    let got = DVec2::new(f64::from(fx[i]), f64::from(fy[i]));
                    assert!(
                        (got - want).length() <= 1e-5 * want.length(),
                        "{what}: f32 {got}, by hand {want}"
                    );
                }
            }
        }
    }
}
