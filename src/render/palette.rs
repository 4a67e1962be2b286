//! The one palette of every picture: the app's window (GPU or painter), the
//! PNG figures and the recordings all take their colours from here, so the
//! same flight has the same colour everywhere.
//!
//! Colours are `[f32; 4]` sRGB-encoded with straight alpha, as a PNG or
//! egui's `Color32` hold them; [`to_u8`] is the one rounding to 8-bit. The
//! flights' hues are chosen to stand apart from viridis (the quiver): warm
//! hues and black; the target in blue-free greys.

use crate::sim::FlightId;

/// An sRGB colour with straight alpha, each channel in `[0, 1]`.
pub type Rgba = [f32; 4];

/// The figure's background.
pub const BACKGROUND: Rgba = [1.0, 1.0, 1.0, 1.0];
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

/// The flights' hues by law index (the law's place among the laws flown),
/// repeating after the last. With the scenario's order of the built-in laws
/// (gvf-sum, gvf-normalized, lyapunov) these are red, orange and magenta;
/// a fourth law (e.g. a researcher's own) is black.
pub const LAW_HUES: [Rgba; 6] = [
    [0.89, 0.10, 0.11, 1.0],
    [0.90, 0.45, 0.00, 1.0],
    [0.80, 0.15, 0.75, 1.0],
    [0.0, 0.0, 0.0, 1.0],
    [0.45, 0.25, 0.10, 1.0],
    [0.95, 0.35, 0.55, 1.0],
];

/// The colour of a flight's vehicle, trail and plot lines: its law's hue
/// ([`LAW_HUES`] by law index) for the law's first vehicle, and lighter
/// shades of it for the next ones (15% more white each, up to 75%).
pub fn flight_color(id: FlightId) -> Rgba {
    let hue = LAW_HUES[id.law % LAW_HUES.len()];
    let amount = (0.15 * id.vehicle as f32).min(0.75);
    let mix = |c: f32| c + (1.0 - c) * amount;
    [mix(hue[0]), mix(hue[1]), mix(hue[2]), hue[3]]
}

/// The colour of the `law`-th law as a whole (its first vehicle's), for
/// plots with one line per law.
pub fn law_color(law: usize) -> Rgba {
    flight_color(FlightId { law, vehicle: 0 })
}

/// A colour as 8-bit sRGB with straight alpha (what a PNG pixel, egui's
/// `Color32::from_rgba_unmultiplied` and a rerun colour hold).
pub fn to_u8(c: Rgba) -> [u8; 4] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flights_of_one_law_share_its_hue_and_differ() {
        for law in [1, 3] {
            assert_eq!(flight_color(FlightId { law, vehicle: 0 }), LAW_HUES[law]);
            let shades: Vec<Rgba> = (0..6)
                .map(|vehicle| flight_color(FlightId { law, vehicle }))
                .collect();
            for (i, a) in shades.iter().enumerate() {
                for b in &shades[i + 1..] {
                    assert_ne!(to_u8(*a), to_u8(*b), "law {law}: {shades:?}");
                }
            }
        }
        assert_eq!(law_color(7), LAW_HUES[1], "hues repeat after the last");
    }

    #[test]
    fn rounding_to_8_bit() {
        assert_eq!(to_u8([0.0, 0.5, 1.0, 2.0]), [0, 128, 255, 255]);
    }
}
