//! The singular points in the app: switched on, the quiver's field is
//! searched off the UI thread and each point is marked. On a still target
//! with no obstacles the circle's gvf-sum law part has exactly one: an
//! unstable focus at the target (maths §11.3: Jacobian `2r²G I + 2H J`,
//! eigenvalues `2r²G ± 2H i`), and its marker changes the view's pixels.
//! Another law drops the old points at once.

use std::time::{Duration, Instant};

use crate::app_support;

use circumnav::field::Part;
use circumnav::field::singular::SingularKind;
use circumnav::ui::Command;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn until(
    h: &mut Harness<'static, circumnav::ui::App>,
    what: &str,
    done: impl Fn(&circumnav::ui::App) -> bool,
) {
    let start = Instant::now();
    while !done(h.state()) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "waited 60 s for {what}"
        );
        h.step();
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn one_unstable_focus_at_a_still_target_on_the_circle_gvf_sum_law() {
    let toml = app_support::short_scenario(200.0).replace(
        r#"laws = ["lyapunov"]"#,
        r#"laws = ["gvf-sum", "lyapunov"]"#,
    );
    let (mut h, _path) = app_support::app_with_toml("singular_points", &toml);
    app_support::pause(&mut h);
    h.state_mut()
        .apply(Command::SetQuiver("gvf-sum".to_owned(), Part::Law));
    h.run_steps(2);
    assert!(h.state().singular().shown().is_none(), "off by default");
    let before = h.render().expect("render");

    h.get_by_label("singular points").click();
    until(&mut h, "the search", |a| a.singular().shown().is_some());
    h.run_steps(2);
    let shown = h.state().singular().shown().expect("shown");
    let target = h.state().world().target().position;
    assert_eq!(shown.points.len(), 1, "{:?}", shown.points);
    let p = shown.points[0];
    assert_eq!(p.kind, SingularKind::UnstableFocus, "{p:?}");
    assert_eq!(p.index, 1);
    assert!((p.position - target).length() < 1e-6, "{p:?} vs {target}");
    // Eigenvalues 2r²G ± 2H i with r = 4, G = H = 1 (the scenario's
    // defaults): 32 ± 2i.
    let s = h.state().scenario();
    let r = s.guidance.standoff_radius.expect("a circle");
    let (g, hh) = (s.guidance.g, s.guidance.h);
    let [a, b] = p.eigenvalues.expect("a zero has eigenvalues");
    for (e, sign) in [(a, 1.0), (b, -1.0)] {
        assert!((e[0] - 2.0 * r * r * g).abs() < 1e-3, "{e:?}");
        assert!((e[1] - sign * 2.0 * hh).abs() < 1e-3, "{e:?}");
    }
    let after = h.render().expect("render");
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 100, "the marker changed only {changed} pixels");

    // Another field: the old points go at once.
    h.state_mut()
        .apply(Command::SetQuiver("lyapunov".to_owned(), Part::Total));
    h.step();
    assert!(
        h.state()
            .singular()
            .shown()
            .is_none_or(|s| s.key.law.name() == "lyapunov"),
        "the gvf-sum points were shown for lyapunov"
    );
}
