//! Smoke test of the real binary in a real X window: under Xvfb on Mesa's
//! lavapipe (Vulkan), `circumnav --exit-after 3 --screenshot out.png
//! --no-persist` must exit 0 and its own screenshot must show the quiver
//! (viridis-coloured arrows) and the three vehicles (their law colours),
//! and stderr must say once that the window draws on a software rasterizer.
//! `--exit-after 3` flies to t = 3 s of simulated time and stops there
//! before the screenshot, so the picture is the same however fast the
//! machine draws frames (`app_exit_after_stops_at_sim_time.rs` pins that).
//! Needs `xvfb-run` and lavapipe (`scripts/test.sh` installs both).

use std::process::Command;

use circumnav::field::LawKind;
use circumnav::picture::{colormap, palette};

fn rgb(c: [f32; 4]) -> [f32; 3] {
    [c[0] * 255.0, c[1] * 255.0, c[2] * 255.0]
}

fn dist2(a: [f32; 3], b: &image::Rgba<u8>) -> f32 {
    (0..3).map(|i| (a[i] - f32::from(b[i])).powi(2)).sum()
}

#[test]
fn real_window_shows_quiver_and_vehicles() {
    let have_xvfb = Command::new("sh")
        .args(["-c", "command -v xvfb-run"])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        have_xvfb,
        "xvfb-run is missing: install xvfb xauth mesa-vulkan-drivers (scripts/test.sh does)"
    );
    let dir = std::env::temp_dir().join(format!("circumnav-smoke-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let runtime = dir.join("xdg");
    std::fs::create_dir_all(&runtime).expect("xdg dir");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&runtime, std::fs::Permissions::from_mode(0o700)).expect("chmod");
    }
    let png = dir.join("out.png");
    let out = Command::new("timeout")
        .arg("180")
        .arg("xvfb-run")
        .args(["-a", "-s", "-screen 0 1400x900x24"])
        .arg(env!("CARGO_BIN_EXE_circumnav"))
        .args(["--exit-after", "3", "--screenshot"])
        .arg(&png)
        .arg("--no-persist")
        .env("WGPU_BACKEND", "vulkan")
        .env("XDG_RUNTIME_DIR", &runtime)
        .output()
        .expect("run xvfb-run");
    assert!(
        out.status.success(),
        "exit {:?}\nstdout:\n{}\nstderr:\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    // lavapipe is a software rasterizer: said once, with what to do.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        stderr.matches("running on a software rasterizer").count(),
        1,
        "stderr:\n{stderr}"
    );
    let img = image::open(&png).expect("a PNG screenshot").to_rgba8();
    assert!(
        img.width() >= 1000 && img.height() >= 600,
        "{}x{}",
        img.width(),
        img.height()
    );

    // Vehicles and trails: pixels of each law's colour (seed-pulse flies
    // the three seed laws).
    for law in LawKind::SEED {
        let c = rgb(palette::law_color(law));
        let n = img.pixels().filter(|p| dist2(c, p) < 30.0 * 30.0).count();
        assert!(n >= 15, "{law}: only {n} pixels of its colour");
    }
    // The quiver: pixels close to the viridis colour map (not grey or white).
    let lut: Vec<[f32; 3]> = colormap::VIRIDIS
        .iter()
        .map(|c| [c[0] * 255.0, c[1] * 255.0, c[2] * 255.0])
        .collect();
    // Only inside the world view, away from the colour bar at its right.
    let (w, h) = (img.width(), img.height());
    let arrows = img
        .enumerate_pixels()
        .filter(|(x, y, _)| *x > w / 4 && *x < w - 120 && *y > 20 && *y < h * 3 / 5)
        .map(|(_, _, p)| p)
        .filter(|p| {
            let spread = p[0].max(p[1]).max(p[2]) - p[0].min(p[1]).min(p[2]);
            spread > 40 && lut.iter().any(|c| dist2(*c, p) < 20.0 * 20.0)
        })
        .count();
    assert!(arrows >= 3000, "only {arrows} quiver-coloured pixels");
    let _ = std::fs::remove_dir_all(&dir);
}
