//! Logging a world as it flies: the static part (scenario, frame, layout,
//! the scene's still parts), then per step the vehicles, the target, the
//! series, the events and, every so often, the quiver.

use std::sync::atomic::{AtomicBool, Ordering};

use glam::DVec2;
use rerun::RecordingStream;

use crate::decl::Metrics as _;
use crate::field::bulk::BulkSpec;
use crate::field::{GuidanceLaw, wrap_angle};
use crate::picture::palette;
use crate::picture::quiver::{ArrowMode, Quiver, QuiverGrid, QuiverStyle};
use crate::picture::scene::{Role, Scene, Trails};
use crate::progress;
use crate::report::{Provenance, RunReport};
use crate::sim::{LawMetrics, World, feasibility_warnings};

use super::{FieldOptions, RecordError, RecordingEnd, archetypes, blueprint, entities};

fn f2(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// One flight's entities and the state its events need between steps.
pub(super) struct FlightLog {
    name: String,
    vehicle: String,
    heading: String,
    radial_error: String,
    turn_rate: String,
    blend_weight: String,
    heading_error: String,
    first_entry: bool,
    converged: bool,
    inside: Vec<bool>,
}

/// One law's formation entities: its links and each edge's phase error.
pub(super) struct FormationLog {
    links: String,
    phase_errors: Vec<String>,
}

/// In a formation, each law's [`FormationLog`] with the phase series'
/// styles (each edge in a shade of the law's colour, named as the app's
/// legend names it); empty without one.
pub(super) fn log_formation_static(
    rec: &RecordingStream,
    world: &World,
) -> Result<Vec<FormationLog>, RecordError> {
    if world.formation_plan().is_none() {
        return Ok(Vec::new());
    }
    let edges = world.formation_edges();
    let mut out = Vec::new();
    for law in 0..world.law_count() {
        let Some(first) = world.law_flights(law).first() else {
            continue;
        };
        let key = entities::flight(first.name(), first.id);
        let hue = palette::LawHue::in_world(world, law);
        let mut phase_errors = Vec::new();
        for (j, e) in edges.iter().enumerate() {
            let path = entities::phase_error(&key, e.receiver, e.sender);
            rec.log_static(
                path.as_str(),
                &rerun::SeriesLines::new()
                    .with_colors([archetypes::color(palette::vehicle_color(
                        hue,
                        j,
                        edges.len(),
                    ))])
                    .with_names([crate::picture::scene::edge_label(
                        first.name(),
                        e.receiver,
                        e.sender,
                    )]),
            )?;
            phase_errors.push(path);
        }
        out.push(FormationLog {
            links: entities::links(&key),
            phase_errors,
        });
    }
    Ok(out)
}

/// One step of each law's formation: the links at the world's clock and
/// each edge's phase error in degrees.
fn log_formation(
    rec: &RecordingStream,
    world: &World,
    laws: &[FormationLog],
) -> Result<(), RecordError> {
    for (law, log) in laws.iter().enumerate() {
        let mut scene = Scene::default();
        scene.links(world, law);
        if let Some(strips) = archetypes::links(&scene, law) {
            rec.log(log.links.as_str(), &strips)?;
        }
        for (path, e) in log
            .phase_errors
            .iter()
            .zip(world.formation_phase_errors(law).unwrap_or_default())
        {
            rec.log(path.as_str(), &rerun::Scalars::single(e.to_degrees()))?;
        }
    }
    Ok(())
}

/// The static part: the scenario's text, the frame, the layout, the world's
/// scene (its still parts, the styles of what moves) and each flight's
/// series styles, in the flight's colour.
pub(super) fn log_static(
    rec: &RecordingStream,
    world: &World,
) -> Result<Vec<FlightLog>, RecordError> {
    let scenario = world.scenario();
    let text = format!(
        "{}\n{}",
        Provenance::of(scenario).comment_line(&scenario.name),
        scenario.to_toml_string()
    );
    rec.log_static(entities::SCENARIO, &rerun::TextDocument::new(text))?;
    // The world frame is x east, y north, z up. A 2-D view draws y down
    // (image convention) whatever the view coordinates say, so `world` also
    // carries a y flip: north is up on screen and every logged number stays
    // in world coordinates.
    rec.log_static(entities::WORLD, &rerun::ViewCoordinates::RFU())?;
    rec.log_static(
        entities::WORLD,
        &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]),
    )?;
    let picture = Scene::world(world, Trails::None, true);
    archetypes::log_static(rec, &picture, world.target().position)?;
    archetypes::log_marker_style(rec, entities::TARGET, &picture, Role::Target, "target")?;
    let mut flights = Vec::new();
    for f in world.flights() {
        let key = entities::flight(f.name(), f.id);
        let label = crate::picture::scene::flight_label(f.name(), f.id, world.vehicles_per_law());
        let color = archetypes::color(palette::flight_color(world, f.id));
        let vehicle = entities::vehicle(&key);
        archetypes::log_marker_style(rec, &vehicle, &picture, Role::Vehicle(f.id), &label)?;
        let heading = entities::heading(&key);
        rec.log_static(
            heading.as_str(),
            &rerun::Arrows2D::update_fields().with_colors([color]),
        )?;
        for d in LawMetrics::METRICS {
            rec.log_static(
                entities::metric(&key, d.key),
                &rerun::SeriesLines::new()
                    .with_colors([color])
                    .with_names([format!("{} ({label})", d.label)]),
            )?;
        }
        let log = FlightLog {
            name: label,
            vehicle,
            heading,
            radial_error: entities::radial_error(&key),
            turn_rate: entities::turn_rate(&key),
            blend_weight: entities::blend_weight(&key),
            heading_error: entities::heading_error(&key),
            first_entry: false,
            converged: false,
            inside: vec![false; scenario.obstacles.len()],
        };
        for path in [&log.radial_error, &log.turn_rate, &log.heading_error] {
            rec.log_static(
                path.as_str(),
                &rerun::SeriesLines::new()
                    .with_colors([color])
                    .with_names([log.name.as_str()]),
            )?;
        }
        flights.push((key, log));
    }
    let keys: Vec<String> = flights.iter().map(|(k, _)| k.clone()).collect();
    blueprint::send(rec, &keys, scenario.dt_s, world.formation_plan().is_some())?;
    Ok(flights.into_iter().map(|(_, l)| l).collect())
}

