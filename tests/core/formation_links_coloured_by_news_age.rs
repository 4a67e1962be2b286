//! A formation's radio links in the one scene (issue 19, item 2): half a
//! segment per directed link, from the vehicle that hears to the middle,
//! coloured by the age of its latest news at the world's clock (fresh,
//! stale, dropped, each in the legend); none for a single vehicle.

use crate::common;

use circumnav::picture::palette::{LINK_DROPPED, LINK_FRESH, LINK_STALE, link_color};
use circumnav::picture::scene::{Geometry, Role, Scene, Trails};
use circumnav::sim::World;
use circumnav::sim::formation::{NewsAge, RadioSpec};
use common::formation::{parse, still_target};

fn world(vehicles: u64, radio: &str) -> World {
    World::new(&parse(&still_target(
        "\"gvf-sum\", \"lyapunov\"",
        60.0,
        &format!("[formation]\nvehicles = {vehicles}\n[formation.radio]\n{radio}\n"),
    )))
}

/// Each half-link's colour, law by law, checked against the radio's own
/// news ages at the world's clock, and its ends: the receiver and the
/// middle of the pair.
fn links(w: &World) -> Vec<[f32; 4]> {
    let scene = Scene::world(w, Trails::None, true);
    let plan = w.formation_plan().expect("a formation");
    let mut colors = Vec::new();
    for law in 0..2 {
        let items: Vec<_> = scene.items_of(Role::Links(law)).collect();
        assert_eq!(
            items.len(),
            plan.links.len(),
            "law {law}: one half per link"
        );
        let radio = w.formation_radio(law).expect("a radio");
        let flights = w.law_flights(law);
        for ((item, link), age) in items.iter().zip(&plan.links).zip(radio.news_ages(w.time())) {
            let want = link_color(NewsAge::of(age, &plan.radio, w.scenario().dt_s));
            assert_eq!(item.color, want, "law {law} link {link:?} age {age:?}");
            let a = flights[link.receiver].vehicle.position;
            let b = flights[link.sender].vehicle.position;
            match &item.shape {
                Geometry::Polyline { points, .. } => {
                    assert_eq!(points.as_slice(), [a, (a + b) * 0.5], "law {law} {link:?}");
                }
                other => panic!("a link drawn as {other:?}"),
            }
            colors.push(item.color);
        }
    }
    colors
}

#[test]
fn a_perfect_radio_is_fresh_a_dead_one_dropped() {
    let mut w = world(4, "loss = 0.0");
    for _ in 0..50 {
        w.step();
    }
    let c = links(&w);
    assert_eq!(c.len(), 2 * 8, "a ring of 4: each vehicle hears two");
    assert!(c.iter().all(|&c| c == LINK_FRESH), "{c:?}");

    let mut w = world(4, "loss = 1.0");
    for _ in 0..50 {
        w.step();
    }
    assert!(links(&w).iter().all(|&c| c == LINK_DROPPED));
}

#[test]
fn a_lossy_radio_shows_every_age() {
    let mut w = world(5, "loss = 0.6\ntimeout_s = 1.0");
    let mut seen = [false; 3];
    for _ in 0..600 {
        w.step();
        for c in links(&w) {
            for (s, want) in seen.iter_mut().zip([LINK_FRESH, LINK_STALE, LINK_DROPPED]) {
                *s |= c == want;
            }
        }
    }
    assert_eq!(seen, [true; 3], "fresh, stale, dropped");
    let legend = Scene::world(&w, Trails::None, true).legend;
    for want in [LINK_FRESH, LINK_STALE, LINK_DROPPED] {
        assert!(
            legend
                .iter()
                .any(|(name, c)| *c == want && name.starts_with("link")),
            "{legend:?}"
        );
    }
}

#[test]
fn news_age_classes_by_hand() {
    let radio = RadioSpec {
        period_s: 0.2,
        delay_s: 0.3,
        timeout_s: 1.5,
        ..RadioSpec::default()
    };
    let of = |age| NewsAge::of(age, &radio, 0.1);
    // Fresh: within delay + period + one step (the radio is heard at the
    // start of a step, the picture shown after it).
    assert_eq!(of(Some(0.3)), NewsAge::Fresh);
    assert_eq!(of(Some(0.6)), NewsAge::Fresh);
    assert_eq!(of(Some(0.61)), NewsAge::Stale);
    assert_eq!(of(Some(1.5)), NewsAge::Stale);
    assert_eq!(of(Some(1.51)), NewsAge::Dropped);
    assert_eq!(of(None), NewsAge::Dropped);
}

#[test]
fn one_vehicle_has_no_links() {
    let mut w = world(1, "loss = 0.0");
    for _ in 0..50 {
        w.step();
    }
    let scene = Scene::world(&w, Trails::None, true);
    assert!(!scene.items.iter().any(|i| matches!(i.role, Role::Links(_))));
    assert!(
        !scene
            .legend
            .iter()
            .any(|(name, _)| name.starts_with("link"))
    );
}
