//! The eframe integration: [`install`] puts a [`WorldRenderer`] into
//! egui-wgpu's callback resources once; a [`WorldCallback`] per frame
//! uploads its [`WorldFrame`] in `prepare` and draws it in `paint`.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};

use super::WorldRenderer;
use crate::picture::WorldFrame;

/// Builds the renderer for `render_state`'s device and target format
/// (single-sampled, eframe's default) and stores it in the egui renderer's
/// callback resources. Call once, from the app's constructor
/// (`cc.wgpu_render_state`). Calling it again replaces the renderer.
///
/// Returns false, installing nothing, where the device cannot run it (see
/// [`supports`]); every [`WorldCallback`] then draws nothing.
pub fn install(render_state: &egui_wgpu::RenderState) -> bool {
    install_with_samples(render_state, 1)
}

/// Whether the device can run the renderer: its vertex shaders read storage
/// buffers, which a WebGL2-level device (eframe's limits on the GL backend)
/// lacks. Vulkan, Metal, DX12 and lavapipe have them.
pub fn supports(adapter: &wgpu::Adapter, device: &wgpu::Device) -> bool {
    let caps = adapter.get_downlevel_capabilities();
    caps.flags.contains(wgpu::DownlevelFlags::VERTEX_STORAGE)
        && device.limits().max_storage_buffers_per_shader_stage >= 2
}

/// [`install`] for a multisampled egui pass (eframe's
/// `NativeOptions::multisampling`; pass the same count).
pub fn install_with_samples(render_state: &egui_wgpu::RenderState, sample_count: u32) -> bool {
    if !supports(&render_state.adapter, &render_state.device) {
        return false;
    }
    let renderer = WorldRenderer::new(
        &render_state.device,
        render_state.target_format,
        sample_count,
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
    true
}

/// One frame of the world view as an egui-wgpu paint callback. `rect` (egui
/// points) must be the rectangle the callback is added for; the frame's
/// [`super::WorldView`] fills it.
#[derive(Clone)]
pub struct WorldCallback {
    rect: egui::Rect,
    frame: Arc<WorldFrame>,
}

impl WorldCallback {
    /// A callback drawing `frame` into `rect`.
    pub fn new(rect: egui::Rect, frame: impl Into<Arc<WorldFrame>>) -> Self {
        Self {
            rect,
            frame: frame.into(),
        }
    }

    /// The paint callback to add to a painter:
    /// `ui.painter().add(cb.into_paint_callback())`.
    pub fn into_paint_callback(self) -> egui::PaintCallback {
        let rect = self.rect;
        egui_wgpu::Callback::new_paint_callback(rect, self)
    }

    /// As an `egui::Shape`, for `painter.add`.
    pub fn into_shape(self) -> egui::Shape {
        egui::Shape::Callback(self.into_paint_callback())
    }
}

impl egui_wgpu::CallbackTrait for WorldCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<WorldRenderer>() {
            let ppp = screen.pixels_per_point;
            let viewport = [
                (self.rect.width() * ppp).round().max(1.0),
                (self.rect.height() * ppp).round().max(1.0),
            ];
            r.prepare(device, queue, &self.frame, viewport);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<WorldRenderer>() {
            r.paint(pass);
        }
    }
}