/// The quiver's law and options.
pub(super) struct QuiverShown<'a> {
    pub(super) options: FieldOptions,
    pub(super) law: &'a dyn GuidanceLaw,
}

fn set_time(rec: &RecordingStream, k: u64, dt_s: f64) {
    rec.set_time_sequence(entities::STEP, k as i64);
    rec.set_duration_secs(entities::SIM_TIME, k as f64 * dt_s);
}

fn event(rec: &RecordingStream, level: &str, text: String) -> Result<(), RecordError> {
    rec.log(
        entities::EVENTS,
        &rerun::TextLog::new(text).with_level(level.to_owned()),
    )?;
    Ok(())
}

/// The quiver at the world's current instant: a square of side 6 r
/// centred on the target, unit arrows coloured by magnitude (log), as the
/// app draws them.
fn log_field(
    rec: &RecordingStream,
    world: &World,
    field: &QuiverShown<'_>,
) -> Result<(), RecordError> {
    let target = world.target();
    let n = field.options.grid as u32;
    let half = 3.0 * world.scenario().path_scale();
    let c = target.position;
    let grid = QuiverGrid {
        x: [c.x - half, c.x + half],
        y: [c.y - half, c.y + half],
        nx: n,
        ny: n,
    };
    let spec = BulkSpec {
        config: world.field_config(),
        target,
        law: field.law,
        part: field.options.part,
    };
    // Directions only: the laws' magnitudes differ by orders (gvf-sum grows
    // with the cube of the distance); the colour carries the magnitude.
    let style = QuiverStyle {
        arrows: ArrowMode::Unit,
        ..QuiverStyle::default()
    };
    let quiver = Quiver::compute(&spec, &grid, &style)?;
    rec.log(entities::FIELD, &archetypes::arrows(&quiver))?;
    Ok(())
}

/// Every declared metric of every law over the samples so far, as series.
fn log_metrics(rec: &RecordingStream, world: &World) -> Result<(), RecordError> {
    for f in world.flights() {
        let m = f.metrics();
        let key = entities::flight(f.name(), f.id);
        for d in LawMetrics::METRICS {
            if let Some(v) = (d.get)(&m) {
                rec.log(entities::metric(&key, d.key), &rerun::Scalars::single(v))?;
            }
        }
    }
    Ok(())
}

