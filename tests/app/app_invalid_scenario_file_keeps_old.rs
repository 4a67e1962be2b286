//! Opening a scenario file that fails to load shows its error and leaves
//! the current scenario and flight as they were.

use crate::app_support;

use egui_kittest::kittest::Queryable;

#[test]
fn invalid_file_shows_error_and_keeps_scenario() {
    let mut h = app_support::app("invalid_file", "seed-obstacles");
    app_support::pause(&mut h);
    let before = h.state().scenario().clone();
    let k = h.state().world().step_index();

    let bad = app_support::temp_store("invalid_file_bad").with_extension("toml");
    std::fs::write(&bad, "name = \"bad\"\ndt_s = -1.0\n").expect("write");
    let edit = h.get_by_role_and_label(eframe::egui::accesskit::Role::TextInput, "file");
    edit.focus();
    edit.type_text(bad.to_str().expect("utf-8"));
    h.run_steps(2);
    h.get_by_label("Open").click();
    h.run_steps(3);

    let app = h.state();
    let (is_error, text) = app.message().expect("a message").clone();
    assert!(is_error, "an error: {text}");
    assert!(
        text.contains("invalid_file_bad.toml"),
        "names the file: {text}"
    );
    assert_eq!(app.scenario(), &before, "scenario unchanged");
    assert_eq!(app.world().step_index(), k, "flight unchanged");
    assert!(
        h.query_all_by_label_contains("Error:").next().is_some(),
        "error shown"
    );
}
