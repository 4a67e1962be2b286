//! Fly a guidance law of your own beside the three built-in ones, through the
//! same world, obstacles and metrics.
//!
//! ```text
//! cargo run --release --example custom_law [scenario-or-preset]
//! ```
//!
//! The law here is a "look-ahead circle" field: steer towards the point of the
//! standoff circle a fixed angle ahead of the vehicle's own bearing, plus the
//! target's velocity (like Lyapunov's `add` mode).

use circumnav::field::{BuiltinLaw, FieldConfig, GuidanceLaw, LawSample, Orbit, TargetState};
use circumnav::report::RunReport;
use circumnav::sim::World;
use glam::DVec2;

/// Aim at the circle point `lead_rad` ahead (in the orbit direction).
struct LookAhead {
    lead_rad: f64,
}

impl GuidanceLaw for LookAhead {
    fn name(&self) -> &str {
        "look-ahead"
    }

    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        let g = &config.guidance;
        let d = p - target.position;
        let sign = if g.orbit == Orbit::Ccw { 1.0 } else { -1.0 };
        let bearing = d.y.atan2(d.x) + sign * self.lead_rad;
        let r = config.circle_radius().unwrap_or(config.vehicle_speed);
        let aim = target.position + r * DVec2::from_angle(bearing);
        let to_aim = (aim - p).normalize_or_zero() * config.vehicle_speed;
        LawSample {
            vector: to_aim + target.velocity - config.wind,
            exact_fallback: false,
        }
    }
}

fn main() -> anyhow::Result<()> {
    let name = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "seed-pulse".to_owned());
    let scenario = circumnav::presets::load_scenario(&name)?.scenario;
    let mut laws: Vec<Box<dyn GuidanceLaw>> = scenario
        .laws
        .iter()
        .map(|&k| Box::new(BuiltinLaw(k)) as Box<dyn GuidanceLaw>)
        .collect();
    laws.push(Box::new(LookAhead { lead_rad: 0.6 }));
    let mut world = World::with_laws(&scenario, laws);
    world.run_to_end();
    print!("{}", RunReport::new(&world).to_table());
    Ok(())
}
