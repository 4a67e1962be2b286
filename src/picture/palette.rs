//! The one palette of every picture: the app's window (GPU or painter), the
//! PNG figures and the recordings all take their colours from here, so the
//! same flight has the same colour everywhere.
//!
//! Colours are `[f32; 4]` sRGB-encoded with straight alpha, as a PNG or
//! egui's `Color32` hold them; [`to_u8`] is the one rounding to 8-bit. The
//! flights' hues are chosen to stand apart from viridis (the quiver): warm
//! hues and black; the target in blue-free greys. A colour belongs to the
//! law it shows ([`LawHue`]), never to the law's place in a scenario's list.

use crate::field::LawKind;
use crate::sim::{FlightId, World};

/// An sRGB colour with straight alpha, each channel in `[0, 1]`.
pub type Rgba = [f32; 4];

/// The figure's background.
pub const BACKGROUND: Rgba = [1.0, 1.0, 1.0, 1.0];
/// The tint of an image drawn as it is (the basin map's texture).
pub const IMAGE_AS_IS: Rgba = [1.0, 1.0, 1.0, 1.0];
/// Grid lines.
pub const GRID: Rgba = [0.0, 0.0, 0.0, 0.10];
/// The path the vehicles converge to (today the standoff circle).
pub const PATH: Rgba = [0.0, 0.0, 0.0, 0.85];
/// The edges of the band `|e| ≤ ε` around the path.
pub const BAND: Rgba = [0.0, 0.0, 0.0, 0.25];
/// The target marker.
pub const TARGET: Rgba = [0.05, 0.05, 0.05, 1.0];
/// The target's trail.
pub const TARGET_TRAIL: Rgba = [0.35, 0.35, 0.35, 0.9];
/// An obstacle's keep-out circle, its centre and its label.
pub const OBSTACLE: Rgba = [0.55, 0.10, 0.10, 0.95];
/// An obstacle's keep-out fill.
pub const OBSTACLE_FILL: Rgba = [0.55, 0.10, 0.10, 0.10];
/// The faint ring where an obstacle's activation is one half.
pub const OBSTACLE_HALF: Rgba = [0.55, 0.10, 0.10, 0.40];
/// The rim drawn around a vehicle's marker.
pub const OUTLINE: Rgba = [0.0, 0.0, 0.0, 1.0];
/// Text and axes.
pub const TEXT: Rgba = [0.1, 0.1, 0.1, 1.0];
/// The app's selected obstacle.
pub const SELECTION: Rgba = [1.0, 170.0 / 255.0, 0.0, 1.0];
/// What a plot greys out (sweep points with feasibility warnings).
pub const SHADE: Rgba = [0.45, 0.45, 0.45, 0.22];
/// [`SHADE`]'s entry in a legend (more opaque, to be read as a line).
pub const SHADE_LEGEND: Rgba = [0.45, 0.45, 0.45, 0.6];
/// A heatmap cell whose figure is null.
pub const NULL_CELL: Rgba = [0.6, 0.6, 0.6, 1.0];
/// The veil over a heatmap cell with feasibility warnings.
pub const VEIL: Rgba = [1.0, 1.0, 1.0, 0.45];
/// The dot on a veiled heatmap cell.
pub const VEIL_DOT: Rgba = [0.15, 0.15, 0.15, 0.8];
/// The veiled cells' entry in a legend.
pub const VEIL_LEGEND: Rgba = [0.2, 0.2, 0.2, 0.8];

