//! Render plus readback of an 800×800 figure (quiver, axes, colour legend;
//! no PNG encoding) with 64², 256² and 1024² arrows, on the fallback
//! (software) adapter — lavapipe here. The arrows are computed once; each
//! frame uploads them, draws and reads the picture back, as
//! the project's matplotlib baseline, `bench/baselines/mpl_quiver_bench.py N`
//! (run it with the venv of `scripts/test.sh`), has matplotlib draw the same
//! grids of the same field into its own pixel buffer.
//!
//! `CIRCUMNAV_BENCH_GPU=any` uses the best adapter instead (a real GPU where
//! there is one).

use circumnav::field::bulk::BulkSpec;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use circumnav::picture::{
    ArrowMode, ColorLegend, ColorScale, Figure, Quiver, QuiverGrid, QuiverStyle, Scene, WorldFrame,
    WorldView,
};
use circumnav::render::offscreen::{Gpu, MSAA_SAMPLES, OffscreenRenderer};
use criterion::{Criterion, criterion_group, criterion_main};

fn figure(n: u32) -> Figure {
    // The baseline's field: the normalized GVF (convergence + circulation)
    // of a circle of radius 20 on [−50, 50]², coloured by magnitude.
    let config = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(20.0),
            plane_offset: 0.0,
            ..GuidanceParams::default()
        },
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    };
    let view = WorldView::from_extent(-50.0, 50.0, -50.0, 50.0);
    let spec = BulkSpec {
        config: &config,
        target: TargetState::default(),
        law: LawKind::GvfSum.law(),
        part: Part::Law,
    };
    let style = QuiverStyle {
        arrows: ArrowMode::Unit,
        color_scale: ColorScale::Linear,
        ..QuiverStyle::default()
    };
    let quiver = match Quiver::compute(&spec, &QuiverGrid::covering(&view, n), &style) {
        Ok(q) => q,
        Err(e) => panic!("quiver: {e}"),
    };
    let legend = ColorLegend::of(&quiver);
    let mut scene = Scene::default();
    scene.standoff(glam::DVec2::ZERO, 20.0);
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: Some(quiver),
            scene,
        },
        format!("quiver {n}x{n}"),
    );
    fig.legend = Some(legend);
    fig
}

fn bench(c: &mut Criterion) {
    let gpu = match std::env::var("CIRCUMNAV_BENCH_GPU").as_deref() {
        Ok("any") => Gpu::any(),
        _ => Gpu::fallback(),
    };
    let gpu = match gpu {
        Ok(g) => g,
        Err(e) => panic!("{e}"),
    };
    eprintln!("adapter: {}", gpu.describe());
    let figures: Vec<(u32, Figure)> = [64u32, 256, 1024].map(|n| (n, figure(n))).into();
    // The PNG path (4× multisampling), then without multisampling.
    for samples in [MSAA_SAMPLES, 1] {
        let mut r = match OffscreenRenderer::with_samples(gpu.clone(), 800, 800, samples) {
            Ok(r) => r,
            Err(e) => panic!("{e}"),
        };
        let mut g = c.benchmark_group(format!("render_readback_800x800_msaa{samples}"));
        g.sample_size(10);
        for (n, fig) in &figures {
            // Warm up: buffers reach their capacity, glyphs are uploaded.
            for _ in 0..2 {
                if let Err(e) = r.render(fig) {
                    panic!("{e}");
                }
            }
            g.bench_function(format!("grid_{n}x{n}"), |b| {
                b.iter(|| match r.render(fig) {
                    Ok(img) => img,
                    Err(e) => panic!("{e}"),
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
