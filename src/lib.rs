//! circumnav: a lab for vector-field guidance of fixed-wing UAVs that circle
//! a moving ground target at a standoff radius while avoiding obstacles.
//!
//! The maths is the seed paper's, corrected and set out in `docs/maths.md`;
//! a comment citing `maths §N` (or `maths §N.M`) means section N (or
//! subsection N.M) of that document.
//!
//! # A newcomer's path
//! Dependencies point one way, each layer knowing only those below it:
//!
//! ```text
//!  field  ←  sim  ←  sweep, report                  ←  cli  ←  main.rs
//!                 ←  picture (plain picture data)   ←  render (GPU, feature `app`)  ←  ui (`app`)
//!                                                   ←  record (rerun, feature `record`)
//! ```
//!
//! - Declared once: a scenario parameter is a field of a plain struct of
//!   its section ([`sim::Scenario`] and the sections it holds: `[vehicle]`
//!   in [`sim::VehicleConfig`], `[guidance]` in [`field::GuidanceParams`],
//!   `[path]` in [`sim::path::PathSpec`], …), read and written by serde's
//!   derives, with its unit, range, slider and doc line beside it in
//!   `#[field(...)]`; `#[derive(Fields)]` hands those to the walk in
//!   [`decl`], from which the range checks, the sweep's parameter paths
//!   ([`sim::params`]), the app's sliders and the README's table come. A
//!   choice (a law, a shape, a mode) is an enum whose names come from one
//!   derive ([`choice`]). A metric is declared in [`sim::metrics`] (JSON,
//!   CSV, the tables, the recording's series).
//! - Data flows one way: a [`sim::Scenario`] (TOML, [`presets`]) builds a
//!   [`sim::World`]; [`sim::World::step`] flies every law's vehicle with
//!   the fields of [`field`] and feeds the metrics; from the world come the
//!   reports ([`report`]: table, JSON, CSV), the picture's description
//!   ([`picture`]: scene, quiver, palette — a colour per law — and the
//!   basin map, on the CPU), drawn by the app's window ([`ui`], through
//!   [`render`]), the PNG figures (`circumnav field`, through [`render`])
//!   and the recordings ([`record`]). A sweep ([`sweep`]) flies many
//!   scenarios.
//! - The command line ([`cli`]: every command, its flags and its plain
//!   argument structs) parses the arguments into plain options for those
//!   libraries and maps their errors to exit codes (no library error names
//!   a flag); `main.rs` only does what is process-wide (the Ctrl-C
//!   handler).
//!
//! # Features
//! `app` (eframe, egui, wgpu: the app, the GPU renderer, `circumnav field`,
//! `sweep --png`) and `record` (rerun: `--rrd`, `--connect`, `--spawn`) are
//! on by default; each builds alone (`--no-default-features --features
//! record`, or `app`). `cargo build --no-default-features` builds the
//! field, the simulation, the pictures' data, the sweeps and the headless
//! commands (`run`, `sweep`, `merge`, `presets`, `basin`, `singular`)
//! without any of them.

pub mod choice;
pub mod cli;
pub mod decl;
pub mod field;
pub mod output;
pub mod picture;
pub mod presets;
pub mod progress;
#[cfg(feature = "record")]
pub mod record;
#[cfg(feature = "app")]
pub mod render;
pub mod report;
pub mod sim;
pub mod sweep;
pub mod tune;
#[cfg(feature = "app")]
pub mod ui;
