//! The renderer as an engine: what it refuses, and how it shares a device.

mod common;

use afrohair::render::{RenderSettings, Renderer};
use afrohair::style::preset;

#[test]
fn a_scene_is_drawn_only_by_a_renderer_of_its_own_device() {
    let (gpu, renderer) = common::renderer();
    let style = preset("twists").unwrap();
    let scene = renderer.prepare(&style).unwrap();
    // Another context on the same physical device: its buffers are not this scene's.
    let other = common::gpu();
    let mut theirs = Renderer::new(&other).unwrap();
    let settings = RenderSettings::new(64, 36, style.camera);
    let refused = theirs.render(&scene, &settings).map(|_| ());
    let e = refused.expect_err("refused").to_string();
    assert!(
        e.contains("was prepared on") && e.contains("prepare it with this renderer"),
        "{e}"
    );
    let refused = theirs.strands_of_layers(&scene).map(|_| ());
    let e = refused.expect_err("refused").to_string();
    assert!(e.contains("was prepared on"), "{e}");
    // Its own renderer draws it.
    let mut ours = renderer;
    ours.render(&scene, &settings).unwrap();
    drop((scene, ours, theirs));
    common::assert_clean(&gpu);
    common::assert_clean(&other);
}

#[test]
fn a_hair_file_past_one_storage_binding_is_refused_with_the_every_that_fits() {
    use afrohair::model::hair_file::HairModel;
    use afrohair::render::forms::imported::ImportedHair;
    let (gpu, renderer) = common::renderer();
    // One strand more than the strand buffer's one binding holds (32 points of a vec4).
    let limit = gpu.limits.max_storage_buffer_range as u64;
    let n = (limit / 512 + 1) as usize;
    assert!(
        n <= 9_000_000,
        "a device binding {limit} bytes needs too big a file to test"
    );
    let model = HairModel {
        strands: vec![vec![glam::Vec3::ZERO, glam::Vec3::new(0.0, -1.0, 0.0)]; n],
        ..HairModel::default()
    };
    let file = common::Scratch::new("too-many-strands", "strands.hair");
    std::fs::write(&*file, model.to_bytes().unwrap()).unwrap();
    drop(model);
    let mut style = preset("bald").unwrap();
    style.add(ImportedHair {
        file: file.to_path_buf(),
        ..ImportedHair::default()
    });
    let e = renderer.prepare(&style).map(|_| ()).expect_err("refused");
    let e = e.to_string();
    assert!(
        e.contains(&format!("{n} strands kept of {n}"))
            && e.contains("maxStorageBufferRange")
            && e.contains("keep fewer with every = 2"),
        "{e}"
    );
    drop(renderer);
    common::assert_clean(&gpu);
}
