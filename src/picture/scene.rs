//! One description of what a world looks like, as plain data in world
//! coordinates: the path (any shape, maths §10) and its ±ε band, the
//! obstacles with their half-activation ring, the target and its trail,
//! each flight's vehicle and trail, labels and the legend. [`Scene::world`]
//! builds it from a [`World`]; the quiver rides beside it in a
//! [`super::WorldFrame`].
//!
//! Every output draws this one description: the GPU renderer
//! ([`super::renderer`]), egui's painter when there is no GPU renderer
//! ([`super::painter`]), the PNG figures (the GPU renderer offscreen), and
//! the recorder, which turns it into rerun archetypes (`crate::record`).
//! Each item says what it is ([`Role`]), so a recording can put it on its
//! entity and a test can leave one part out.
//!
//! Drawing order, the same in every output: first every stroke (lines and
//! circle outlines) in the order of [`Scene::items`], then every fill
//! (disks, rectangles, markers) in that order; the labels and the legend
//! over everything.

use glam::DVec2;

use crate::field::Obstacle;
use crate::field::path::PathGeometry;
use crate::sim::formation::NewsAge;
use crate::sim::{FlightId, World};

use super::palette::{self, Rgba};
use super::view::WorldView;

/// Segments used for a full circle (outline or disk).
pub const CIRCLE_SEGMENTS: usize = 128;

/// What an item of the scene shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Role {
    /// Grid lines at the axes' ticks.
    Grid,
    /// The path the vehicles converge to.
    Path,
    /// The edges of the band `|e| ≤ ε` around the path.
    Band,
    /// Obstacle `i` of the scenario (fill, keep-out circle, half-activation
    /// ring, centre).
    Obstacle(usize),
    /// The target's marker.
    Target,
    /// The target's trail.
    TargetTrail,
    /// A flight's vehicle marker.
    Vehicle(FlightId),
    /// A flight's trail.
    Trail(FlightId),
    /// Anything of a figure that is not a world (plot lines, heatmap cells).
    Plot,
    /// The ghost flights' trails (the app's; [`crate::sim::ghosts`]).
    Ghosts,
    /// The radio links of law `law`'s formation (maths §12): half a
    /// segment per directed link, from the vehicle that hears to the
    /// middle, coloured by the age of its latest news.
    Links(usize),
}

/// A marker's shape; its size is in pixels, whatever the zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Marker {
    /// A vehicle: an isosceles triangle pointing along `heading` (radians,
    /// counter-clockwise from +x).
    Triangle {
        /// Heading, radians.
        heading: f64,
    },
    /// A diamond (the target).
    Diamond,
    /// A filled dot.
    Dot,
}

impl Marker {
    /// The marker's triangles as pixel offsets from its anchor (y up), for a
    /// marker of "radius" `size_px`.
    pub fn triangles(self, size_px: f32) -> Vec<[[f32; 2]; 3]> {
        let s = size_px;
        match self {
            Self::Triangle { heading } => {
                let (sn, cs) = (heading.sin() as f32, heading.cos() as f32);
                let rot = |x: f32, y: f32| [x * cs - y * sn, x * sn + y * cs];
                vec![[
                    rot(s, 0.0),
                    rot(-0.6 * s, 0.55 * s),
                    rot(-0.6 * s, -0.55 * s),
                ]]
            }
            Self::Diamond => vec![
                [[s, 0.0], [0.0, s], [-s, 0.0]],
                [[s, 0.0], [-s, 0.0], [0.0, -s]],
            ],
            Self::Dot => {
                const N: usize = 16;
                let at = |i: usize| {
                    let a = i as f32 / N as f32 * std::f32::consts::TAU;
                    [s * a.cos(), s * a.sin()]
                };
                (0..N).map(|i| [[0.0, 0.0], at(i), at(i + 1)]).collect()
            }
        }
    }
}

/// How many points a path's outline has at most.
pub const PATH_POINTS: usize = 720;

/// How far a line path is drawn either side of the target.
pub const LINE_HALF_LENGTH: f64 = 1e4;

