//! Scenario parameters addressed by path, as sweeps and the app's sliders
//! name them: every number declared in a scenario section
//! (`guidance.g`, `vehicle.start[0]`, `target.legs[2].speed`,
//! `obstacles[1].radius`, in the file's units, degrees where the file has
//! degrees), plus a few derived ones declared here ([`DERIVED`]). One
//! meaning per path, whoever sets it.

use std::fmt;

use crate::decl::{Meta, Rule, Seg, parse_path};

use super::Scenario;

/// The facts about one addressable number (a sweep path, a slider).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Info {
    /// Its field's declaration.
    pub meta: Meta,
}

/// A parameter that is not a field of the file but follows from some.
pub struct Derived {
    /// Its path.
    pub path: &'static str,
    /// What it is declared as (doc, unit, rule, slider).
    pub meta: Meta,
    /// Its value in a scenario.
    pub get: fn(&Scenario) -> f64,
    /// Sets it.
    pub set: fn(&mut Scenario, f64),
}

/// The fastest leg's speed.
fn target_speed(s: &Scenario) -> f64 {
    s.target.legs.iter().map(|l| l.speed).fold(0.0, f64::max)
}

/// The derived parameters.
pub const DERIVED: [Derived; 2] = [
    Derived {
        path: "standoff_ratio",
        meta: Meta::new()
            .with_doc("the standoff radius over R_min = v/ω_max")
            .rule(Rule::Positive),
        get: |s| s.guidance.standoff_radius.unwrap_or(f64::NAN) / s.vehicle.min_turn_radius(),
        set: |s, v| s.guidance.standoff_radius = Some(v * s.vehicle.min_turn_radius()),
    },
    Derived {
        path: "target.speed",
        meta: Meta::new()
            .with_doc("the target's fastest leg speed; setting it scales every leg alike (all set to it when every leg is still)")
            .unit("length/s")
            .rule(Rule::NonNegative)
            .slider("target speed", 0.0, 20.0, false),
        get: target_speed,
        set: |s, v| {
            let max = target_speed(s);
            for leg in &mut s.target.legs {
                leg.speed = if max > 0.0 { leg.speed * (v / max) } else { v };
            }
        },
    },
];

/// A numeric scenario parameter, by its path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Param {
    path: String,
    derived: Option<usize>,
}

impl Param {
    /// The parameter at `path`, checked against the declarations (not yet
    /// against a scenario: see [`Param::check`]).
    pub fn parse(path: &str) -> Result<Self, String> {
        let unknown = |why: &str| {
            format!(
                "unknown parameter `{path}`{why} (parameters: {})",
                describe_params()
            )
        };
        if let Some(i) = DERIVED.iter().position(|d| d.path == path) {
            return Ok(Self {
                path: path.to_owned(),
                derived: Some(i),
            });
        }
        let segs = parse_path(path).ok_or_else(|| unknown(""))?;
        crate::decl::info_path::<Scenario>(&segs).map_err(|why| unknown(&format!(": {why}")))?;
        Ok(Self {
            path: path.to_owned(),
            derived: None,
        })
    }

    /// Whether it is one of the [`DERIVED`] parameters (which read others,
    /// so a sweep sets them after the plain ones).
    pub fn is_derived(&self) -> bool {
        self.derived.is_some()
    }

    fn segs(&self) -> Vec<Seg<'_>> {
        parse_path(&self.path).unwrap_or_default()
    }

    /// What is declared about it.
    pub fn info(&self) -> Info {
        match self.derived {
            Some(i) => Info {
                meta: DERIVED[i].meta,
            },
            None => Info {
                meta: crate::decl::info_path::<Scenario>(&self.segs()).unwrap_or_default(),
            },
        }
    }

    /// Whether the parameter exists in `s` (a list index in range, an
    /// optional table present).
    pub fn check(&self, s: &Scenario) -> Result<(), String> {
        self.get(s).map(|_| ())
    }

    /// Its value in `s` (file units).
    pub fn get(&self, s: &Scenario) -> Result<f64, String> {
        match self.derived {
            Some(i) => Ok((DERIVED[i].get)(s)),
            None => crate::decl::get_path(s, &self.segs())
                .map_err(|why| format!("`{self}` {why} in this scenario")),
        }
    }

    /// Sets it in `s` (file units). Nothing is validated here: the caller
    /// validates the scenario.
    pub fn set(&self, s: &mut Scenario, v: f64) -> Result<(), String> {
        match self.derived {
            Some(i) => {
                (DERIVED[i].set)(s, v);
                Ok(())
            }
            None => crate::decl::set_path(s, &self.segs(), v)
                .map_err(|why| format!("`{self}` {why} in this scenario")),
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.path)
    }
}

/// Every parameter path (lists as `[i]`), for messages and the README.
pub fn all_params() -> Vec<String> {
    let mut out = crate::decl::all_paths::<Scenario>(true);
    out.extend(DERIVED.iter().map(|d| d.path.to_owned()));
    out
}

/// The parameter paths, comma-separated.
pub fn describe_params() -> String {
    all_params().join(", ")
}

/// The parameters with a slider in the app, in declaration order: the
/// scalar ones (not inside a list) whose declaration has a slider.
pub fn sliders() -> Vec<Param> {
    all_params()
        .iter()
        .filter(|p| !p.contains("[i]"))
        .filter_map(|p| Param::parse(p).ok())
        .filter(|p| p.info().meta.slider.is_some())
        .collect()
}

/// The named choice at `path` (`guidance.orbit`, `obstacles[1].activation`):
/// its current name and every name it can take.
pub fn choice(s: &Scenario, path: &str) -> Result<(&'static str, Vec<&'static str>), String> {
    let segs = parse_path(path).ok_or_else(|| format!("`{path}` is not a path"))?;
    crate::decl::choice_path(s, &segs).map_err(|why| format!("`{path}` {why}"))
}

/// Sets the choice at `path` by name (nothing validated here).
pub fn set_choice(s: &mut Scenario, path: &str, name: &str) -> Result<(), String> {
    let segs = parse_path(path).ok_or_else(|| format!("`{path}` is not a path"))?;
    crate::decl::set_choice_path(s, &segs, name).map_err(|why| format!("`{path}` {why}"))
}

/// Every choice path (lists as `[i]`).
pub fn choice_paths() -> Vec<String> {
    crate::decl::all_paths::<Scenario>(false)
}
