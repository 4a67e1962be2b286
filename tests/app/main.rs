//! Tests of the `app` feature: the GPU renderer (on Mesa's software Vulkan),
//! the PNG pictures, `circumnav field` and the window (egui_kittest, Xvfb).
//! Modules that also read a recording need `record` as well.
//!
//! One module per behaviour, named for what it proves; run one with
//! `cargo test --release --test app <module>::`.
#[path = "../app_support/mod.rs"]
mod app_support;
#[path = "../fuzz_support/mod.rs"]
mod fuzz_support;
#[path = "../picture_support/mod.rs"]
mod picture_support;
#[path = "../render_support/mod.rs"]
mod render_support;
#[cfg(feature = "record")]
#[path = "../rerun_common/mod.rs"]
mod rerun_common;

mod app_basin_overlay_appears_and_an_edit_cancels;
mod app_cli_bad_scenario_exit_2;
mod app_end_of_duration_pauses;
mod app_error_axis_and_beta_slider_follow_the_path;
mod app_exit_after_stops_at_sim_time;
mod app_follow_target_keeps_view;
mod app_formation_links_and_phase_plot;
mod app_formation_section;
mod app_g_slider_changes_field;
mod app_ghost_flights_fly_and_restart;
mod app_invalid_scenario_file_keeps_old;
mod app_obstacle_add_by_palette_and_double_click;
mod app_obstacle_delete;
mod app_obstacle_drag_moves_it;
mod app_obstacle_resize_by_rim;
mod app_path_picker_and_expression_box;
mod app_pause_single_step;
mod app_preset_picker_loads;
mod app_schedule_boxes_and_blend_weight;
mod app_settings_persist;
mod app_singular_points_marked;
mod app_slider_extremes_no_nan;
mod app_smoke_xvfb;
mod app_snapshot_catches_a_missing_part;
mod app_software_rasterizer_is_said;
mod app_window_snapshot;
mod basin_cli_exit_codes;
#[cfg(feature = "record")]
mod custom_law_quiver_colour_and_recording;
mod field_cli_bad_input_exit_2;
mod field_cli_csv;
mod field_cli_draws_the_first_law_by_default;
mod field_cli_no_adapter_names_packages;
mod field_cli_writes_png;
mod field_csv_grid_and_parametric_by_hand;
#[cfg(feature = "record")]
mod flight_colours_match_the_palette_in_png_and_recording;
mod fuzz_cli_basin_singular_field_exit_0_or_2;
mod headless_commands_keep_stderr_quiet;
mod outputs_checked_before_any_work;
mod picture_update_refused_under_ci;
mod provenance_in_every_output;
mod render_arrow_count_matches_grid;
mod render_buffers_grow_by_capacity;
mod render_circulation_arrows_point_and_colour;
mod render_golden_catches_a_missing_part;
mod render_golden_scene;
mod render_painter_draws_what_the_gpu_draws;
mod render_quiver_matches_field;
mod render_small_arrows_lod_keeps_colour;
mod render_standoff_circle_position;
mod shaders_validate_with_naga;
mod singular_json_values_by_hand;