/// `points` moved `by` along each point's normal (the left of the direction
/// of travel for `by > 0`; the normal from the neighbours, wrapping round
/// when the polyline closes on itself).
fn offset_polyline(points: &[DVec2], by: f64) -> Vec<DVec2> {
    let n = points.len();
    let closed = n > 2 && points[0] == points[n - 1];
    (0..n)
        .map(|i| {
            let before = match (i, closed) {
                (0, true) => points[n - 2],
                (0, false) => points[0],
                _ => points[i - 1],
            };
            let after = match (i + 1 == n, closed) {
                (true, true) => points[1],
                (true, false) => points[n - 1],
                _ => points[i + 1],
            };
            let normal = (after - before).perp().normalize_or_zero();
            points[i] + by * normal
        })
        .collect()
}

/// An item's geometry, in world coordinates; widths and marker sizes in
/// pixels.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// An open polyline (stroke); a circle's outline is one of
    /// [`CIRCLE_SEGMENTS`] segments ([`circle_points`]).
    Polyline {
        /// Its points.
        points: Vec<DVec2>,
        /// Line width, pixels.
        width_px: f32,
    },
    /// Separate straight segments (stroke), two points each: many short
    /// lines of one colour in one item (the ghosts' trails).
    Segments {
        /// The segments' ends, `[a0, b0, a1, b1, …]`.
        points: Vec<DVec2>,
        /// Line width, pixels.
        width_px: f32,
    },
    /// A filled convex polygon (fill): a disk, a rectangle.
    Fill {
        /// Its corners, in order around it.
        points: Vec<DVec2>,
    },
    /// A marker of a pixel size at a world point (fill), over an
    /// [`palette::OUTLINE`] copy of itself `outline_px` across when that is
    /// larger than `size_px`.
    Marker {
        /// Where.
        at: DVec2,
        /// Which shape.
        kind: Marker,
        /// Its size, pixels ([`Marker::triangles`]).
        size_px: f32,
        /// The size of the rim behind it, pixels (0: none).
        outline_px: f32,
    },
}

/// One vertex of a filled triangle: a world point plus a pixel offset (y
/// up), so markers keep their size when zooming.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FillVertex {
    /// The world point.
    pub at: DVec2,
    /// Offset from it, pixels, y up.
    pub offset_px: [f32; 2],
}

/// The points of a circle's outline, closed ([`CIRCLE_SEGMENTS`] + 1).
pub fn circle_points(center: DVec2, radius: f64) -> impl Iterator<Item = DVec2> {
    (0..=CIRCLE_SEGMENTS).map(move |i| {
        let a = i as f64 / CIRCLE_SEGMENTS as f64 * std::f64::consts::TAU;
        center + radius * DVec2::new(a.cos(), a.sin())
    })
}

/// What a flight is called in legends, labels and the app's hover: its
/// law's name, and in a formation (`vehicles_per_law > 1`) `#k` after it
/// for the law's vehicle k (from `#0`), as the phase errors `e(i,j)` count.
pub fn flight_label(name: &str, id: FlightId, vehicles_per_law: usize) -> String {
    if vehicles_per_law <= 1 && id.vehicle == 0 {
        name.to_owned()
    } else {
        format!("{name} #{}", id.vehicle)
    }
}

/// What a formation's edge `(i, j)` (vehicle indices) of law `law` is
/// called in the app's phase-error legend and the recording's series:
/// `gvf-sum e(0,1)`.
pub fn edge_label(law: &str, i: usize, j: usize) -> String {
    format!("{law} e({i},{j})")
}

/// One thing drawn: what it is, its colour and its geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// What it shows.
    pub role: Role,
    /// Its colour.
    pub color: Rgba,
    /// Its geometry.
    pub shape: Geometry,
}

impl Item {
    /// Whether it is drawn in the stroke pass (lines, outlines) rather
    /// than the fill pass.
    pub fn is_stroke(&self) -> bool {
        matches!(
            self.shape,
            Geometry::Polyline { .. } | Geometry::Segments { .. }
        )
    }

    /// A stroke's width in pixels (0 for a fill).
    pub fn width_px(&self) -> f32 {
        match self.shape {
            Geometry::Polyline { width_px, .. } | Geometry::Segments { width_px, .. } => width_px,
            _ => 0.0,
        }
    }

    /// A stroke's straight segments, in order (none for a fill).
    pub fn for_each_segment(&self, mut f: impl FnMut(DVec2, DVec2)) {
        match &self.shape {
            Geometry::Polyline { points, .. } => {
                for w in points.windows(2) {
                    f(w[0], w[1]);
                }
            }
            Geometry::Segments { points, .. } => {
                for w in points.chunks_exact(2) {
                    f(w[0], w[1]);
                }
            }
            _ => {}
        }
    }

