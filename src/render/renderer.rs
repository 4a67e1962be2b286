//! The long-lived GPU side: pipelines, the uniform, and the instance
//! (storage) and vertex buffers, which grow by capacity (to the next power
//! of two, never shrinking), so a frame only writes data. Arrow and line
//! records are pulled by the vertex shaders from storage buffers in one
//! non-instanced draw each. The scene becomes those records here
//! ([`scene_records`]), the one place that writes GPU vertex types.

use eframe::wgpu;

use super::gpu_types::{ArrowInstance, Globals, LineInstance, MarkerVertex};
use crate::picture::colormap::{self, ColorScale};
use crate::picture::quiver::{ARROW, ArrowMode, Lod};
use crate::picture::scene::Scene;
use crate::picture::{WorldFrame, WorldView};

/// A vertex/instance buffer that grows by capacity.
struct GrowBuffer {
    buffer: wgpu::Buffer,
    capacity_bytes: u64,
    label: &'static str,
    usage: wgpu::BufferUsages,
}

impl GrowBuffer {
    fn new(
        device: &wgpu::Device,
        label: &'static str,
        usage: wgpu::BufferUsages,
        capacity_bytes: u64,
    ) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        Self {
            buffer: Self::alloc(device, label, usage, capacity_bytes),
            capacity_bytes,
            label,
            usage,
        }
    }

    fn alloc(
        device: &wgpu::Device,
        label: &'static str,
        usage: wgpu::BufferUsages,
        size: u64,
    ) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage,
            mapped_at_creation: false,
        })
    }

    /// Writes `bytes`, first growing the buffer if it is too small; true
    /// when it grew (a new buffer: bind groups must be remade).
    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) -> bool {
        let need = bytes.len() as u64;
        let grew = need > self.capacity_bytes;
        if grew {
            let cap = need.next_power_of_two().max(1024);
            self.buffer = Self::alloc(device, self.label, self.usage, cap);
            self.capacity_bytes = cap;
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
        grew
    }
}

/// The world view's renderer: build once per device and target format,
/// then [`Self::prepare`] and [`Self::paint`] each frame.
pub struct WorldRenderer {
    quiver_pipeline: wgpu::RenderPipeline,
    fill_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    marker_pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group_layout: wgpu::BindGroupLayout,
    bind_group: wgpu::BindGroup,
    arrows: GrowBuffer,
    lines: GrowBuffer,
    markers: GrowBuffer,
    arrow_count: u32,
    arrow_lod: Lod,
    line_count: u32,
    marker_count: u32,
    line_records: Vec<LineInstance>,
    marker_records: Vec<MarkerVertex>,
    srgb_target: bool,
    /// How many times a buffer had to grow (tests check it stays put).
    pub(crate) reallocations: u64,
}

/// Vertices per arrow (shaft: two triangles; head: one).
pub const ARROW_VERTICES: u32 = 9;

/// The level of detail as the uniform holds it (see [`Globals::arrow_lod`]).
fn lod_code(lod: Lod) -> u32 {
    match lod {
        Lod::Full => 0,
        Lod::Needle => 1,
        Lod::Fill => 2,
    }
}

fn f2(p: glam::DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// The scene as the shaders' records, in its drawing order: each stroke's
/// segments (`lines`), each fill's triangles (`markers`, three vertices
/// each). Both are cleared first.
pub fn scene_records(
    scene: &Scene,
    lines: &mut Vec<LineInstance>,
    markers: &mut Vec<MarkerVertex>,
) {
    lines.clear();
    markers.clear();
    for item in &scene.items {
        let (color, width_px) = (item.color, item.width_px());
        item.for_each_segment(|a, b| {
            lines.push(LineInstance {
                a: f2(a),
                b: f2(b),
                color,
                width_px,
                _pad: [0.0; 3],
            });
        });
        item.for_each_triangle(|t, color| {
            markers.extend(t.map(|v| MarkerVertex {
                anchor: f2(v.at),
                offset_px: v.offset_px,
                color,
            }));
        });
    }
}

fn storage_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn make_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    globals: &wgpu::Buffer,
    arrows: &GrowBuffer,
    lines: &GrowBuffer,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("circumnav world"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: arrows.buffer.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: lines.buffer.as_entire_binding(),
            },
        ],
    })
}