// The app's interface (on egui's light theme).
/// A notice about the adapter (a software rasterizer).
pub const UI_NOTICE: Rgba = [150.0 / 255.0, 80.0 / 255.0, 0.0, 1.0];
/// An error message: a scenario that does not validate, a typed φ that
/// does not parse.
pub const UI_ERROR: Rgba = [180.0 / 255.0, 20.0 / 255.0, 20.0 / 255.0, 1.0];
/// The side panel's message about a file that did not load or save.
pub const UI_FILE_ERROR: Rgba = [1.0, 110.0 / 255.0, 100.0 / 255.0, 1.0];
/// The side panel's message about a file loaded or saved.
pub const UI_FILE_OK: Rgba = [140.0 / 255.0, 220.0 / 255.0, 140.0 / 255.0, 1.0];
/// The end of the scenario reached: the label, the plot's mark and the
/// banner's text.
pub const UI_END: Rgba = [1.0, 230.0 / 255.0, 80.0 / 255.0, 1.0];
/// The banner behind the end-of-scenario text.
pub const UI_BANNER: Rgba = [0.0, 0.0, 0.0, 210.0 / 255.0];
/// The banner's text.
pub const UI_BANNER_TEXT: Rgba = [1.0, 1.0, 1.0, 1.0];
/// The cursor's read-out: its text and its backing.
pub const UI_READOUT_TEXT: Rgba = [0.0, 0.0, 0.0, 1.0];
/// The read-out's backing.
pub const UI_READOUT_BACK: Rgba = [1.0, 1.0, 1.0, 230.0 / 255.0];
/// The feasibility warnings' frame: fill, rim and text.
pub const UI_WARNING_FILL: Rgba = [90.0 / 255.0, 20.0 / 255.0, 20.0 / 255.0, 1.0];
/// The warnings' rim.
pub const UI_WARNING_RIM: Rgba = [1.0, 90.0 / 255.0, 90.0 / 255.0, 1.0];
/// The warnings' text.
pub const UI_WARNING_TEXT: Rgba = [1.0, 210.0 / 255.0, 200.0 / 255.0, 1.0];
/// The plot's mark of the scenario's duration.
pub const UI_DURATION: Rgba = [160.0 / 255.0, 160.0 / 255.0, 160.0 / 255.0, 1.0];

// The app's basin overlay (maths §11.2), translucent so the quiver and
// the flights stay readable over it; a ramp of its own (pale sand to
// green) so it is not read as the quiver's viridis.
/// A basin cell where no heading converges: the share ramp's low end.
pub const BASIN_SHARE_LOW: Rgba = [0.97, 0.92, 0.72, 0.60];
/// A basin cell where every heading converges: the ramp's high end.
pub const BASIN_SHARE_HIGH: Rgba = [0.10, 0.55, 0.30, 0.60];
/// A basin cell where none converges and some collide.
pub const BASIN_COLLIDED: Rgba = [0.35, 0.10, 0.45, 0.60];
/// A basin cell where none converges and none collides (never settled).
pub const BASIN_UNSETTLED: Rgba = [0.50, 0.50, 0.50, 0.60];

/// The basin overlay's colour of a cell whose converged share is `share`
/// (in `[0, 1]`), between [`BASIN_SHARE_LOW`] and [`BASIN_SHARE_HIGH`].
pub fn basin_share_color(share: f64) -> Rgba {
    let t = if share.is_finite() {
        share.clamp(0.0, 1.0) as f32
    } else {
        0.0
    };
    let mix = |i: usize| BASIN_SHARE_LOW[i] + (BASIN_SHARE_HIGH[i] - BASIN_SHARE_LOW[i]) * t;
    [mix(0), mix(1), mix(2), mix(3)]
}

// Singular points (maths §11.3): one glyph and one colour per kind.
/// A saddle (index −1).
pub const SINGULAR_SADDLE: Rgba = [0.10, 0.35, 0.85, 1.0];
/// A stable node.
pub const SINGULAR_STABLE_NODE: Rgba = [0.00, 0.55, 0.20, 1.0];
/// An unstable node.
pub const SINGULAR_UNSTABLE_NODE: Rgba = [0.85, 0.05, 0.05, 1.0];
/// A stable focus.
pub const SINGULAR_STABLE_FOCUS: Rgba = [0.00, 0.60, 0.60, 1.0];
/// An unstable focus.
pub const SINGULAR_UNSTABLE_FOCUS: Rgba = [0.95, 0.40, 0.00, 1.0];
/// A centre.
pub const SINGULAR_CENTRE: Rgba = [0.55, 0.20, 0.75, 1.0];
/// A degenerate zero.
pub const SINGULAR_DEGENERATE: Rgba = [0.40, 0.40, 0.40, 1.0];
/// A discontinuity of the field.
pub const SINGULAR_DISCONTINUITY: Rgba = [0.0, 0.0, 0.0, 1.0];
/// The pale disc behind a singular point's glyph.
pub const SINGULAR_BACKING: Rgba = [1.0, 1.0, 1.0, 0.85];