    /// A fill's triangles with their colours, in drawing order (none for a
    /// stroke): a polygon as a fan from its first corner; a marker's rim
    /// first, then the marker.
    pub fn for_each_triangle(&self, mut f: impl FnMut([FillVertex; 3], Rgba)) {
        let at = |at: DVec2, offset_px: [f32; 2]| FillVertex { at, offset_px };
        match &self.shape {
            Geometry::Fill { points } => {
                for w in points.get(1..).unwrap_or_default().windows(2) {
                    let z = [0.0; 2];
                    f([at(points[0], z), at(w[0], z), at(w[1], z)], self.color);
                }
            }
            Geometry::Marker {
                at: p,
                kind,
                size_px,
                outline_px,
            } => {
                let mut marker = |size: f32, color: Rgba| {
                    for t in kind.triangles(size) {
                        f(t.map(|o| at(*p, o)), color);
                    }
                };
                if outline_px > size_px {
                    marker(*outline_px, palette::OUTLINE);
                }
                marker(*size_px, self.color);
            }
            Geometry::Polyline { .. } | Geometry::Segments { .. } => {}
        }
    }
}

/// A text at a world point, drawn centred just above it.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// What it names.
    pub role: Role,
    /// The world point it stands on.
    pub at: DVec2,
    /// The text.
    pub text: String,
    /// Its colour.
    pub color: Rgba,
}

/// What a world (or a plot) looks like: items, labels and the legend.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// The items, in drawing order (strokes first, then fills; see the
    /// module's doc).
    pub items: Vec<Item>,
    /// Texts on the picture.
    pub labels: Vec<Label>,
    /// The legend: a name and a line colour each (the flights, the target).
    pub legend: Vec<(String, Rgba)>,
}

/// Which trails a world's scene shows.
#[derive(Clone, Copy, Debug)]
pub enum Trails<'a> {
    /// None.
    None,
    /// The world's recorded series ([`World::record_series`]), from the
    /// start.
    Series,
    /// These: the target's, then one per flight in the world's order.
    Given {
        /// The target's trail.
        target: &'a [DVec2],
        /// One per flight.
        flights: &'a [Vec<DVec2>],
    },
}

impl Scene {
    /// Adds an item.
    pub fn push(&mut self, role: Role, color: Rgba, shape: Geometry) {
        self.items.push(Item { role, color, shape });
    }

    /// An open polyline (nothing for fewer than two points).
    pub fn polyline(&mut self, role: Role, points: &[DVec2], color: Rgba, width_px: f32) {
        if points.len() >= 2 {
            let points = points.to_vec();
            self.push(role, color, Geometry::Polyline { points, width_px });
        }
    }

    /// One straight segment.
    pub fn segment(&mut self, role: Role, a: DVec2, b: DVec2, color: Rgba, width_px: f32) {
        self.polyline(role, &[a, b], color, width_px);
    }

    /// The ghosts' trails of the first `limit` ghosts, put first (under
    /// everything else): one item per segment age, newest first, its
    /// colour fading from [`palette::GHOST`] to transparent with age.
    pub fn ghost_trails(&mut self, ghosts: &crate::sim::ghosts::Ghosts, limit: usize) {
        let total = crate::sim::ghosts::TRAIL_POINTS as f32;
        let mut items = Vec::with_capacity(ghosts.segment_count());
        for j in 0..ghosts.segment_count() {
            let mut points = Vec::new();
            if ghosts.segments(j, limit, &mut points).is_none() || points.is_empty() {
                break;
            }
            let mut color = palette::GHOST;
            color[3] *= 1.0 - j as f32 / total;
            items.push(Item {
                role: Role::Ghosts,
                color,
                shape: Geometry::Segments {
                    points,
                    width_px: 1.0,
                },
            });
        }
        self.items.splice(0..0, items);
    }

    /// A circle's outline.
    pub fn circle(&mut self, role: Role, center: DVec2, radius: f64, color: Rgba, width_px: f32) {
        let points = circle_points(center, radius).collect();
        self.push(role, color, Geometry::Polyline { points, width_px });
    }

