//! Frame after frame, a scene compiles no new code and allocates no new memory: what the
//! viewer's long sessions and soak runs stand on.

mod common;

use afrohair::render::scene::ShadowMode;
use afrohair::render::{RenderSettings, Renderer};
use afrohair::style::preset;

/// The tests here count process-wide things (mappings, pipelines): one at a time.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Anonymous executable mappings of this process: where a JIT (lavapipe's LLVM) puts the
/// code it compiles. None on platforms without /proc.
fn jit_mappings() -> Option<usize> {
    let maps = std::fs::read_to_string("/proc/self/maps").ok()?;
    Some(
        maps.lines()
            .filter(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                f.len() == 5 && f[1] == "r-xp" && f[4] == "0"
            })
            .count(),
    )
}

#[test]
fn repeated_frames_compile_and_allocate_nothing_new() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let gpu = common::gpu();
    let mut renderer = Renderer::new(&gpu).expect("pipelines");
    // Every form, and every shadow mode's light passes.
    let cases = [
        ("cornrows-puff", ShadowMode::Osm),
        ("twists", ShadowMode::Osm),
        ("straight", ShadowMode::DeepOpacity),
        ("curly", ShadowMode::ShadowMap),
    ];
    for (name, mode) in cases {
        let mut style = preset(name).unwrap();
        style.shadows.mode = mode;
        let scene = renderer.prepare(&style).expect("scene");
        let settings = RenderSettings {
            width: 96,
            height: 64,
            camera: style.camera,
            regenerate: true,
            detail: afrohair::render::Detail::FULL,
            light_height: 64,
        };
        // Warm-up: targets, light maps and each shader's first compile.
        for _ in 0..2 {
            renderer.render(&scene, &settings).expect("render");
        }
        let (code, bytes) = (jit_mappings(), gpu.allocated_bytes());
        for _ in 0..3 {
            renderer.render(&scene, &settings).expect("render");
        }
        assert_eq!(
            jit_mappings(),
            code,
            "{name} ({mode:?}): the driver compiled new shader code on later frames"
        );
        assert_eq!(
            gpu.allocated_bytes(),
            bytes,
            "{name} ({mode:?}): device memory changed on later frames"
        );
    }
    common::assert_clean(&gpu);
}

/// A hot reload builds a new renderer while the old one lives: unchanged pipelines are
/// shared, not created again (creating them is what a reload pays for, in time and memory).
#[test]
fn a_second_renderer_shares_the_live_pipelines() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let gpu = common::gpu();
    let style = preset("cornrows-puff").unwrap();
    let settings = RenderSettings {
        width: 64,
        height: 48,
        camera: style.camera,
        regenerate: false,
        detail: afrohair::render::Detail::FULL,
        light_height: 48,
    };
    let mut first = Renderer::new(&gpu).expect("pipelines");
    let scene = first.prepare(&style).expect("scene");
    let image = first.render(&scene, &settings).expect("render").image;

    let (asked, created) = afrohair::gpu::pipeline_counts();
    let mut second = Renderer::new(&gpu).expect("pipelines");
    let again = second.render(&scene, &settings).expect("render").image;
    let (asked2, created2) = afrohair::gpu::pipeline_counts();
    assert!(
        asked2 > asked,
        "the second renderer asked for its pipelines"
    );
    assert_eq!(created2, created, "no pipeline was created again");
    assert_eq!(image, again, "the shared pipelines draw the same picture");

    // Once no renderer holds them, they are gone, and the next renderer creates its own.
    drop((first, second, scene));
    let _third = Renderer::new(&gpu).expect("pipelines");
    assert!(afrohair::gpu::pipeline_counts().1 > created2);
    common::assert_clean(&gpu);
}