impl WorldRenderer {
    /// Pipelines for colour target `format` with `sample_count` samples
    /// (1 unless the render pass is multisampled).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, sample_count: u32) -> Self {
        let quiver_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("circumnav quiver.wgsl"),
            source: wgpu::ShaderSource::Wgsl(super::SHADERS[0].1.into()),
        });
        let scene_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("circumnav scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(super::SHADERS[1].1.into()),
        });
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("circumnav globals"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::all(),
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(
                            std::mem::size_of::<Globals>() as u64
                        ),
                    },
                    count: None,
                },
                storage_entry(1, wgpu::ShaderStages::all()),
                storage_entry(2, wgpu::ShaderStages::VERTEX),
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("circumnav world"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("circumnav globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let storage = wgpu::BufferUsages::STORAGE;
        let arrows = GrowBuffer::new(device, "circumnav arrows", storage, 64 * 64 * 24);
        let lines = GrowBuffer::new(device, "circumnav lines", storage, 4096 * 48);
        let bind_group = make_bind_group(device, &bgl, &globals, &arrows, &lines);
        let marker_attrs = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x4];
        // Every pipeline: triangle lists, alpha blending, no culling.
        let make = |label: &str,
                    module: &wgpu::ShaderModule,
                    (vs, fs): (&str, &str),
                    vertices: Option<wgpu::VertexBufferLayout<'_>>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[vertices],
                },
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState {
                    count: sample_count.max(1),
                    ..Default::default()
                },
                multiview_mask: None,
                cache: None,
            })
        };
        let quiver = &quiver_module;
        let quiver_pipeline = make("circumnav quiver", quiver, ("vs_main", "fs_main"), None);
        let fill_pipeline = make("circumnav pixel fill", quiver, ("vs_fill", "fs_fill"), None);
        let line_pipeline = make(
            "circumnav lines",
            &scene_module,
            ("vs_line", "fs_main"),
            None,
        );
        let marker_pipeline = make(
            "circumnav markers",
            &scene_module,
            ("vs_marker", "fs_main"),
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<MarkerVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &marker_attrs,
            }),
        );
        Self {
            quiver_pipeline,
            fill_pipeline,
            arrow_lod: Lod::Full,
            line_pipeline,
            marker_pipeline,
            globals,
            bind_group_layout: bgl,
            bind_group,
            arrows,
            lines,
            markers: GrowBuffer::new(
                device,
                "circumnav markers",
                wgpu::BufferUsages::VERTEX,
                4096 * 32,
            ),
            arrow_count: 0,
            line_count: 0,
            marker_count: 0,
            line_records: Vec::new(),
            marker_records: Vec::new(),
            srgb_target: format.is_srgb(),
            reallocations: 0,
        }
    }

    /// The uniform for a frame drawn into a viewport of `viewport_px`
    /// physical pixels.
    pub fn globals(frame: &WorldFrame, viewport_px: [f32; 2], srgb_target: bool) -> Globals {
        let view: &WorldView = &frame.view;
        let (arrow_length, arrow_mode, scale_ref, min_frac, color_scale, color_range) =
            match &frame.quiver {
                Some(q) => (
                    q.arrow_length(),
                    u32::from(q.style.arrows == ArrowMode::Scaled),
                    q.scale_ref.max(f32::MIN_POSITIVE),
                    q.style.min_length_fraction,
                    u32::from(q.style.color_scale == ColorScale::Log),
                    q.color_range,
                ),
                None => (0.0, 0, 1.0, 0.2, 0, [0.0, 1.0]),
            };
        let size = view.size();
        let px_per_unit = f64::from(viewport_px[0]) / size.x;
        let lod = frame
            .quiver
            .as_ref()
            .map_or(Lod::Full, |q| q.lod(px_per_unit));
        let (grid_origin, grid_cell, grid_n) = match &frame.quiver {
            Some(q) => {
                let [dx, dy] = q.grid.spacing();
                (
                    [q.grid.x[0] as f32, q.grid.y[0] as f32],
                    [dx as f32, dy as f32],
                    [q.grid.nx, q.grid.ny],
                )
            }
            None => ([0.0; 2], [1.0; 2], [0; 2]),
        };
        Globals {
            world_min: [view.x[0] as f32, view.y[0] as f32],
            world_size: [size.x as f32, size.y as f32],
            viewport_px,
            arrow_length,
            arrow_mode,
            scale_ref,
            min_length_fraction: min_frac,
            color_scale,
            arrow_lod: lod_code(lod),
            color_range,
            shaft_half_width: ARROW.shaft_half_width,
            min_half_width_px: ARROW.min_half_width_px,
            head_length: ARROW.head_length,
            head_half_width: ARROW.head_half_width,
            srgb_target: u32::from(srgb_target),
            arrow_count: frame.quiver.as_ref().map_or(0, |q| q.arrows.len() as u32),
            grid_origin,
            grid_cell,
            grid_n,
            _pad2: [0; 2],
            lut: colormap::lut(),
        }
    }

    /// Uploads one frame's data for a viewport of `viewport_px` physical
    /// pixels (buffers grow only when the frame needs more than ever
    /// before).
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        frame: &WorldFrame,
        viewport_px: [f32; 2],
    ) {
        let g = Self::globals(frame, viewport_px, self.srgb_target);
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));
        let caps = [
            self.arrows.capacity_bytes,
            self.lines.capacity_bytes,
            self.markers.capacity_bytes,
        ];
        let arrows: &[ArrowInstance] = frame.quiver.as_ref().map_or(&[], |q| &q.arrows);
        let grew_a = self
            .arrows
            .write(device, queue, bytemuck::cast_slice(arrows));
        scene_records(
            &frame.scene,
            &mut self.line_records,
            &mut self.marker_records,
        );
        let grew_l = self
            .lines
            .write(device, queue, bytemuck::cast_slice(&self.line_records));
        if grew_a || grew_l {
            self.bind_group = make_bind_group(
                device,
                &self.bind_group_layout,
                &self.globals,
                &self.arrows,
                &self.lines,
            );
        }
        self.markers
            .write(device, queue, bytemuck::cast_slice(&self.marker_records));

        let after = [
            self.arrows.capacity_bytes,
            self.lines.capacity_bytes,
            self.markers.capacity_bytes,
        ];
        self.reallocations += caps.iter().zip(&after).filter(|(a, b)| a != b).count() as u64;
        self.arrow_count = arrows.len() as u32;
        self.arrow_lod = frame.quiver.as_ref().map_or(Lod::Full, |q| {
            q.lod(f64::from(viewport_px[0]) / frame.view.size().x)
        });
        self.line_count = self.line_records.len() as u32;
        self.marker_count = self.marker_records.len() as u32;
    }

    /// Draws the last prepared frame: arrows, then lines, then markers. The
    /// pass's viewport must be the paint rectangle.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.bind_group, &[]);
        if self.arrow_count > 0 {
            match self.arrow_lod {
                Lod::Full => {
                    pass.set_pipeline(&self.quiver_pipeline);
                    pass.draw(0..ARROW_VERTICES * self.arrow_count, 0..1);
                }
                Lod::Needle => {
                    pass.set_pipeline(&self.quiver_pipeline);
                    pass.draw(0..3 * self.arrow_count, 0..1);
                }
                Lod::Fill => {
                    pass.set_pipeline(&self.fill_pipeline);
                    pass.draw(0..6, 0..1);
                }
            }
        }
        if self.line_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.draw(0..6 * self.line_count, 0..1);
        }
        if self.marker_count > 0 {
            pass.set_pipeline(&self.marker_pipeline);
            pass.set_vertex_buffer(0, self.markers.buffer.slice(..));
            pass.draw(0..self.marker_count, 0..1);
        }
    }

    /// How many arrows the last prepared frame draws (one instance each).
    pub fn arrow_count(&self) -> u32 {
        self.arrow_count
    }

    /// The last prepared frame's arrow level of detail (see
    /// [`super::quiver::lod_for_length`]).
    pub fn arrow_lod(&self) -> Lod {
        self.arrow_lod
    }

    /// How many times a buffer has grown since creation.
    pub fn buffer_growths(&self) -> u64 {
        self.reallocations
    }
}
