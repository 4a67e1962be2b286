//! The scene around the quiver, as plain data in world coordinates: line
//! segments (pixel widths) and filled marker triangles (pixel or world
//! sizes). Helpers build the standard pieces: standoff circle, target,
//! vehicles, obstacles, grid.

use glam::DVec2;

use crate::field::Obstacle;
use crate::sim::World;

use super::gpu_types::{LineInstance, MarkerVertex};
use super::{WorldView, overlay, palette};

/// Segments used for a full circle.
pub const CIRCLE_SEGMENTS: usize = 128;

/// A marker's shape (its size is in pixels).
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

/// Lines and markers to draw over the arrows, in order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Line segments.
    pub lines: Vec<LineInstance>,
    /// Filled triangles, three vertices each (drawn after the lines).
    pub markers: Vec<MarkerVertex>,
}

fn f2(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

impl Scene {
    /// Empties the scene, keeping its allocations.
    pub fn clear(&mut self) {
        self.lines.clear();
        self.markers.clear();
    }

    /// One segment.
    pub fn segment(&mut self, a: DVec2, b: DVec2, color: [f32; 4], width_px: f32) {
        self.lines.push(LineInstance {
            a: f2(a),
            b: f2(b),
            color,
            width_px,
            _pad: [0.0; 3],
        });
    }

    /// An open polyline.
    pub fn polyline(&mut self, points: &[DVec2], color: [f32; 4], width_px: f32) {
        for w in points.windows(2) {
            self.segment(w[0], w[1], color, width_px);
        }
    }

    /// A circle outline.
    pub fn circle(&mut self, center: DVec2, radius: f64, color: [f32; 4], width_px: f32) {
        let pts: Vec<DVec2> = (0..=CIRCLE_SEGMENTS)
            .map(|i| {
                let a = i as f64 / CIRCLE_SEGMENTS as f64 * std::f64::consts::TAU;
                center + radius * DVec2::new(a.cos(), a.sin())
            })
            .collect();
        self.polyline(&pts, color, width_px);
    }

    /// A filled disk of a world radius.
    pub fn disk(&mut self, center: DVec2, radius: f64, color: [f32; 4]) {
        let at = |i: usize| {
            let a = i as f64 / CIRCLE_SEGMENTS as f64 * std::f64::consts::TAU;
            f2(center + radius * DVec2::new(a.cos(), a.sin()))
        };
        for i in 0..CIRCLE_SEGMENTS {
            for anchor in [f2(center), at(i), at(i + 1)] {
                self.markers.push(MarkerVertex {
                    anchor,
                    offset_px: [0.0, 0.0],
                    color,
                });
            }
        }
    }

    /// A marker of `size_px` pixels at a world point.
    pub fn marker(&mut self, at: DVec2, shape: Marker, size_px: f32, color: [f32; 4]) {
        let anchor = f2(at);
        let mut tri = |a: [f32; 2], b: [f32; 2], c: [f32; 2]| {
            for offset_px in [a, b, c] {
                self.markers.push(MarkerVertex {
                    anchor,
                    offset_px,
                    color,
                });
            }
        };
        let s = size_px;
        match shape {
            Marker::Triangle { heading } => {
                let (sn, cs) = (heading.sin() as f32, heading.cos() as f32);
                let rot = |x: f32, y: f32| [x * cs - y * sn, x * sn + y * cs];
                tri(
                    rot(s, 0.0),
                    rot(-0.6 * s, 0.55 * s),
                    rot(-0.6 * s, -0.55 * s),
                );
            }
            Marker::Diamond => {
                tri([s, 0.0], [0.0, s], [-s, 0.0]);
                tri([s, 0.0], [-s, 0.0], [0.0, -s]);
            }
            Marker::Dot => {
                const N: usize = 16;
                for i in 0..N {
                    let a0 = i as f32 / N as f32 * std::f32::consts::TAU;
                    let a1 = (i + 1) as f32 / N as f32 * std::f32::consts::TAU;
                    tri(
                        [0.0, 0.0],
                        [s * a0.cos(), s * a0.sin()],
                        [s * a1.cos(), s * a1.sin()],
                    );
                }
            }
        }
    }

    /// Grid lines at the axes' tick positions over the view.
    pub fn grid(&mut self, view: &WorldView, color: [f32; 4]) {
        for x in overlay::nice_ticks(view.x[0], view.x[1], 8) {
            self.segment(
                DVec2::new(x, view.y[0]),
                DVec2::new(x, view.y[1]),
                color,
                1.0,
            );
        }
        for y in overlay::nice_ticks(view.y[0], view.y[1], 8) {
            self.segment(
                DVec2::new(view.x[0], y),
                DVec2::new(view.x[1], y),
                color,
                1.0,
            );
        }
    }

    /// The standoff circle of radius `r` around the target.
    pub fn standoff(&mut self, center: DVec2, r: f64) {
        self.circle(center, r, palette::STANDOFF, 2.0);
    }

    /// The target marker and its trail.
    pub fn target(&mut self, position: DVec2, trail: &[DVec2]) {
        self.polyline(trail, palette::TARGET_TRAIL, 1.5);
        self.marker(position, Marker::Diamond, 7.0, palette::TARGET);
    }

    /// A vehicle (heading triangle) and its trail.
    pub fn vehicle(&mut self, position: DVec2, heading: f64, trail: &[DVec2], color: [f32; 4]) {
        self.polyline(trail, color, 2.0);
        self.marker(
            position,
            Marker::Triangle { heading },
            11.0,
            [0.0, 0.0, 0.0, 1.0],
        );
        self.marker(position, Marker::Triangle { heading }, 8.5, color);
    }

    /// An obstacle: a light keep-out fill, its keep-out circle, and a faint
    /// ring where the activation falls to one half.
    pub fn obstacle(&mut self, o: &Obstacle) {
        self.disk(o.center, o.radius, palette::OBSTACLE_FILL);
        self.circle(o.center, o.radius, palette::OBSTACLE, 2.0);
        self.circle(
            o.center,
            o.radius * o.activation.half_radius_fraction(),
            palette::OBSTACLE_HALF,
            1.0,
        );
        self.marker(o.center, Marker::Dot, 2.5, palette::OBSTACLE);
    }

    /// The whole world now: standoff circle, obstacles, target and every
    /// vehicle (colours by [`palette::law_color_by_name`]); with `trails`,
    /// the recorded series (see [`World::record_series`]) as trails.
    pub fn from_world(world: &World, trails: bool) -> Self {
        let mut s = Self::default();
        let target = world.target();
        let scenario = world.scenario();
        for o in &scenario.obstacles {
            s.obstacle(o);
        }
        s.standoff(target.position, scenario.path_scale());
        let target_trail: Vec<DVec2> = if trails {
            world
                .flights()
                .first()
                .map(|f| {
                    std::iter::once(scenario.target.start)
                        .chain(f.series().iter().map(|x| x.target))
                        .collect()
                })
                .unwrap_or_default()
        } else {
            Vec::new()
        };
        s.target(target.position, &target_trail);
        for (i, f) in world.flights().iter().enumerate() {
            let trail: Vec<DVec2> = if trails {
                std::iter::once(scenario.vehicle.start)
                    .chain(f.series().iter().map(|x| x.position))
                    .collect()
            } else {
                Vec::new()
            };
            s.vehicle(
                f.vehicle.position,
                f.vehicle.heading,
                &trail,
                palette::law_color_by_name(f.name(), i),
            );
        }
        s
    }
}