/// The run itself: one logged row per entity per step.
pub(super) fn fly_logged(
    rec: &RecordingStream,
    world: &mut World,
    flights: Vec<FlightLog>,
    formation: &[FormationLog],
    field: &QuiverShown<'_>,
    interrupt: &AtomicBool,
) -> Result<RecordingEnd, RecordError> {
    let scenario = world.scenario().clone();
    let dt = scenario.dt_s;
    let total = world.total_steps();
    let obstacles = scenario.obstacles.clone();
    let arrow_len = 0.5 * scenario.path_scale();
    let mut laws = flights;
    let every = field.options.every_steps(dt);
    let metrics_every = ((entities::METRICS_EVERY_S / dt).round() as u64).max(1);

    set_time(rec, world.step_index(), dt);
    for w in feasibility_warnings(&scenario) {
        event(
            rec,
            rerun::TextLogLevel::WARN,
            format!("warning: {}", w.message),
        )?;
    }
    if every.is_some() {
        log_field(rec, world, field)?;
    }

    let mut progress = progress::Progress::new(total);
    let mut outcome = RecordingEnd::Finished;
    while !world.is_finished() {
        if interrupt.load(Ordering::SeqCst) {
            let k = world.step_index();
            outcome = RecordingEnd::Interrupted {
                step: k,
                total,
                t_s: world.time(),
            };
            event(
                rec,
                rerun::TextLogLevel::WARN,
                format!(
                    "interrupted (Ctrl-C) at t = {:.1} s, after step {k} of {total}; \
                     the recording holds every step flown",
                    world.time()
                ),
            )?;
            break;
        }
        world.step();
        let k = world.step_index();
        set_time(rec, k, dt);
        let target = world.target().position;
        rec.log(entities::TARGET, &rerun::Points2D::new([f2(target)]))?;
        rec.log(
            entities::PATH,
            &rerun::Transform3D::from_translation([target.x as f32, target.y as f32, 0.0]),
        )?;
        for (flight, law) in world.flights().iter().zip(&mut laws) {
            let Some(s) = flight.last else { continue };
            rec.log(
                law.vehicle.as_str(),
                &rerun::Points2D::new([f2(s.position)]),
            )?;
            let dir = DVec2::new(s.heading.cos(), s.heading.sin()) * arrow_len;
            rec.log(
                law.heading.as_str(),
                &rerun::Arrows2D::from_vectors([f2(dir)]).with_origins([f2(s.position)]),
            )?;
            rec.log(
                law.radial_error.as_str(),
                &rerun::Scalars::single(s.radial_error),
            )?;
            rec.log(law.turn_rate.as_str(), &rerun::Scalars::single(s.turn_rate))?;
            if let Some(w) = s.blend_weight {
                rec.log(law.blend_weight.as_str(), &rerun::Scalars::single(w))?;
            }
            let heading_error = s
                .commanded_heading
                .map_or(0.0, |c| wrap_angle(c - s.heading));
            rec.log(
                law.heading_error.as_str(),
                &rerun::Scalars::single(heading_error),
            )?;

            let m = flight.metrics();
            if !law.first_entry
                && let Some(t) = m.first_entry_time_s
            {
                law.first_entry = true;
                event(
                    rec,
                    rerun::TextLogLevel::INFO,
                    format!(
                        "{}: first entered the band |e| ≤ ε at t = {t:.1} s",
                        law.name
                    ),
                )?;
            }
            if !law.converged
                && let Some(t) = m.convergence_time_s
            {
                law.converged = true;
                // Stamped where it happened (the start of the settled
                // window), not where it was detected one orbit later.
                let j = (t / dt).round() as u64;
                set_time(rec, j, dt);
                event(
                    rec,
                    rerun::TextLogLevel::INFO,
                    format!(
                        "{}: converged (settled in the band for one orbit) at t = {t:.1} s; \
                         detected at t = {:.1} s",
                        law.name, s.t
                    ),
                )?;
                set_time(rec, k, dt);
            }
            for (i, o) in obstacles.iter().enumerate() {
                let inside = (s.position - o.center).length() < o.radius;
                if inside != law.inside[i] {
                    law.inside[i] = inside;
                    let verb = if inside { "entered" } else { "left" };
                    event(
                        rec,
                        rerun::TextLogLevel::WARN,
                        format!(
                            "{}: {verb} obstacle {i}'s radius R = {} at t = {:.1} s",
                            law.name, o.radius, s.t
                        ),
                    )?;
                }
            }
        }
        log_formation(rec, world, formation)?;
        if every.is_some_and(|e| k.is_multiple_of(e)) {
            log_field(rec, world, field)?;
        }
        if k.is_multiple_of(metrics_every) || world.is_finished() {
            log_metrics(rec, world)?;
        }
        progress.update(k, world.time());
    }
    progress.finish();

    let table = RunReport::new(world).to_table();
    let heading = match outcome {
        RecordingEnd::Finished => "final metrics".to_owned(),
        RecordingEnd::Interrupted { step, total, .. } => {
            format!("metrics over the {step} of {total} steps flown before the interruption")
        }
    };
    event(
        rec,
        rerun::TextLogLevel::INFO,
        format!("{heading}:\n{table}"),
    )?;
    Ok(outcome)
}
