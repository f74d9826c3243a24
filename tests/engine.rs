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