/// The colour of a singular point of `kind`.
pub fn singular_color(kind: crate::field::singular::SingularKind) -> Rgba {
    use crate::field::singular::SingularKind as K;
    match kind {
        K::Saddle => SINGULAR_SADDLE,
        K::StableNode => SINGULAR_STABLE_NODE,
        K::UnstableNode => SINGULAR_UNSTABLE_NODE,
        K::StableFocus => SINGULAR_STABLE_FOCUS,
        K::UnstableFocus => SINGULAR_UNSTABLE_FOCUS,
        K::Centre => SINGULAR_CENTRE,
        K::Degenerate => SINGULAR_DEGENERATE,
        K::Discontinuity => SINGULAR_DISCONTINUITY,
    }
}

// A formation's radio links (maths §12), by the age of the latest news:
// green, amber, red, apart from the laws' warm hues by their lightness and
// drawn thinner than the trails.
/// A link whose news is fresh ([`crate::sim::formation::NewsAge::Fresh`]).
pub const LINK_FRESH: Rgba = [0.10, 0.62, 0.25, 0.9];
/// A link whose news is stale but still used.
pub const LINK_STALE: Rgba = [0.95, 0.70, 0.05, 0.9];
/// A link with no news, or news older than the timeout (not used).
pub const LINK_DROPPED: Rgba = [0.80, 0.10, 0.10, 0.6];

/// The colour of a link whose latest news is of class `age`.
pub fn link_color(age: crate::sim::formation::NewsAge) -> Rgba {
    use crate::sim::formation::NewsAge as A;
    match age {
        A::Fresh => LINK_FRESH,
        A::Stale => LINK_STALE,
        A::Dropped => LINK_DROPPED,
    }
}

// Ghost flights: many turn-limited vehicles drawn as short fading trails.
/// A ghost's trail at its head (the tail fades to transparent).
pub const GHOST: Rgba = [0.15, 0.15, 0.35, 0.5];

/// gvf-sum's hue (red).
pub const GVF_SUM: Rgba = [0.89, 0.10, 0.11, 1.0];
/// gvf-normalized's hue (orange).
pub const GVF_NORMALIZED: Rgba = [0.90, 0.45, 0.00, 1.0];
/// lyapunov's hue (magenta).
pub const LYAPUNOV: Rgba = [0.80, 0.15, 0.75, 1.0];
/// gvf-parametric's hue (brown).
pub const GVF_PARAMETRIC: Rgba = [0.45, 0.25, 0.10, 1.0];
/// gvf-blend's hue (teal).
pub const GVF_BLEND: Rgba = [0.0, 0.55, 0.55, 1.0];
/// The hues of the researcher's own laws, the first custom law flown
/// black, the next ones these in turn (repeating after the last).
pub const CUSTOM_HUES: [Rgba; 3] = [
    [0.0, 0.0, 0.0, 1.0],
    [0.95, 0.35, 0.55, 1.0],
    [0.35, 0.35, 0.10, 1.0],
];

/// Whose colour a law wears: a built-in law its own in every scenario,
/// whatever else flies and in whichever order; a researcher's own law
/// (no built-in) the `n`-th of [`CUSTOM_HUES`], `n` counting only the
/// custom laws before it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LawHue {
    /// A built-in law.
    Builtin(LawKind),
    /// The `n`-th custom law (from 0).
    Custom(usize),
}

impl LawHue {
    /// The hue of each law of a list (each `Some` its built-in, `None` a
    /// custom law), in the list's order.
    pub fn of_laws(laws: impl IntoIterator<Item = Option<LawKind>>) -> Vec<Self> {
        let mut custom = 0;
        laws.into_iter()
            .map(|law| match law {
                Some(k) => Self::Builtin(k),
                None => {
                    custom += 1;
                    Self::Custom(custom - 1)
                }
            })
            .collect()
    }

    /// The hue of the world's `law`-th law (a [`FlightId::law`]).
    pub fn in_world(world: &World, law: usize) -> Self {
        let builtin = |i: usize| world.law_flights(i).first().and_then(|f| f.law().builtin());
        match builtin(law) {
            Some(k) => Self::Builtin(k),
            None => Self::Custom((0..law).filter(|&i| builtin(i).is_none()).count()),
        }
    }

