//! The layout a recording opens in: the 2-D world beside the error plot of
//! every law (the paper's Fig. 10), the turn-rate and heading plots, the
//! events and the scenario.
//!
//! Written by hand from the blueprint archetypes rather than with
//! `rerun::blueprint::Blueprint`, for two reasons: that builder offers no
//! way to set a per-entity visible time range (the trails), and it builds
//! its own blueprint stream without `enabled(true)`, so under `RERUN=off` it
//! produces no messages (and the SDK then panics on the missing store info).
//! The paths and archetypes follow the SDK's own `log_to_stream` code.

use rerun::blueprint::components::{
    AutoLayout, AutoViews, ColumnShare, ContainerKind, IncludedContent, QueryExpression,
    RootContainer, RowShare, ViewClass, VisibleTimeRange,
};
use rerun::datatypes::{TimeInt, TimeRange, TimeRangeBoundary};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, RecordingId};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, ViewBlueprint, ViewContents, ViewportBlueprint, VisibleTimeRanges,
};
use rerun::external::uuid::Uuid;
use rerun::{EntityPath, RecordingStream, RecordingStreamBuilder, RecordingStreamResult};

use super::entities;

/// How far back the trails reach (seconds of simulated time).
pub const TRAIL_S: f64 = 30.0;

/// A view: its class, name and query.
struct ViewSpec {
    id: Uuid,
    class: &'static str,
    name: String,
    contents: Vec<String>,
    /// Entities shown over a trailing time window instead of latest-at.
    trails: Vec<String>,
}

/// A container or a view.
enum Node {
    View(ViewSpec),
    Container {
        id: Uuid,
        kind: ContainerKind,
        shares: Vec<f32>,
        children: Vec<Node>,
    },
}

impl Node {
    fn path(&self) -> String {
        match self {
            Self::View(v) => format!("view/{}", v.id),
            Self::Container { id, .. } => format!("container/{id}"),
        }
    }
}

fn view(class: &'static str, name: &str, contents: &[&str], trails: Vec<String>) -> Node {
    Node::View(ViewSpec {
        id: Uuid::new_v4(),
        class,
        name: name.to_owned(),
        contents: contents.iter().map(|s| (*s).to_owned()).collect(),
        trails,
    })
}

fn container(kind: ContainerKind, shares: &[f32], children: Vec<Node>) -> Node {
    Node::Container {
        id: Uuid::new_v4(),
        kind,
        shares: shares.to_vec(),
        children,
    }
}

/// The layout for a run of these flights (their [`entities::flight`]
/// names); a formation's phase errors beside the error plot.
fn layout(flights: &[String], formation: bool) -> Node {
    let mut trails: Vec<String> = flights.iter().map(|f| entities::vehicle(f)).collect();
    trails.push(entities::TARGET.to_owned());
    let world = view("2D", "World", &["+ /world/**"], trails);
    let error = view(
        "TimeSeries",
        "Radial error e = |p − c| − r (Fig. 10)",
        &["+ /plots/radial_error/**"],
        Vec::new(),
    );
    let turn = view(
        "TimeSeries",
        "Turn rate (rad/s)",
        &["+ /plots/turn_rate/**"],
        Vec::new(),
    );
    let heading = view(
        "TimeSeries",
        "Commanded − actual heading (rad)",
        &["+ /plots/heading_error/**"],
        Vec::new(),
    );
    let blend = view(
        "TimeSeries",
        "gvf-blend weight w of gvf-sum",
        &["+ /plots/blend_weight/**"],
        Vec::new(),
    );
    let error = if formation {
        let phase = view(
            "TimeSeries",
            "Phase errors e_ij (°), each edge",
            &["+ /plots/phase_error/**"],
            Vec::new(),
        );
        container(ContainerKind::Horizontal, &[1.0, 1.0], vec![error, phase])
    } else {
        error
    };
    let events = view("TextLog", "Events", &["+ /events/**"], Vec::new());
    let scenario = view("TextDocument", "Scenario", &["+ /scenario"], Vec::new());
    container(
        ContainerKind::Horizontal,
        &[3.0, 2.0],
        vec![
            world,
            container(
                ContainerKind::Vertical,
                &[2.0, 1.0, 1.0],
                vec![
                    error,
                    container(ContainerKind::Tabs, &[], vec![turn, heading, blend]),
                    container(ContainerKind::Tabs, &[], vec![events, scenario]),
                ],
            ),
        ],
    )
}

