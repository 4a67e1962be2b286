//! On a software rasterizer (Mesa's llvmpipe or lavapipe) the app says so,
//! with what to do: in the window (until dismissed) and once on stderr (the
//! stderr line is checked by `app_smoke_xvfb.rs`, in the real binary). The
//! kittest harness draws on lavapipe, so the window here must show it.

use crate::app_support;

use circumnav::ui::app::software_rasterizer_notice;
use eframe::wgpu::DeviceType;
use egui_kittest::kittest::Queryable;

#[test]
fn cpu_adapters_are_named_and_gpus_are_not() {
    let lavapipe = software_rasterizer_notice("llvmpipe (LLVM 15.0.6, 256 bits)", DeviceType::Cpu)
        .expect("lavapipe is a software rasterizer");
    assert!(
        lavapipe.contains("software rasterizer (llvmpipe (LLVM 15.0.6, 256 bits))")
            && lavapipe.contains("130 ms")
            && lavapipe.contains("install your GPU's Vulkan driver"),
        "{lavapipe}"
    );
    // Some drivers report a software device as "other".
    assert!(software_rasterizer_notice("SwiftShader Device", DeviceType::Other).is_some());
    for (gpu, kind) in [
        ("NVIDIA GeForce RTX 4090", DeviceType::DiscreteGpu),
        ("AMD Radeon 780M (RADV PHOENIX)", DeviceType::IntegratedGpu),
        (
            "Intel(R) Arc(tm) A770 Graphics (DG2)",
            DeviceType::DiscreteGpu,
        ),
    ] {
        assert_eq!(software_rasterizer_notice(gpu, kind), None, "{gpu}");
    }
}

#[test]
fn the_window_says_so_until_dismissed() {
    let mut h = app_support::app("software-notice", "seed-pulse");
    let notice = h.state().notice().expect("a notice on lavapipe").to_owned();
    assert!(
        notice.starts_with("running on a software rasterizer"),
        "{notice}"
    );
    assert!(
        h.query_by_label_contains("running on a software rasterizer")
            .is_some(),
        "the notice is not in the window"
    );
    h.get_by_label("Dismiss").click();
    h.run_steps(2);
    assert_eq!(h.state().notice(), None);
    assert!(h.query_by_label_contains("software rasterizer").is_none());
}