    /// The law's colour (its first vehicle's).
    pub fn color(self) -> Rgba {
        match self {
            Self::Builtin(LawKind::GvfSum) => GVF_SUM,
            Self::Builtin(LawKind::GvfNormalized) => GVF_NORMALIZED,
            Self::Builtin(LawKind::Lyapunov) => LYAPUNOV,
            Self::Builtin(LawKind::GvfParametric) => GVF_PARAMETRIC,
            Self::Builtin(LawKind::GvfBlend) => GVF_BLEND,
            Self::Custom(n) => CUSTOM_HUES[n % CUSTOM_HUES.len()],
        }
    }
}

/// The colour of a built-in law as a whole (its first vehicle's), for
/// plots with one line per law and the law's name in the app.
pub fn law_color(law: LawKind) -> Rgba {
    LawHue::Builtin(law).color()
}

/// The most white a law's last vehicle's shade is mixed with.
pub const SHADE_RANGE: f32 = 0.7;

/// The colour of vehicle `vehicle` of a law's `vehicles` (its marker,
/// trail and plot lines; likewise an edge's phase-error line): the law's
/// hue for the first, and lighter shades of it spread evenly up to
/// [`SHADE_RANGE`] of white for the last, so that three vehicles differ
/// by a third of the range each and 64 still differ in 8-bit colour.
pub fn vehicle_color(hue: LawHue, vehicle: usize, vehicles: usize) -> Rgba {
    let hue = hue.color();
    let amount = if vehicles > 1 {
        SHADE_RANGE * vehicle.min(vehicles - 1) as f32 / (vehicles - 1) as f32
    } else {
        0.0
    };
    let mix = |c: f32| c + (1.0 - c) * amount;
    [mix(hue[0]), mix(hue[1]), mix(hue[2]), hue[3]]
}

/// The colour of the world's flight `id` ([`vehicle_color`] of its law's
/// [`LawHue::in_world`] among the law's vehicles).
pub fn flight_color(world: &World, id: FlightId) -> Rgba {
    vehicle_color(
        LawHue::in_world(world, id.law),
        id.vehicle,
        world.vehicles_per_law(),
    )
}

/// A colour as 8-bit sRGB with straight alpha (what a PNG pixel, egui's
/// `Color32::from_rgba_unmultiplied` and a rerun colour hold).
pub fn to_u8(c: Rgba) -> [u8; 4] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::choice::Choice as _;

    #[test]
    fn flights_of_one_law_share_its_hue_and_differ() {
        for hue in [LawHue::Builtin(LawKind::GvfNormalized), LawHue::Custom(0)] {
            assert_eq!(vehicle_color(hue, 0, 1), hue.color());
            for n in [2, 3, 6, 64] {
                assert_eq!(vehicle_color(hue, 0, n), hue.color());
                let shades: Vec<Rgba> = (0..n).map(|v| vehicle_color(hue, v, n)).collect();
                for (i, a) in shades.iter().enumerate() {
                    for b in &shades[i + 1..] {
                        assert_ne!(to_u8(*a), to_u8(*b), "{hue:?}, {n}: {shades:?}");
                    }
                }
            }
        }
        assert_eq!(
            LawHue::Custom(4).color(),
            CUSTOM_HUES[1],
            "custom hues repeat"
        );
    }

    #[test]
    fn every_law_its_own_colour() {
        let mut all: Vec<[u8; 4]> = LawKind::ALL
            .iter()
            .copied()
            .map(|k| to_u8(law_color(k)))
            .collect();
        all.push(to_u8(LawHue::Custom(0).color()));
        for (i, a) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(a), "{all:?}");
        }
        let hues = LawHue::of_laws([None, Some(LawKind::Lyapunov), None]);
        assert_eq!(
            hues,
            [
                LawHue::Custom(0),
                LawHue::Builtin(LawKind::Lyapunov),
                LawHue::Custom(1)
            ]
        );
    }

    #[test]
    fn rounding_to_8_bit() {
        assert_eq!(to_u8([0.0, 0.5, 1.0, 2.0]), [0, 128, 255, 255]);
    }
}