    /// A filled axis-aligned rectangle between corners `a` and `b`.
    pub fn rect(&mut self, role: Role, a: DVec2, b: DVec2, color: Rgba) {
        let points = vec![a, DVec2::new(b.x, a.y), b, DVec2::new(a.x, b.y)];
        self.push(role, color, Geometry::Fill { points });
    }

    /// A marker of `size_px` pixels at a world point, without a rim.
    pub fn marker(&mut self, role: Role, at: DVec2, kind: Marker, size_px: f32, color: Rgba) {
        let shape = Geometry::Marker {
            at,
            kind,
            size_px,
            outline_px: 0.0,
        };
        self.push(role, color, shape);
    }

    /// Grid lines at the axes' ticks over the view, put first (under
    /// everything else).
    pub fn grid(&mut self, view: &WorldView) {
        let [xs, ys] = view.ticks();
        let mut grid = Self::default();
        for x in xs {
            let (a, b) = (DVec2::new(x, view.y[0]), DVec2::new(x, view.y[1]));
            grid.segment(Role::Grid, a, b, palette::GRID, 1.0);
        }
        for y in ys {
            let (a, b) = (DVec2::new(view.x[0], y), DVec2::new(view.x[1], y));
            grid.segment(Role::Grid, a, b, palette::GRID, 1.0);
        }
        self.items.splice(0..0, grid.items);
    }

    /// The path: the standoff circle of radius `r` around the target.
    pub fn standoff(&mut self, center: DVec2, r: f64) {
        self.circle(Role::Path, center, r, palette::PATH, 2.0);
    }

    /// The path around the target at `center`, and its band `|e| ≤ ε`: a
    /// circle as [`Self::standoff`] and [`Self::band`]; another shape as
    /// its outline ([`PathGeometry::outline`], a line [`LINE_HALF_LENGTH`]
    /// either side of the target) with the band's edges offset ε along the
    /// outline's normals.
    pub fn path(&mut self, geometry: &PathGeometry, center: DVec2, epsilon: f64) {
        if let Some(r) = geometry.path().circle_radius() {
            self.standoff(center, r);
            self.band(center, r, epsilon);
            return;
        }
        for line in geometry.outline(PATH_POINTS, LINE_HALF_LENGTH) {
            let points: Vec<DVec2> = line.iter().map(|&p| p + center).collect();
            self.polyline(Role::Path, &points, palette::PATH, 2.0);
            for side in [-epsilon, epsilon] {
                let edge = offset_polyline(&points, side);
                self.polyline(Role::Band, &edge, palette::BAND, 1.0);
            }
        }
    }

    /// The band `|e| ≤ ε` around the standoff circle: circles at `r ± ε`
    /// (the inner one only where it has a radius).
    pub fn band(&mut self, center: DVec2, r: f64, epsilon: f64) {
        if r - epsilon > 0.0 {
            self.circle(Role::Band, center, r - epsilon, palette::BAND, 1.0);
        }
        self.circle(Role::Band, center, r + epsilon, palette::BAND, 1.0);
    }

    /// Obstacle `i`: a light keep-out fill, its keep-out circle, a faint
    /// ring where the activation falls to one half, its centre and its
    /// name.
    pub fn obstacle(&mut self, i: usize, o: &Obstacle) {
        let role = Role::Obstacle(i);
        let points = circle_points(o.center, o.radius).collect();
        self.push(role, palette::OBSTACLE_FILL, Geometry::Fill { points });
        self.circle(role, o.center, o.radius, palette::OBSTACLE, 2.0);
        let half = o.radius * o.activation.half_radius_fraction();
        self.circle(role, o.center, half, palette::OBSTACLE_HALF, 1.0);
        self.marker(role, o.center, Marker::Dot, 2.5, palette::OBSTACLE);
        self.labels.push(Label {
            role,
            at: o.center + DVec2::new(0.0, o.radius),
            text: format!("obstacle {i}"),
            color: palette::OBSTACLE,
        });
    }

    /// The target's trail and marker.
    pub fn target(&mut self, position: DVec2, trail: &[DVec2]) {
        self.polyline(Role::TargetTrail, trail, palette::TARGET_TRAIL, 1.5);
        self.marker(
            Role::Target,
            position,
            Marker::Diamond,
            7.0,
            palette::TARGET,
        );
    }

