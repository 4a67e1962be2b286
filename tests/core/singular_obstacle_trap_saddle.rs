//! An obstacle beside the orbit makes a saddle in the total field (Eq. 22)
//! where its repulsion cancels the law: the point that traps vehicles
//! (maths §11.3). The law's own vector has no singular point there.

use crate::common;

use circumnav::field::singular::{self, SearchGrid, SingularKind};
use circumnav::field::{LawKind, Part};
use circumnav::sim::basin::BasinGrid;
use glam::DVec2;

#[test]
fn saddle_in_the_total_field_beside_the_obstacle() {
    let mut s = common::preset("seed-obstacles");
    s.target = circumnav::sim::TargetPath::still(DVec2::ZERO);
    // One obstacle just outside the orbit (r ≈ 4.29).
    s.obstacles.truncate(1);
    s.obstacles[0].center = DVec2::new(8.0, 0.0);
    let o = s.obstacles[0];
    let config = s.field_config();
    let target = circumnav::field::TargetState::default();
    let grid = SearchGrid {
        extent: BasinGrid::default_extent(&s),
        cells: 64,
    };
    for law in LawKind::SEED {
        let total = singular::find_in(&config, law.law(), Part::Total, &target, &grid);
        let saddles: Vec<_> = total
            .iter()
            .filter(|p| p.kind == SingularKind::Saddle)
            .collect();
        assert!(
            saddles
                .iter()
                .any(|p| (p.position - o.center).length() < o.radius && p.index == -1),
            "{law}: no saddle within R of the obstacle: {total:?}"
        );
        // At the saddle the field vanishes: the law's unit vector and the
        // repulsion cancel.
        for p in &saddles {
            let v = config
                .part(law.law(), Part::Total, &target, p.position)
                .expect("total");
            assert!(v.length() < 1e-6, "{law}: |V| = {} at {p:?}", v.length());
        }
        let own = singular::find_in(&config, law.law(), Part::Law, &target, &grid);
        assert!(
            own.iter()
                .all(|p| (p.position - o.center).length() > o.radius),
            "{law}: the law alone has a singular point near the obstacle: {own:?}"
        );
    }
}
