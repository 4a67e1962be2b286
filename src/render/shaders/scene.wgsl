// The scene: line segments as quads with pixel widths (square caps, so
// polylines join without gaps), one record per segment pulled from a storage
// buffer by `vertex_index / 6`, and filled marker triangles whose
// vertices are a world anchor plus a pixel offset. Colours are sRGB with
// straight alpha.

struct Globals {
    world_min: vec2<f32>,
    world_size: vec2<f32>,
    viewport_px: vec2<f32>,
    arrow_length: f32,
    arrow_mode: u32,
    scale_ref: f32,
    min_length_fraction: f32,
    color_scale: u32,
    arrow_lod: u32,
    color_range: vec2<f32>,
    shaft_half_width: f32,
    min_half_width_px: f32,
    head_length: f32,
    head_half_width: f32,
    srgb_target: u32,
    arrow_count: u32,
    grid_origin: vec2<f32>,
    grid_cell: vec2<f32>,
    grid_n: vec2<u32>,
    _pad2: vec2<u32>,
    lut: array<vec4<f32>, 33>,
};

@group(0) @binding(0) var<uniform> g: Globals;

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

fn world_to_px(p: vec2<f32>) -> vec2<f32> {
    return (p - g.world_min) / g.world_size * g.viewport_px;
}

fn px_to_clip(px: vec2<f32>) -> vec4<f32> {
    let n = px / g.viewport_px * 2.0 - vec2<f32>(1.0, 1.0);
    return vec4<f32>(n, 0.0, 1.0);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

fn output_color(c: vec4<f32>) -> vec4<f32> {
    if (g.srgb_target != 0u) {
        return vec4<f32>(srgb_to_linear(c.rgb), c.a);
    }
    return c;
}

struct LineInstance {
    a: vec2<f32>,
    b: vec2<f32>,
    color: vec4<f32>,
    width_px: f32,
    _pad0: f32,
    _pad1: f32,
    _pad2: f32,
};

@group(0) @binding(2) var<storage, read> lines: array<LineInstance>;

@vertex
fn vs_line(@builtin(vertex_index) vid: u32) -> VsOut {
    var out: VsOut;
    let l = lines[vid / 6u];
    let vi = vid % 6u;
    let pa = world_to_px(l.a);
    let pb = world_to_px(l.b);
    let d = pb - pa;
    let len = length(d);
    var dir = vec2<f32>(1.0, 0.0);
    if (len > 0.0) {
        dir = d / len;
    }
    let nrm = vec2<f32>(-dir.y, dir.x);
    let h = 0.5 * l.width_px;
    // Corners: 0 (a,-) 1 (b,-) 2 (b,+) / 0 (a,-) 2 (b,+) 3 (a,+), each end
    // pushed out by half the width.
    var along: f32;
    var across: f32;
    switch vi {
        case 0u, 3u: { along = -h; across = -h; }
        case 1u: { along = len + h; across = -h; }
        case 2u, 4u: { along = len + h; across = h; }
        default: { along = -h; across = h; }
    }
    let px = pa + dir * along + nrm * across;
    out.clip = px_to_clip(px);
    out.color = l.color;
    return out;
}

struct MarkerIn {
    @location(0) anchor: vec2<f32>,
    @location(1) offset_px: vec2<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_marker(m: MarkerIn) -> VsOut {
    var out: VsOut;
    out.clip = px_to_clip(world_to_px(m.anchor) + m.offset_px);
    out.color = m.color;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return output_color(in.color);
}
