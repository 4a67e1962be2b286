//! Every WGSL shader the renderer compiles in parses and validates with
//! naga (no GPU needed), and the uniform struct each declares has the size
//! and field offsets of the Rust `Globals` it is fed from.

use circumnav::render::SHADERS;
use circumnav::render::gpu_types::Globals;

fn module(name: &str, src: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(src)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(src)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(src)));
    module
}

#[test]
fn every_shader_validates() {
    assert!(!SHADERS.is_empty());
    for (name, src) in SHADERS {
        module(name, src);
    }
}

#[test]
fn globals_layout_matches_rust() {
    let rust_size = std::mem::size_of::<Globals>() as u32;
    let rust_offsets = [
        ("world_min", std::mem::offset_of!(Globals, world_min)),
        ("viewport_px", std::mem::offset_of!(Globals, viewport_px)),
        ("color_range", std::mem::offset_of!(Globals, color_range)),
        ("srgb_target", std::mem::offset_of!(Globals, srgb_target)),
        ("lut", std::mem::offset_of!(Globals, lut)),
    ];
    for (name, src) in SHADERS {
        let m = module(name, src);
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(m.to_ctx()).expect("layout");
        let (handle, ty) = m
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("Globals"))
            .unwrap_or_else(|| panic!("{name}: no Globals struct"));
        assert_eq!(layouter[handle].size, rust_size, "{name}: Globals size");
        let naga::TypeInner::Struct { members, .. } = &ty.inner else {
            panic!("{name}: Globals is not a struct");
        };
        for (field, offset) in rust_offsets {
            let m = members
                .iter()
                .find(|m| m.name.as_deref() == Some(field))
                .unwrap_or_else(|| panic!("{name}: no field {field}"));
            assert_eq!(m.offset as usize, offset, "{name}: offset of {field}");
        }
    }
}
