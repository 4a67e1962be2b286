//! Tests of the `record` feature: recordings read back with rerun's official
//! reader (`rerun rrd verify`, `RrdReader`) from the test venv.
//!
//! One module per behaviour, named for what it proves; run one with
//! `cargo test --release --test record <module>::`.
#[path = "../common/mod.rs"]
mod common;
#[path = "../rerun_common/mod.rs"]
mod rerun_common;

mod basin_recording_reads_back;
mod every_preset_records;
mod formation_recording_links_and_phase_errors;
mod rerun_bad_output_path;
mod rerun_ctrl_c_finishes_recording;
mod rerun_env_off_still_records;
mod rerun_matches_csv;
mod rerun_path_moves_with_the_target;
mod rerun_progress_bar_on_terminal;
mod rerun_recording_verified;
mod rerun_viewer_missing_is_said;
mod sweep_recording_verified;
