//! With no GPU adapter at all (the Vulkan loader pointed at no driver),
//! `circumnav field` says which packages provide a software one, exits 1,
//! and writes nothing.

use std::process::Command;

#[test]
fn no_adapter_names_lavapipe_packages() {
    let dir = std::env::temp_dir().join(format!("circumnav-no-adapter-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let png = dir.join("f.png");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args([
            "field",
            "seed-pulse",
            "--law",
            "gvf-sum",
            "--part",
            "total",
            "--png",
        ])
        .arg(&png)
        .env("WGPU_BACKEND", "vulkan")
        .env("VK_ICD_FILENAMES", dir.join("none.json"))
        .env("VK_DRIVER_FILES", dir.join("none.json"))
        .output()
        .expect("run circumnav");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "stderr: {stderr}");
    assert!(
        stderr.contains("mesa-vulkan-drivers") && stderr.contains("libvulkan1"),
        "message does not name the packages: {stderr}"
    );
    assert!(
        std::fs::read_dir(&dir).expect("dir").next().is_none(),
        "something was written"
    );
}
