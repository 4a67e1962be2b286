//! The README's scenario table and its list of sweep parameters are the
//! declarations (`circumnav::decl`, `circumnav::sim::params`), word for word:
//! a parameter added, renamed or re-documented in the code shows up here
//! until the README says the same.

use circumnav::decl::markdown_table;
use circumnav::sim::Scenario;
use circumnav::sim::params::all_params;

fn readme() -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md");
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The text between `<!-- NAME begin -->` and `<!-- NAME end -->`.
fn block(text: &str, name: &str) -> String {
    let begin = format!("<!-- {name} begin -->\n");
    let end = format!("<!-- {name} end -->");
    let a = text
        .find(&begin)
        .unwrap_or_else(|| panic!("README has no `{begin}`"))
        + begin.len();
    let b = text[a..]
        .find(&end)
        .unwrap_or_else(|| panic!("README has no `{end}`"))
        + a;
    text[a..b].to_owned()
}

#[track_caller]
fn assert_block(name: &str, want: &str) {
    let got = block(&readme(), name);
    assert!(
        got == want,
        "the README's `{name}` block differs from the declarations; it should read:\n{want}"
    );
}

#[test]
fn scenario_table_is_the_declarations() {
    assert_block("scenario-table", &markdown_table::<Scenario>());
}

#[test]
fn sweep_parameters_are_the_declarations() {
    let list = all_params()
        .iter()
        .map(|p| format!("`{p}`"))
        .collect::<Vec<_>>()
        .join(", ");
    assert_block("sweep-params", &format!("{list}, `seed`.\n"));
}
