//! The core's tests: the field, the simulation, sweeps, reports and the
//! headless commands. They need no feature, so `scripts/test.sh` also runs
//! them in the lean build (`--no-default-features`).
//!
//! One module per behaviour, named for what it proves; run one with
//! `cargo test --release --test core <module>::`.
#[path = "../common/mod.rs"]
mod common;
#[path = "../fuzz_support/mod.rs"]
mod fuzz_support;

mod bad_scenarios_exit_2;
mod basin_csv_and_limits;
mod basin_distance_bounds_keep_the_verdicts;
mod basin_f32_agrees_with_f64;
mod basin_mixed_map_fractions;
mod basin_progress_bar_on_a_fake_clock;
mod basin_verdicts_match_world;
mod batch_f32_both_gvf_sum_kernels_match_f64;
mod batch_f32_flies_wind_rate_limit_and_estimate;
mod batch_f64_equals_world;
mod batch_matches_scalar;
mod cli_run_reports;
mod convergence_window_is_one_orbit_from_the_scenario;
mod core_build_names_the_missing_feature;
mod custom_law_flies_beside_builtins;
mod dubins_respects_turn_rate_and_speed;
mod eq22_total_is_unit_law_plus_weighted_repulsion;
mod feasibility_warnings_both_sides_of_each_bound;
mod field_never_nan;
mod field_spec_properties;
mod first_entry_null_when_the_band_is_never_entered;
mod formation_bad_input_exit_2;
mod formation_one_vehicle_is_the_plain_flight;
mod formation_out_of_order_reported;
mod formation_perfect_spacing_no_correction;
mod formation_radio_graphs_and_order_by_hand;
mod formation_radio_seeded_and_shared_by_laws;
mod formation_reports_json_csv_table;
mod formation_run_says_its_threads;
mod formation_runs_independent_of_threads;
mod formation_sweep_parameters;
mod formation_total_loss_flies_the_plain_law;
mod formation_vehicle_ahead_widens_or_slows;
mod fuzz_cli_exits_0_or_2_and_writes_nothing_on_2;
mod fuzz_parsers_never_panic_and_name_the_field;
mod fuzz_path_and_formation_keys_at_their_bounds;
mod gvf_circulation_part_alone_hand_values;
mod gvf_normalized_convergence_fades_across_the_circle;
mod gvf_sum_law_hand_values;
mod gvf_time_varying_part_follows_the_radial_target_motion;
mod heading_deadband_holds_and_batch_falls_back;
mod inputs_at_their_limits_fly_or_name_the_key;
mod layers_match_the_features;
mod loiter_ratio_csv_flags_points_below_the_moving_bound;
mod lyapunov_exact_mode_wind_triangle;
mod lyapunov_published_form_hand_values;
mod metrics_steady_window_when_target_stops_late;
mod obstacle_clearance_on_a_straight_pass;
mod path_arclength_position;
mod path_batch_matches_scalar;
mod path_circle_bit_identical;
mod path_expression_equals_builtin;
mod path_expression_errors_name_column;
mod path_expression_function_derivatives;
mod path_expression_nan_zero_and_sign;
mod path_gvf_sum_decays_phi;
mod path_laws_hand_values_at_30_degrees;
mod path_lengths_and_curvature;
mod path_parametric_field;
mod path_projection_accuracy;
mod path_shapes_hand_values;
mod path_validation_names_key;
mod paths_in_scenarios;
mod picture_colour_belongs_to_the_law;
mod progress_bar_on_a_fake_clock;
mod reading_errors_short_and_exact;
mod readme_tables_match_declarations;
mod repeated_law_is_refused;
mod reports_match_committed_outputs;
mod run_ctrl_c_reports_steps_flown;
mod run_parallel_matches_sequential;
mod run_progress_bar_on_terminal;
mod same_scenario_bitwise_identical;
mod scenario_file_roundtrip;
mod scenario_numbers_bounded;
mod seed_findings_reproduce;
mod singular_circle_gvf_sum_law;
mod singular_figure8_parametric_none_on_path;
mod singular_kinds_and_indices_by_hand;
mod singular_obstacle_trap_saddle;
mod sweep_bad_files_exit_2;
mod sweep_csv_independent_of_threads_and_shards;
mod sweep_monte_carlo_reproducible;
mod sweep_over_path_parameters;
mod sweep_rows_equal_single_runs;
mod typed_files_read_by_derive;
mod world_commands_with_the_previous_target_and_samples_with_the_new;