    /// A flight's trail and vehicle (a heading triangle on a dark rim), in
    /// `color` (its law's: [`palette::flight_color`]).
    pub fn flight(
        &mut self,
        id: FlightId,
        color: Rgba,
        position: DVec2,
        heading: f64,
        trail: &[DVec2],
    ) {
        self.polyline(Role::Trail(id), trail, color, 2.0);
        let shape = Geometry::Marker {
            at: position,
            kind: Marker::Triangle { heading },
            size_px: 8.5,
            outline_px: 11.0,
        };
        self.push(Role::Vehicle(id), color, shape);
    }

    /// The radio links of law `law`'s formation at the world's clock: for
    /// each link (receiver `i` hears sender `j`) the half of the segment
    /// from `i` towards `j` that ends at their middle, in the colour of
    /// the age of `i`'s latest news of `j` ([`palette::link_color`]), so a
    /// pair that hears each other both ways is one line, each half saying
    /// what its end knows. Nothing without a formation.
    pub fn links(&mut self, world: &World, law: usize) {
        let (Some(plan), Some(radio)) = (world.formation_plan(), world.formation_radio(law)) else {
            return;
        };
        let flights = world.law_flights(law);
        let dt = world.scenario().dt_s;
        for (link, age) in plan.links.iter().zip(radio.news_ages(world.time())) {
            let (Some(a), Some(b)) = (flights.get(link.receiver), flights.get(link.sender)) else {
                continue;
            };
            let (a, b) = (a.vehicle.position, b.vehicle.position);
            let color = palette::link_color(NewsAge::of(age, &plan.radio, dt));
            self.segment(Role::Links(law), a, (a + b) * 0.5, color, 1.5);
        }
    }

    /// The links' legend entries (one per [`NewsAge`]), for a world with a
    /// formation.
    pub fn links_legend(&mut self) {
        for (age, text) in [
            (NewsAge::Fresh, "link: fresh news"),
            (NewsAge::Stale, "link: stale news (used)"),
            (NewsAge::Dropped, "link: no news or timed out"),
        ] {
            self.legend
                .push((text.to_owned(), palette::link_color(age)));
        }
    }

    /// The world now: obstacles, path and band, target, and (with
    /// `vehicles`) every flight, in a formation its radio links
    /// ([`Self::links`]), and a legend naming them; `trails` as asked.
    pub fn world(world: &World, trails: Trails<'_>, vehicles: bool) -> Self {
        let mut s = Self::default();
        let scenario = world.scenario();
        let target = world.target().position;
        for (i, o) in scenario.obstacles.iter().enumerate() {
            s.obstacle(i, o);
        }
        s.path(
            world.geometry(),
            target,
            scenario.epsilon_on(world.geometry()),
        );
        let target_trail: Vec<DVec2> = match trails {
            Trails::None => Vec::new(),
            Trails::Series => {
                let series = world.flights().first().map_or(&[][..], |f| f.series());
                std::iter::once(scenario.target.start)
                    .chain(series.iter().map(|x| x.target))
                    .collect()
            }
            Trails::Given { target, .. } => target.to_vec(),
        };
        s.target(target, &target_trail);
        if !vehicles {
            return s;
        }
        for (i, f) in world.flights().iter().enumerate() {
            let trail: Vec<DVec2> = match trails {
                Trails::None => Vec::new(),
                Trails::Series => std::iter::once(scenario.vehicle.start)
                    .chain(f.series().iter().map(|x| x.position))
                    .collect(),
                Trails::Given { flights, .. } => flights.get(i).cloned().unwrap_or_default(),
            };
            let color = palette::flight_color(world, f.id);
            s.flight(f.id, color, f.vehicle.position, f.vehicle.heading, &trail);
            let entry = (
                flight_label(f.name(), f.id, world.vehicles_per_law()),
                color,
            );
            s.legend.push(entry);
        }
        s.legend.push(("target".to_owned(), palette::TARGET_TRAIL));
        if world.formation_plan().is_some() {
            for law in 0..world.law_count() {
                s.links(world, law);
            }
            s.links_legend();
        }
        s
    }

    /// Keeps the items and labels whose role `keep` accepts.
    pub fn retain(&mut self, mut keep: impl FnMut(Role) -> bool) {
        self.items.retain(|i| keep(i.role));
        self.labels.retain(|l| keep(l.role));
    }

    /// The items of `role`, in order.
    pub fn items_of(&self, role: Role) -> impl Iterator<Item = &Item> {
        self.items.iter().filter(move |i| i.role == role)
    }
}
