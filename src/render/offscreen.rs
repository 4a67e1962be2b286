//! Offscreen rendering and PNG export: a [`Figure`] (the world frame plus
//! title, axes and legends) drawn through egui-wgpu into a texture, with the
//! same [`super::WorldCallback`] the app uses (or egui's painter, as the
//! app's fallback draws it), and read back as RGBA8.

use std::sync::Arc;

use eframe::egui::{self, Rect, pos2, vec2};
use eframe::egui_wgpu::{self, wgpu};

use super::overlay::{self, AxesStyle};
use super::{RenderError, WorldCallback, WorldRenderer, painter};
use crate::picture::Figure;

/// The offscreen colour format: 8-bit RGBA holding sRGB-encoded values, as
/// a PNG does (no conversion on the way out).
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// A wgpu device for offscreen work.
#[derive(Clone)]
pub struct Gpu {
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// A software (CPU) adapter: Mesa's lavapipe through Vulkan (what the
    /// tests and CI use; `WGPU_BACKEND` may choose another backend).
    pub fn fallback() -> Result<Self, RenderError> {
        Self::open(true)
    }

    /// The best adapter there is (a real GPU where one exists), else a
    /// software one.
    pub fn any() -> Result<Self, RenderError> {
        Self::open(false).or_else(|_| Self::open(true))
    }

    fn open(force_fallback_adapter: bool) -> Result<Self, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN;
        let desc = desc.with_env();
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let limits = wgpu::Limits::default().using_resolution(adapter.limits());
        let features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("circumnav offscreen"),
            required_features: features,
            required_limits: limits,
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        if !super::callback::supports(&adapter, &device) {
            return Err(RenderError::Device(format!(
                "{} cannot run the renderer (no storage buffers in vertex shaders); use \
                 Vulkan, e.g. Mesa's lavapipe",
                adapter.get_info().name
            )));
        }
        Ok(Self {
            adapter,
            device,
            queue,
        })
    }

    /// The largest texture side the device allows.
    pub fn max_texture_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// The adapter's name and backend, for reports.
    pub fn describe(&self) -> String {
        let i = self.adapter.get_info();
        format!("{} ({:?}, {:?})", i.name, i.backend, i.device_type)
    }
}

/// How the world view of a figure is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Draw {
    /// By the GPU renderer (what the app and `circumnav field` use).
    #[default]
    Gpu,
    /// By egui's painter (the app's fallback without the GPU renderer).
    Painter,
}

/// The plot's rectangle in an image of `size` ([`Figure::plot_area`]).
pub fn plot_rect(size: [u32; 2], decorated: bool, with_legend: bool) -> Rect {
    let [l, t, r, b] = Figure::plot_area(size, decorated, with_legend);
    Rect::from_min_max(pos2(l, t), pos2(r, b))
}

/// Draws everything but the world view's GPU part with `painter`, adding
/// the world view (a GPU callback, or the painter's mesh) in between.
fn paint(figure: &Figure, painter: &egui::Painter, size: [u32; 2], draw: Draw) {
    let plot = plot_rect(size, figure.decorated, figure.legend.is_some());
    // The background is the render pass's clear colour: an egui rectangle
    // over the whole image cost lavapipe ~100 ms a frame.
    let frame = &figure.frame;
    let view = &frame.view;
    match draw {
        Draw::Gpu => {
            painter.add(WorldCallback::new(plot, Arc::clone(frame)).into_shape());
        }
        Draw::Painter => painter::paint_frame(&painter.with_clip_rect(plot), plot, frame),
    }
    if !figure.decorated {
        return;
    }
    overlay::labels(painter, plot, view, &frame.scene.labels);
    overlay::line_legend(painter, plot.min + vec2(8.0, 8.0), &frame.scene.legend);
    let style = AxesStyle {
        labels: figure.axis_labels.clone(),
        ..AxesStyle::default()
    };
    overlay::axes(painter, plot, view, &style);
    if !figure.title.is_empty() {
        overlay::title(painter, plot, &figure.title);
    }
    if let Some(legend) = &figure.legend {
        let bar = Rect::from_min_max(
            pos2(plot.right() + 18.0, plot.top() + 20.0),
            pos2(plot.right() + 36.0, plot.bottom() - 20.0),
        );
        overlay::color_legend(painter, bar, legend);
    }
}

/// Renders figures of one size offscreen; keeps its textures, buffers and
/// pipelines between frames.
pub struct OffscreenRenderer {
    gpu: Gpu,
    size: [u32; 2],
    ctx: egui::Context,
    egui: egui_wgpu::Renderer,
    target: wgpu::Texture,
    msaa: Option<wgpu::Texture>,
    readback: wgpu::Buffer,
    padded_row: u32,
}