/// The trailing window `[cursor − TRAIL_S, cursor]` on both timelines.
fn trail_ranges(dt_s: f64) -> VisibleTimeRanges {
    let window = |timeline: &str, back: i64| {
        VisibleTimeRange(rerun::datatypes::VisibleTimeRange {
            timeline: timeline.into(),
            range: TimeRange {
                start: TimeRangeBoundary::CursorRelative(TimeInt::from(-back)),
                end: TimeRangeBoundary::CursorRelative(TimeInt::from(0)),
            },
        })
    };
    let steps = (TRAIL_S / dt_s).round() as i64;
    VisibleTimeRanges::new([
        window(entities::SIM_TIME, (TRAIL_S * 1e9) as i64),
        window(entities::STEP, steps),
    ])
}

fn log_node(node: &Node, bp: &RecordingStream, dt_s: f64) -> RecordingStreamResult<()> {
    match node {
        Node::View(v) => {
            let base = format!("view/{}", v.id);
            bp.log(
                format!("{base}/ViewContents"),
                &ViewContents::new(
                    v.contents
                        .iter()
                        .map(|q| QueryExpression(q.as_str().into())),
                ),
            )?;
            bp.log(
                base.as_str(),
                &ViewBlueprint::new(ViewClass(v.class.into()))
                    .with_display_name(v.name.as_str())
                    .with_space_origin("/"),
            )?;
            for entity in &v.trails {
                let path = ViewContents::blueprint_base_visualizer_path_for_entity(
                    v.id,
                    &EntityPath::from(entity.as_str()),
                );
                bp.log(path, &trail_ranges(dt_s))?;
            }
        }
        Node::Container {
            id,
            kind,
            shares,
            children,
        } => {
            for c in children {
                log_node(c, bp, dt_s)?;
            }
            let mut arch = ContainerBlueprint::new(*kind).with_contents(
                children
                    .iter()
                    .map(|c| IncludedContent(c.path().as_str().into())),
            );
            match kind {
                ContainerKind::Horizontal if !shares.is_empty() => {
                    arch = arch.with_col_shares(shares.iter().map(|&s| ColumnShare(s.into())));
                }
                ContainerKind::Vertical if !shares.is_empty() => {
                    arch = arch.with_row_shares(shares.iter().map(|&s| RowShare(s.into())));
                }
                _ => {}
            }
            bp.log(format!("container/{id}"), &arch)?;
        }
    }
    Ok(())
}

/// Sends the layout for these flights (their [`entities::flight`] names,
/// with a phase-error view for a `formation`) to `rec` and makes it active
/// (and the default).
pub fn send(
    rec: &RecordingStream,
    flights: &[String],
    dt_s: f64,
    formation: bool,
) -> RecordingStreamResult<()> {
    send_root(rec, layout(flights, formation), dt_s)
}

/// Sends a grid of views — each its class (`"2D"`, …), name and query
/// expressions — to `rec` as its active (and default) layout.
pub fn send_grid(
    rec: &RecordingStream,
    views: Vec<(&'static str, String, Vec<String>)>,
) -> RecordingStreamResult<()> {
    let children = views
        .into_iter()
        .map(|(class, name, contents)| {
            Node::View(ViewSpec {
                id: Uuid::new_v4(),
                class,
                name,
                contents,
                trails: Vec::new(),
            })
        })
        .collect();
    send_root(rec, container(ContainerKind::Grid, &[], children), 1.0)
}

fn send_root(rec: &RecordingStream, root: Node, dt_s: f64) -> RecordingStreamResult<()> {
    let app = rec
        .store_info()
        .map(|info| info.application_id().clone())
        .unwrap_or_else(|| super::APPLICATION_ID.into());
    let (bp, storage) = RecordingStreamBuilder::new(app)
        .recording_id(RecordingId::random())
        .enabled(true)
        .blueprint()
        .memory()?;
    bp.set_time_sequence("blueprint", 0);
    log_node(&root, &bp, dt_s)?;
    let root_id = match &root {
        Node::Container { id, .. } => *id,
        Node::View(v) => v.id,
    };
    bp.log(
        "viewport",
        &ViewportBlueprint::new()
            .with_root_container(RootContainer(root_id.into()))
            .with_auto_layout(AutoLayout(false.into()))
            .with_auto_views(AutoViews(false.into())),
    )?;
    drop(bp);
    let msgs: Vec<LogMsg> = storage.take();
    let Some(blueprint_id) = msgs.first().map(|m| m.store_id().clone()) else {
        return Ok(());
    };
    rec.send_blueprint(
        msgs,
        BlueprintActivationCommand {
            blueprint_id,
            make_active: true,
            make_default: true,
        },
    );
    Ok(())
}
