//! `--exit-after S [--screenshot FILE]`: stop the flight at `t = S`, save a
//! PNG of the window, close the app.

use std::time::Instant;

use eframe::egui;

use super::app::App;

impl App {
    /// With --exit-after S: the step the flight stops at, `round(S/dt)`,
    /// or the end of the duration if that comes first.
    pub fn exit_step(&self) -> Option<u64> {
        let after = self.exit_after_s?;
        let k = (after / self.scenario.dt_s).round();
        // `after` is checked finite and ≥ 0 on the command line.
        let k = if k.is_finite() && k >= 0.0 {
            k as u64
        } else {
            0
        };
        Some(k.min(self.flying.world.total_steps()))
    }

    pub(super) fn exit_and_screenshot(&mut self, ctx: &egui::Context) {
        let Some(stop) = self.exit_step() else {
            return;
        };
        if self.closing {
            return;
        }
        if self.flying.world.step_index() < stop {
            return;
        }
        // The overlays switched on are part of the picture: wait for the
        // basin's finest level.
        if self.settings.view.basin.on
            && !matches!(
                self.basin.status(),
                super::basin_overlay::BasinStatus::Done { .. }
                    | super::basin_overlay::BasinStatus::Failed(_)
            )
        {
            return;
        }
        if self.settings.view.singular && self.singular.shown().is_none() {
            return;
        }
        // Once, when the picture is about to be taken (or the app closes).
        if self.settings.view.basin.on && self.screenshot_requested.is_none() {
            let landed: Vec<String> = self
                .basin
                .landed()
                .iter()
                .map(|(n, t)| format!("{n}² at {t:.3} s"))
                .collect();
            println!("basin overlay: levels landed {}", landed.join(", "));
        }
        let Some(path) = self.screenshot_path.clone() else {
            self.closing = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        };
        let Some(requested) = self.screenshot_requested else {
            self.screenshot_requested = Some(Instant::now());
            let slot = self.screenshot.clone();
            let ctx2 = ctx.clone();
            ctx.request_screenshot(move |image| {
                if let Ok(mut s) = slot.lock() {
                    *s = Some(image);
                }
                ctx2.request_repaint();
            });
            return;
        };
        let image = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = image {
            if let Err(e) = save_png(&path, &image) {
                eprintln!("error: cannot write the screenshot {}: {e}", path.display());
            }
            self.closing = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else if requested.elapsed().as_secs_f64() > 20.0 {
            eprintln!("error: no screenshot arrived within 20 s; closing without one");
            self.closing = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

/// Writes an egui screenshot as PNG, atomically (a temporary file moved
/// into place: never a half-written picture at `path`).
pub fn save_png(path: &std::path::Path, image: &egui::ColorImage) -> Result<(), String> {
    let [w, h] = image.size;
    let mut bytes = Vec::with_capacity(w * h * 4);
    for p in &image.pixels {
        bytes.extend_from_slice(&p.to_srgba_unmultiplied());
    }
    let buf = image::RgbaImage::from_raw(w as u32, h as u32, bytes)
        .ok_or_else(|| "screenshot buffer has the wrong size".to_owned())?;
    crate::picture::png::save_png(&buf, path).map_err(|e| e.to_string())
}