/// Multisampling used offscreen (smooth arrow edges; arrow interiors keep
/// their exact colour).
pub const MSAA_SAMPLES: u32 = 4;

impl OffscreenRenderer {
    /// A renderer for `width × height` images (each side 1 to the adapter's
    /// `max_texture_dimension_2d`).
    pub fn new(gpu: Gpu, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_samples(gpu, width, height, MSAA_SAMPLES)
    }

    /// [`Self::new`] with `samples` samples per pixel (1: no multisampling;
    /// 4: [`MSAA_SAMPLES`]).
    pub fn with_samples(
        gpu: Gpu,
        width: u32,
        height: u32,
        samples: u32,
    ) -> Result<Self, RenderError> {
        let samples = if samples > 1 { samples } else { 1 };
        let max = gpu.max_texture_side();
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        let device = &gpu.device;
        let extent = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let target = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("circumnav offscreen target"),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let msaa = (samples > 1).then(|| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("circumnav offscreen msaa"),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
        });
        let padded_row = (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("circumnav readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut egui = egui_wgpu::Renderer::new(
            device,
            FORMAT,
            egui_wgpu::RendererOptions {
                msaa_samples: samples,
                dithering: false,
                predictable_texture_filtering: true,
                depth_stencil_format: None,
            },
        );
        egui.callback_resources
            .insert(WorldRenderer::new(device, FORMAT, samples));
        Ok(Self {
            gpu,
            size: [width, height],
            ctx: egui::Context::default(),
            egui,
            target,
            msaa,
            readback,
            padded_row,
        })
    }

    /// The image size.
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// The device.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// The world renderer inside (for tests: arrow count, buffer growth).
    pub fn world_renderer(&self) -> Option<&WorldRenderer> {
        self.egui.callback_resources.get::<WorldRenderer>()
    }

    /// Renders `figure` and reads it back: `width × height × 4` bytes, RGBA,
    /// sRGB-encoded, rows from the top.
    pub fn render(&mut self, figure: &Figure) -> Result<image::RgbaImage, RenderError> {
        self.render_by(figure, Draw::Gpu)
    }

    /// [`Self::render`], the world view drawn as `draw` says.
    pub fn render_by(
        &mut self,
        figure: &Figure,
        draw: Draw,
    ) -> Result<image::RgbaImage, RenderError> {
        let [w, h] = self.size;
        let raw = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(
                pos2(0.0, 0.0),
                vec2(w as f32, h as f32),
            )),
            max_texture_side: Some(self.gpu.max_texture_side() as usize),
            ..Default::default()
        };
        let size = self.size;
        let full = self.ctx.run_pass(raw, |ctx| {
            let painter = ctx.layer_painter(egui::LayerId::background());
            paint(figure, &painter, size, draw);
        });
        let ppp = 1.0;
        let prims = self.ctx.tessellate(full.shapes, ppp);
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        for (id, deltas) in &full.textures_delta.set {
            for delta in deltas {
                self.egui.update_texture(device, queue, *id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [w, h],
            pixels_per_point: ppp,
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("circumnav offscreen"),
        });
        let mut buffers = self
            .egui
            .update_buffers(device, queue, &mut encoder, &prims, &screen);
        let target_view = self.target.create_view(&Default::default());
        let msaa_view = self
            .msaa
            .as_ref()
            .map(|t| t.create_view(&Default::default()));
        let bg = figure.background;
        {
            let (view, resolve) = match &msaa_view {
                Some(m) => (m, Some(&target_view)),
                None => (&target_view, None),
            };
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("circumnav offscreen"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: resolve,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color {
                                r: f64::from(bg[0]),
                                g: f64::from(bg[1]),
                                b: f64::from(bg[2]),
                                a: f64::from(bg[3]),
                            }),
                            // Only the resolved picture is read: the samples
                            // need not be kept.
                            store: if resolve.is_some() {
                                wgpu::StoreOp::Discard
                            } else {
                                wgpu::StoreOp::Store
                            },
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.egui.render(&mut pass, &prims, &screen);
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.target,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(h),
                },
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        buffers.push(encoder.finish());
        queue.submit(buffers);
        for id in &full.textures_delta.free {
            self.egui.free_texture(id);
        }
        let pixels = self.read_back()?;
        image::RgbaImage::from_raw(w, h, pixels)
            .ok_or_else(|| RenderError::Readback("image size mismatch".to_owned()))
    }

    fn read_back(&self) -> Result<Vec<u8>, RenderError> {
        let [w, h] = self.size;
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let mut out = Vec::with_capacity((w * h * 4) as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for row in data.chunks(self.padded_row as usize).take(h as usize) {
                out.extend_from_slice(&row[..(w * 4) as usize]);
            }
        }
        self.readback.unmap();
        Ok(out)
    }
}
