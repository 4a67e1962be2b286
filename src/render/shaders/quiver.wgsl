// The quiver: one instance per grid point; the arrow's nine vertices (a
// two-triangle shaft and a triangle head) are made here from the vertex
// index. Colour: viridis at the magnitude's position on a linear or log
// scale, interpolated exactly as `colormap::viridis` does on the CPU.

struct Globals {
    world_min: vec2<f32>,
    world_size: vec2<f32>,
    viewport_px: vec2<f32>,
    arrow_length: f32,
    arrow_mode: u32,
    scale_ref: f32,
    min_length_fraction: f32,
    color_scale: u32,
    _pad0: u32,
    color_range: vec2<f32>,
    shaft_half_width: f32,
    min_half_width_px: f32,
    head_length: f32,
    head_half_width: f32,
    srgb_target: u32,
    _pad1: u32,
    lut: array<vec4<f32>, 33>,
};

@group(0) @binding(0) var<uniform> g: Globals;

struct ArrowIn {
    @location(0) position: vec2<f32>,
    @location(1) vector: vec2<f32>,
    @location(2) magnitude: f32,
};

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

fn color_t(m: f32) -> f32 {
    let lo = g.color_range.x;
    let hi = g.color_range.y;
    var t: f32;
    if (g.color_scale == 1u) {
        let mm = max(m, lo);
        t = (log2(mm) - log2(lo)) / (log2(hi) - log2(lo));
    } else {
        t = (m - lo) / (hi - lo);
    }
    return clamp(t, 0.0, 1.0);
}

fn viridis(t: f32) -> vec3<f32> {
    let x = t * 32.0;
    let i = min(u32(floor(x)), 31u);
    let f = x - f32(i);
    return mix(g.lut[i].rgb, g.lut[i + 1u].rgb, f);
}

// Arrow outline in its own frame, in pixels: x along the arrow (0 at the
// tail, `len` at the tip), y across.
@vertex
fn vs_main(@builtin(vertex_index) vi: u32, a: ArrowIn) -> VsOut {
    var out: VsOut;
    let tail = world_to_px(a.position);
    let v_px = a.vector / g.world_size * g.viewport_px;
    let len_v = length(v_px);
    if (a.magnitude <= 0.0 || len_v <= 0.0) {
        // No direction: no arrow (a degenerate triangle off screen).
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        out.color = vec4<f32>(0.0);
        return out;
    }
    let dir = v_px / len_v;
    let nrm = vec2<f32>(-dir.y, dir.x);
    var frac = 1.0;
    if (g.arrow_mode == 1u) {
        frac = clamp(a.magnitude / g.scale_ref, g.min_length_fraction, 1.0);
    }
    let px_per_world = g.viewport_px.x / g.world_size.x;
    let len = g.arrow_length * px_per_world * frac;
    let shaft_w = max(g.shaft_half_width * len, g.min_half_width_px);
    let head_w = max(g.head_half_width * len, 2.0 * shaft_w);
    let head_l = g.head_length * len;
    let shaft_l = len - head_l;
    // Shaft: (0,-w) (L,-w) (L,w) / (0,-w) (L,w) (0,w); head: (L,-hw) (len,0) (L,hw).
    var local: vec2<f32>;
    switch vi {
        case 0u: { local = vec2<f32>(0.0, -shaft_w); }
        case 1u: { local = vec2<f32>(shaft_l, -shaft_w); }
        case 2u: { local = vec2<f32>(shaft_l, shaft_w); }
        case 3u: { local = vec2<f32>(0.0, -shaft_w); }
        case 4u: { local = vec2<f32>(shaft_l, shaft_w); }
        case 5u: { local = vec2<f32>(0.0, shaft_w); }
        case 6u: { local = vec2<f32>(shaft_l, -head_w); }
        case 7u: { local = vec2<f32>(len, 0.0); }
        default: { local = vec2<f32>(shaft_l, head_w); }
    }
    // The arrow's middle stands on the grid point (matplotlib's
    // `pivot='middle'`), so it stays inside its cell.
    let px = tail + dir * (local.x - 0.5 * len) + nrm * local.y;
    out.clip = px_to_clip(px);
    out.color = vec4<f32>(viridis(color_t(a.magnitude)), 1.0);
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return output_color(in.color);
}
