//! Maths §12: vehicles started out of order can settle evenly spaced but in
//! the wrong order (every ring sum cancels); `order_ok` says so, and the
//! same flight started in order is `order_ok = true`.

use crate::common;

use circumnav::sim::World;
use common::formation::{R, on_circle, parse, still_target};

fn fly(angles: [f64; 3]) -> Vec<circumnav::sim::formation::FormationMetrics> {
    let starts = format!(
        "[{}, {}, {}]",
        on_circle(R, angles[0]),
        on_circle(R, angles[1]),
        on_circle(R, angles[2])
    );
    let text = still_target(
        "\"gvf-sum\", \"lyapunov\"",
        200.0,
        &format!("[formation]\nvehicles = 3\nstarts = {starts}\n"),
    );
    let mut w = World::new(&parse(&text));
    w.run_to_end();
    (0..2)
        .map(|l| {
            w.formation_metrics(l)
                .unwrap_or_else(|| panic!("no formation"))
        })
        .collect()
}

#[test]
fn swapped_vehicles_are_reported_out_of_order() {
    // cw: the phase along the motion decreases the angle. In order:
    // vehicle i at −120° i. Swapped: vehicles 1 and 2 trade places.
    for (law, m) in fly([0.0, -240.0, -120.0]).iter().enumerate() {
        assert!(!m.order_ok, "law {law}: {m:?}");
        // Every sum cancels: evenly spaced, yet each edge is 120° off.
        let max = m.steady_phase_max_deg.unwrap_or(f64::NAN);
        assert!(max > 100.0, "law {law}: steady max {max}");
        assert_eq!(m.formation_time_s, None, "law {law}");
    }
    for (law, m) in fly([0.0, -120.0, -240.0]).iter().enumerate() {
        assert!(m.order_ok, "law {law}: {m:?}");
    }
}
