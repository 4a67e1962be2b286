//! The long-lived GPU side: pipelines, the uniform, and instance/vertex
//! buffers that grow by capacity (doubling, never shrinking), so a frame
//! only writes data.

use eframe::wgpu;

use super::colormap::{self, ColorScale};
use super::gpu_types::{ArrowInstance, Globals, LineInstance, MarkerVertex};
use super::quiver::ArrowMode;
use super::{WorldFrame, WorldView};

/// A vertex/instance buffer that grows by capacity.
struct GrowBuffer {
    buffer: wgpu::Buffer,
    capacity_bytes: u64,
    label: &'static str,
}

impl GrowBuffer {
    fn new(device: &wgpu::Device, label: &'static str, capacity_bytes: u64) -> Self {
        Self {
            buffer: Self::alloc(device, label, capacity_bytes),
            capacity_bytes,
            label,
        }
    }

    fn alloc(device: &wgpu::Device, label: &'static str, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Writes `bytes`, first growing the buffer if it is too small.
    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let need = bytes.len() as u64;
        if need > self.capacity_bytes {
            let cap = need.next_power_of_two().max(1024);
            self.buffer = Self::alloc(device, self.label, cap);
            self.capacity_bytes = cap;
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// The world view's renderer: build once per device and target format,
/// then [`Self::prepare`] and [`Self::paint`] each frame.
pub struct WorldRenderer {
    quiver_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    marker_pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    arrows: GrowBuffer,
    lines: GrowBuffer,
    markers: GrowBuffer,
    arrow_count: u32,
    line_count: u32,
    marker_count: u32,
    srgb_target: bool,
    /// How many times a buffer had to grow (tests check it stays put).
    pub(crate) reallocations: u64,
}

/// Vertices per arrow (shaft: two triangles; head: one).
pub const ARROW_VERTICES: u32 = 9;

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
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<Globals>() as u64),
                },
                count: None,
            }],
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
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("circumnav globals"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let arrow_attrs = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32];
        let line_attrs = wgpu::vertex_attr_array![
            0 => Float32x2, 1 => Float32x2, 2 => Float32x4, 3 => Float32
        ];
        let marker_attrs = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x4];
        let make = |label: &str,
                    module: &wgpu::ShaderModule,
                    vs: &str,
                    layout_v: wgpu::VertexBufferLayout<'_>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[Some(layout_v)],
                },
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: None,
                multisample: wgpu::MultisampleState {
                    count: sample_count.max(1),
                    ..Default::default()
                },
                multiview_mask: None,
                cache: None,
            })
        };
        let quiver_pipeline = make(
            "circumnav quiver",
            &quiver_module,
            "vs_main",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<ArrowInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &arrow_attrs,
            },
        );
        let line_pipeline = make(
            "circumnav lines",
            &scene_module,
            "vs_line",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<LineInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &line_attrs,
            },
        );
        let marker_pipeline = make(
            "circumnav markers",
            &scene_module,
            "vs_marker",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<MarkerVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &marker_attrs,
            },
        );
        Self {
            quiver_pipeline,
            line_pipeline,
            marker_pipeline,
            globals,
            bind_group,
            arrows: GrowBuffer::new(device, "circumnav arrows", 64 * 64 * 24),
            lines: GrowBuffer::new(device, "circumnav lines", 4096 * 48),
            markers: GrowBuffer::new(device, "circumnav markers", 4096 * 32),
            arrow_count: 0,
            line_count: 0,
            marker_count: 0,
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
        Globals {
            world_min: [view.x[0] as f32, view.y[0] as f32],
            world_size: [size.x as f32, size.y as f32],
            viewport_px,
            arrow_length,
            arrow_mode,
            scale_ref,
            min_length_fraction: min_frac,
            color_scale,
            _pad0: 0,
            color_range,
            shaft_half_width: 0.06,
            min_half_width_px: 0.5,
            head_length: 0.35,
            head_half_width: 0.18,
            srgb_target: u32::from(srgb_target),
            _pad1: 0,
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
        self.arrows
            .write(device, queue, bytemuck::cast_slice(arrows));
        self.lines
            .write(device, queue, bytemuck::cast_slice(&frame.scene.lines));
        self.markers
            .write(device, queue, bytemuck::cast_slice(&frame.scene.markers));
        let after = [
            self.arrows.capacity_bytes,
            self.lines.capacity_bytes,
            self.markers.capacity_bytes,
        ];
        self.reallocations += caps.iter().zip(&after).filter(|(a, b)| a != b).count() as u64;
        self.arrow_count = arrows.len() as u32;
        self.line_count = frame.scene.lines.len() as u32;
        self.marker_count = frame.scene.markers.len() as u32;
    }

    /// Draws the last prepared frame: arrows, then lines, then markers. The
    /// pass's viewport must be the paint rectangle.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.bind_group, &[]);
        if self.arrow_count > 0 {
            pass.set_pipeline(&self.quiver_pipeline);
            pass.set_vertex_buffer(0, self.arrows.buffer.slice(..));
            pass.draw(0..ARROW_VERTICES, 0..self.arrow_count);
        }
        if self.line_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(0..6, 0..self.line_count);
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

    /// How many times a buffer has grown since creation.
    pub fn buffer_growths(&self) -> u64 {
        self.reallocations
    }
}
