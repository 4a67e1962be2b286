//! What widgets ask for. Panels never touch the simulation while they are
//! drawn: they push [`Command`]s, and the app applies them after the frame's
//! layout (the egui demo app's `Command`/`run_cmd` pattern).
//!
//! Scenario values are addressed by their declared paths
//! ([`crate::sim::params`]): a slider is a parameter whose declaration has a
//! slider, and its range is the declared one.

use glam::DVec2;

use crate::field::path::ShapeKind;
use crate::field::{LawKind, Part};
pub use crate::sim::params::Param;

/// A change the user asked for, applied after the panels are laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Set a scenario parameter (clamped to its slider's range).
    SetParam(Param, f64),
    /// Set a named choice by its path (`guidance.orbit`,
    /// `obstacles[1].activation`) to one of its names.
    SetChoice(String, String),
    /// Fly (or stop flying) a law.
    SetLawFlown(LawKind, bool),
    /// Turn the path into another shape ([`PathSpec::reshaped`]: about as
    /// large as now), flying the laws of the old that fly the new (or all
    /// that do).
    ///
    /// [`PathSpec::reshaped`]: crate::sim::path::PathSpec::reshaped
    SetShape(ShapeKind),
    /// Type the expression path's `φ(x, y)`: applied when it parses, else
    /// its error (with the column) is shown and the last good path flies on.
    SetPhi(String),
    /// Move obstacle `index`'s centre to `to` (world).
    MoveObstacle {
        /// Which obstacle.
        index: usize,
        /// New centre, world coordinates.
        to: DVec2,
    },
    /// Add an obstacle centred at `at` (world); it becomes the selection.
    AddObstacle {
        /// Centre, world coordinates.
        at: DVec2,
    },
    /// Set obstacle `index`'s keep-out radius (the rim drag; clamped to the
    /// radius slider's range, the inner radius kept at most half of it).
    ResizeObstacle {
        /// Which obstacle.
        index: usize,
        /// New radius.
        radius: f64,
    },
    /// Remove obstacle `index`.
    DeleteObstacle {
        /// Which obstacle.
        index: usize,
    },
    /// Select an obstacle (or none).
    Select(Option<usize>),
    /// Load a built-in preset by name.
    LoadPreset(String),
    /// Load a scenario file (or preset name).
    LoadFile(String),
    /// Save the edited scenario to a file.
    SaveFile(String),
    /// Restart the flight from `t = 0`.
    Reset,
    /// Fly on at the chosen simulation speed.
    Play,
    /// Stop the clock (the scenario stays editable).
    Pause,
    /// Pause and take exactly one step.
    Step,
    /// After the end mark: keep flying past the scenario's duration.
    Continue,
    /// Simulation speed (× real time).
    SetSimSpeed(f64),
    /// Which law (by name: a flown one, a researcher's own too, or a
    /// built-in one) and part the quiver shows.
    SetQuiver(String, Part),
    /// Fit the view to the scenario.
    ResetView,
}
