//! The scenario presets (maths §8), built into the binary from
//! `assets/scenarios/`, so a preset's name can stand wherever a path can.

use std::path::Path;

use crate::sim::{Scenario, ScenarioError};

/// `(name, TOML text)` of every scenario preset, in the order `presets` lists
/// them.
pub const SCENARIO_PRESETS: [(&str, &str); 10] = [
    (
        "seed-pulse",
        include_str!("../assets/scenarios/seed-pulse.toml"),
    ),
    (
        "seed-obstacles",
        include_str!("../assets/scenarios/seed-obstacles.toml"),
    ),
    (
        "seed-text",
        include_str!("../assets/scenarios/seed-text.toml"),
    ),
    ("figure8", include_str!("../assets/scenarios/figure8.toml")),
    (
        "ellipse-convoy",
        include_str!("../assets/scenarios/ellipse-convoy.toml"),
    ),
    ("trefoil", include_str!("../assets/scenarios/trefoil.toml")),
    (
        "racetrack",
        include_str!("../assets/scenarios/racetrack.toml"),
    ),
    (
        "formation-3",
        include_str!("../assets/scenarios/formation-3.toml"),
    ),
    (
        "formation-6-lossy",
        include_str!("../assets/scenarios/formation-6-lossy.toml"),
    ),
    (
        "formation-moving",
        include_str!("../assets/scenarios/formation-moving.toml"),
    ),
];

/// A scenario and where it came from.
#[derive(Clone, Debug)]
pub struct LoadedScenario {
    /// The scenario.
    pub scenario: Scenario,
    /// The path, or `preset:NAME`.
    pub source: String,
}

/// The names of the scenario presets, comma-separated.
pub fn preset_names() -> String {
    SCENARIO_PRESETS.map(|(n, _)| n).join(", ")
}

/// A built-in preset by name.
pub fn preset(name: &str) -> Option<Result<Scenario, ScenarioError>> {
    SCENARIO_PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(n, text)| Scenario::from_toml_str(text, &format!("preset:{n}"), n))
}

/// A path to a scenario file, or a preset's name. A path that exists wins
/// over a preset of the same name.
pub fn load_scenario(arg: &str) -> Result<LoadedScenario, ScenarioError> {
    let path = Path::new(arg);
    if path.exists() {
        return Ok(LoadedScenario {
            scenario: Scenario::from_file(path)?,
            source: arg.to_owned(),
        });
    }
    if let Some(s) = preset(arg) {
        return Ok(LoadedScenario {
            scenario: s?,
            source: format!("preset:{arg}"),
        });
    }
    let looks_like_path = arg.contains(['/', '\\']) || arg.ends_with(".toml");
    if looks_like_path {
        return Scenario::from_file(path).map(|scenario| LoadedScenario {
            scenario,
            source: arg.to_owned(),
        });
    }
    Err(ScenarioError::NotFound {
        name: arg.to_owned(),
        presets: preset_names(),
    })
}

/// The one-line description of each preset (`circumnav presets`).
pub fn describe_presets() -> Vec<(String, String)> {
    SCENARIO_PRESETS
        .iter()
        .map(|(n, _)| {
            let d = preset(n)
                .and_then(Result::ok)
                .map(|s| s.description)
                .unwrap_or_default();
            ((*n).to_owned(), d)
        })
        .collect()
}
