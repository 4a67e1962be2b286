//! Every command-line choice lists every one of its names (from the enum's
//! derive, never a hand-written list) in `--help` and in the error for a
//! name it does not know.

use std::process::Command;

use circumnav::choice::Choice;

fn names<C: Choice>() -> Vec<&'static str> {
    C::ALL.iter().map(|c| c.name()).collect()
}

fn circumnav(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), text)
}

#[test]
fn every_name_of_every_choice_in_help_and_error() {
    use circumnav::field::{LawKind, Part};
    use circumnav::picture::ColorScale;
    use circumnav::sim::batch::Precision;
    let cases: [(&str, &[&str], &str, Vec<&str>); 9] = [
        ("run", &["seed-pulse"], "--law", names::<LawKind>()),
        ("run", &["seed-pulse"], "--field-law", names::<LawKind>()),
        ("run", &["seed-pulse"], "--field-part", names::<Part>()),
        ("field", &["seed-pulse"], "--law", names::<LawKind>()),
        ("field", &["seed-pulse"], "--part", names::<Part>()),
        (
            "field",
            &["seed-pulse"],
            "--color-scale",
            names::<ColorScale>(),
        ),
        (
            "basin",
            &["seed-pulse", "--grid", "4", "--headings", "2"],
            "--law",
            names::<LawKind>(),
        ),
        (
            "basin",
            &["seed-pulse", "--grid", "4", "--headings", "2"],
            "--precision",
            names::<Precision>(),
        ),
        ("singular", &["seed-pulse"], "--law", names::<LawKind>()),
    ];
    for (command, rest, flag, all) in cases {
        let (code, help) = circumnav(&[command, "--help"]);
        assert_eq!(code, Some(0), "{command} --help: {help}");
        let at = help
            .find(&format!("{flag} <"))
            .unwrap_or_else(|| panic!("{command} --help has no {flag}: {help}"));
        // The flag's own entry: up to the next flag.
        let entry = &help[at..];
        let entry = &entry[..entry[2..].find("\n  -").map_or(entry.len(), |i| i + 2)];
        for name in &all {
            assert!(
                entry.contains(name),
                "{command} {flag}: `{name}` not in its help:\n{entry}"
            );
        }
        let mut args = vec![command];
        args.extend_from_slice(rest);
        args.extend_from_slice(&[flag, "no-such-name"]);
        let (code, err) = circumnav(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        for name in &all {
            assert!(
                err.contains(name),
                "{args:?}: `{name}` not in the error: {err}"
            );
        }
    }
}
