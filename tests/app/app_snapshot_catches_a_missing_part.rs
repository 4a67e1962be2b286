//! The window snapshot's comparison notices a missing part: the same
//! window with one vehicle marker, the target's marker, one trail or one
//! obstacle (with its label) not drawn (the world view's `LeaveOut`, which
//! takes those roles out of the scene and changes nothing else) fails the
//! comparison `app_window_snapshot` makes, while the window unchanged
//! passes it.

use crate::app_support;
use crate::picture_support;

use circumnav::picture::Role;
use circumnav::sim::FlightId;
use circumnav::ui::world_view::LeaveOut;
use picture_support::{LIMITS, compare};

/// Renders the window without each of `cases`: every one must fail the
/// comparison; the measured differences are printed.
fn each_fails(cases: &[(&str, LeaveOut)]) {
    let want = image::open(app_support::snapshot_path())
        .expect("snapshot")
        .to_rgba8();
    let mut passed = Vec::new();
    for (name, leave_out) in cases {
        let img = app_support::snapshot_image(name, leave_out.clone());
        match compare(&img, &want, &LIMITS) {
            Ok(d) => {
                let path = std::env::temp_dir().join(format!("circumnav-window-{name}.png"));
                let _ = img.save(&path);
                passed.push(format!("{name}: {d} (saved to {})", path.display()));
            }
            Err(why) => println!("{name}: fails as it should: {why}"),
        }
    }
    assert!(
        passed.is_empty(),
        "the window comparison does not notice a missing part:\n{}",
        passed.join("\n")
    );
}

#[test]
fn the_window_unchanged_passes() {
    let want = image::open(app_support::snapshot_path())
        .expect("snapshot")
        .to_rgba8();
    let img = app_support::snapshot_image("unchanged", LeaveOut::default());
    let d = compare(&img, &want, &LIMITS).unwrap_or_else(|why| panic!("unchanged: {why}"));
    println!("unchanged: {d}");
}

#[test]
fn without_a_vehicle_marker_fails() {
    let cases: Vec<(String, LeaveOut)> = (0..3)
        .map(|i| {
            (
                format!("no-vehicle-{i}"),
                LeaveOut(vec![Role::Vehicle(FlightId { law: i, vehicle: 0 })]),
            )
        })
        .collect();
    each_fails(
        &cases
            .iter()
            .map(|(n, l)| (n.as_str(), l.clone()))
            .collect::<Vec<_>>(),
    );
}

#[test]
fn without_the_target_fails() {
    each_fails(&[("no-target", LeaveOut(vec![Role::Target]))]);
}

#[test]
fn without_a_trail_fails() {
    let cases: Vec<(String, LeaveOut)> = (0..3)
        .map(|i| {
            (
                format!("no-trail-{i}"),
                LeaveOut(vec![Role::Trail(FlightId { law: i, vehicle: 0 })]),
            )
        })
        .collect();
    each_fails(
        &cases
            .iter()
            .map(|(n, l)| (n.as_str(), l.clone()))
            .collect::<Vec<_>>(),
    );
}

#[test]
fn without_an_obstacle_fails() {
    let cases: Vec<(String, LeaveOut)> = (0..2)
        .map(|i| {
            (
                format!("no-obstacle-{i}"),
                LeaveOut(vec![Role::Obstacle(i)]),
            )
        })
        .collect();
    each_fails(
        &cases
            .iter()
            .map(|(n, l)| (n.as_str(), l.clone()))
            .collect::<Vec<_>>(),
    );
}
