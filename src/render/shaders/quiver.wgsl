// The quiver: one instance record per grid point, pulled from a storage
// buffer by the vertex index; each arrow's vertices (nine: a two-triangle
// shaft and a triangle head; fewer at a coarser level of detail) are made
// here from the vertex index. Colour: viridis at the magnitude's position on a linear or log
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

struct ArrowInstance {
    position: vec2<f32>,
    vector: vec2<f32>,
    magnitude: f32,
    _pad: f32,
};

@group(0) @binding(1) var<storage, read> arrows: array<ArrowInstance>;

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

struct Arrow {
    ok: bool,
    mid: vec2<f32>,
    dir: vec2<f32>,
    len: f32,
    color: vec4<f32>,
};

// The arrow's middle (pixels), unit direction (pixels, y up), drawn length
// and colour; `ok` is false where the vector has no direction.
fn arrow(a: ArrowInstance) -> Arrow {
    var r: Arrow;
    let v_px = a.vector / g.world_size * g.viewport_px;
    let len_v = length(v_px);
    r.ok = a.magnitude > 0.0 && len_v > 0.0;
    // The arrow's middle stands on the grid point (matplotlib's
    // `pivot='middle'`), so it stays inside its cell.
    r.mid = world_to_px(a.position);
    r.dir = v_px / max(len_v, 1e-30);
    var frac = 1.0;
    if (g.arrow_mode == 1u) {
        frac = clamp(a.magnitude / g.scale_ref, g.min_length_fraction, 1.0);
    }
    let px_per_world = g.viewport_px.x / g.world_size.x;
    r.len = g.arrow_length * px_per_world * frac;
    r.color = vec4<f32>(viridis(color_t(a.magnitude)), 1.0);
    return r;
}

fn hidden() -> VsOut {
    var out: VsOut;
    out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
    out.color = vec4<f32>(0.0);
    return out;
}

// Full arrows (lod 0: nine vertices each) or needles (lod 1: one triangle
// from a wide tail to the tip, for arrows a few pixels long). The outline is
// made in the arrow's own frame, in pixels: x along the arrow (0 at the
// tail, `len` at the tip), y across.
@vertex
fn vs_main(@builtin(vertex_index) vid: u32) -> VsOut {
    let per = select(9u, 3u, g.arrow_lod == 1u);
    let r = arrow(arrows[vid / per]);
    let vi = vid % per;
    if (!r.ok) {
        return hidden();
    }
    let len = r.len;
    let nrm = vec2<f32>(-r.dir.y, r.dir.x);
    let shaft_w = max(g.shaft_half_width * len, g.min_half_width_px);
    let head_w = max(g.head_half_width * len, 2.0 * shaft_w);
    let head_l = g.head_length * len;
    let shaft_l = len - head_l;
    var local: vec2<f32>;
    if (per == 3u) {
        switch vi {
            case 0u: { local = vec2<f32>(0.0, -head_w); }
            case 1u: { local = vec2<f32>(len, 0.0); }
            default: { local = vec2<f32>(0.0, head_w); }
        }
    } else {
        // Shaft: (0,-w) (L,-w) (L,w) / (0,-w) (L,w) (0,w); head: (L,-hw) (len,0) (L,hw).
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
    }
    let px = r.mid + r.dir * (local.x - 0.5 * len) + nrm * local.y;
    var out: VsOut;
    out.clip = px_to_clip(px);
    out.color = r.color;
    return out;
}

// lod 2: arrows under 3 pixels long, too short for a head to show. One
// quad over the viewport; each pixel shows the colour of the arrow whose
// grid cell holds the pixel's centre (the arrows are a regular grid, row by
// row from the bottom). The cost is per pixel, not per arrow: llvmpipe pays
// per primitive, and a 1024² grid in 800 pixels has more arrows than pixels.
struct FillOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) px: vec2<f32>,
};

@vertex
fn vs_fill(@builtin(vertex_index) vi: u32) -> FillOut {
    var c: vec2<f32>;
    switch vi {
        case 0u, 3u: { c = vec2<f32>(-1.0, -1.0); }
        case 1u: { c = vec2<f32>(1.0, -1.0); }
        case 2u, 4u: { c = vec2<f32>(1.0, 1.0); }
        default: { c = vec2<f32>(-1.0, 1.0); }
    }
    var out: FillOut;
    out.clip = vec4<f32>(c, 0.0, 1.0);
    out.px = (c * 0.5 + vec2<f32>(0.5, 0.5)) * g.viewport_px;
    return out;
}

@fragment
fn fs_fill(in: FillOut) -> @location(0) vec4<f32> {
    let w = g.world_min + in.px / g.viewport_px * g.world_size;
    let c = floor((w - g.grid_origin) / g.grid_cell);
    if (c.x < 0.0 || c.y < 0.0 || c.x >= f32(g.grid_n.x) || c.y >= f32(g.grid_n.y)) {
        discard;
    }
    let k = u32(c.y) * g.grid_n.x + u32(c.x);
    if (k >= g.arrow_count) {
        discard;
    }
    let a = arrows[k];
    if (!(a.magnitude > 0.0)) {
        discard;
    }
    return output_color(arrow(a).color);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return output_color(in.color);
}
