//! A colour belongs to the law, not to its place in the scenario's list:
//! the scene (what the app, the PNGs and the recordings draw) gives each
//! built-in law's vehicle, trail and legend entry the law's own colour in
//! every scenario — gvf-normalized is the second law on `seed-pulse` and
//! the first on `figure8`, and orange on both — and a researcher's own law
//! a custom colour that no built-in law wears, wherever it stands.

use circumnav::choice::Choice as _;
use std::collections::BTreeMap;

use circumnav::field::{BuiltinLaw, GuidanceLaw, LawKind};
use circumnav::picture::palette::{self, LawHue, Rgba};
use circumnav::picture::scene::{Role, Scene, Trails};
use circumnav::sim::World;

use crate::common;

/// Each flight's law name → the colour of its vehicle, trail and legend
/// entry in the scene of `world` flown 20 steps (all three must agree).
fn scene_colours(mut world: World) -> BTreeMap<String, Rgba> {
    world.record_series();
    for _ in 0..20 {
        world.step();
    }
    let world = &world;
    let scene = Scene::world(world, Trails::Series, true);
    let mut out = BTreeMap::new();
    for f in world.flights() {
        let vehicle: Vec<Rgba> = scene
            .items_of(Role::Vehicle(f.id))
            .map(|i| i.color)
            .collect();
        let trail: Vec<Rgba> = scene.items_of(Role::Trail(f.id)).map(|i| i.color).collect();
        assert_eq!(vehicle.len(), 1, "{}: one vehicle", f.name());
        assert_eq!(
            trail,
            vehicle,
            "{}: the trail in the vehicle's colour",
            f.name()
        );
        assert!(
            scene.legend.iter().any(|(_, c)| *c == vehicle[0]),
            "{}: a legend entry in its colour",
            f.name()
        );
        if f.id.vehicle == 0 {
            out.insert(f.name().to_owned(), vehicle[0]);
        } else {
            // A formation's later vehicles: lighter shades of the first's.
            let first = out[f.name()];
            assert_eq!(
                vehicle[0],
                palette::vehicle_color(
                    LawHue::in_world(world, f.id.law),
                    f.id.vehicle,
                    world.vehicles_per_law()
                )
            );
            assert_ne!(vehicle[0], first, "{}: vehicle {}", f.name(), f.id.vehicle);
        }
    }
    out
}

#[test]
fn a_built_in_law_has_one_colour_in_every_preset() {
    let mut seen: BTreeMap<String, (Rgba, &str)> = BTreeMap::new();
    for (name, _) in circumnav::presets::SCENARIO_PRESETS {
        let world = World::new(&common::preset(name));
        for (law, colour) in scene_colours(world) {
            let kind = LawKind::ALL
                .iter()
                .copied()
                .find(|k| k.name() == law)
                .expect("presets fly built-in laws");
            assert_eq!(colour, palette::law_color(kind), "{name}: {law}");
            if let Some((before, there)) = seen.get(&law) {
                assert_eq!(colour, *before, "{law}: one colour on {there} and {name}");
            }
            seen.insert(law, (colour, name));
        }
    }
    assert!(
        seen.len() >= 4,
        "every built-in law flies in some preset: {seen:?}"
    );
}

#[test]
fn gvf_normalized_is_orange_first_or_second() {
    let seed = scene_colours(World::new(&common::preset("seed-pulse")));
    let figure8 = scene_colours(World::new(&common::preset("figure8")));
    let orange = palette::law_color(LawKind::GvfNormalized);
    assert_eq!(seed["gvf-normalized"], orange, "second on seed-pulse");
    assert_eq!(figure8["gvf-normalized"], orange, "first on figure8");
    assert_ne!(
        figure8["gvf-normalized"], seed["gvf-sum"],
        "not the first place's colour"
    );
    assert_eq!(palette::to_u8(orange), [230, 115, 0, 255]);
}

/// A law of the researcher's own (a built-in law renamed, so that it has
/// no built-in identity).
struct Own(BuiltinLaw, &'static str);

impl GuidanceLaw for Own {
    fn name(&self) -> &str {
        self.1
    }

    fn law_vector(
        &self,
        config: &circumnav::field::FieldConfig,
        target: &circumnav::field::TargetState,
        p: glam::DVec2,
    ) -> circumnav::field::LawSample {
        self.0.law_vector(config, target, p)
    }
}

#[test]
fn a_custom_law_gets_its_own_colour_wherever_it_stands() {
    let s = common::preset("seed-pulse");
    let builtin = |k: LawKind| -> Box<dyn GuidanceLaw> { Box::new(BuiltinLaw(k)) };
    let own = |name| -> Box<dyn GuidanceLaw> { Box::new(Own(BuiltinLaw(LawKind::GvfSum), name)) };
    // The custom laws first and in the middle, the built-in ones after.
    let world = World::with_laws(
        &s,
        vec![
            own("mine"),
            builtin(LawKind::Lyapunov),
            own("yours"),
            builtin(LawKind::GvfNormalized),
        ],
    );
    let c = scene_colours(world);
    assert_eq!(c["lyapunov"], palette::law_color(LawKind::Lyapunov));
    assert_eq!(
        c["gvf-normalized"],
        palette::law_color(LawKind::GvfNormalized)
    );
    assert_eq!(c["mine"], LawHue::Custom(0).color());
    assert_eq!(c["yours"], LawHue::Custom(1).color());
    let builtins: Vec<[u8; 4]> = LawKind::ALL
        .iter()
        .copied()
        .map(|k| palette::to_u8(palette::law_color(k)))
        .collect();
    for name in ["mine", "yours"] {
        assert!(
            !builtins.contains(&palette::to_u8(c[name])),
            "{name} wears a built-in law's colour: {:?}",
            c[name]
        );
    }
    assert_ne!(c["mine"], c["yours"]);
}
