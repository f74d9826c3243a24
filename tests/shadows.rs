//! Hair shadows in every mode: where they fall, and how opacity maps converge.

mod common;

use afrohair::render::forms::straight::StraightHair;
use afrohair::render::scene::{Light, Scene, ShadowMode};
use afrohair::render::Camera;
use afrohair::style::preset;
use glam::Vec3;

const W: u32 = 320;
const H: u32 = 240;

fn render(style: &Scene, camera: Camera) -> image::RgbaImage {
    let gpu = common::gpu();
    let img = common::render(&gpu, style, W, H, Some(camera));
    common::assert_clean(&gpu);
    img
}

/// Light from straight above; the camera behind and above, looking down the back.
fn overhead(shadows: ShadowMode, hair: bool) -> image::RgbaImage {
    let mut style = preset("straight").unwrap();
    if !hair {
        style.remove_form("straight");
    }
    style.look.lights = vec![Light {
        direction: Vec3::new(0.0, 1.0, -0.15),
        point: false,
        color: Vec3::splat(2.5),
    }];
    style.shadows.mode = shadows;
    render(
        &style,
        Camera {
            yaw: 180.0,
            pitch: 35.0,
            distance: 0.9,
            ..Camera::default()
        },
    )
}

fn hair_shadows_fall_on_the_body_under_it_and_only_there(mode: ShadowMode) {
    let (lit, shadowed) = (overhead(ShadowMode::None, true), overhead(mode, true));
    let bald_none = overhead(ShadowMode::None, false);
    let bald_shadowed = overhead(mode, false);
    // Without hair, the maps are empty: shadows change nothing at all.
    assert_eq!(
        bald_none, bald_shadowed,
        "empty {mode:?} maps must not darken anything"
    );
    // With hair, skin pixels visible in both images (not covered by hair) get darker only
    // where hair is between them and the light.
    let (mut darker, mut same) = (0, 0);
    for ((a, b), c) in lit.pixels().zip(shadowed.pixels()).zip(bald_none.pixels()) {
        let skin = |p: &image::Rgba<u8>| p[0] as i32 - p[2] as i32 > 25;
        if skin(a) && skin(c) && a == c {
            // Skin that hair does not cover in this view.
            if common::luma(b) + 4.0 < common::luma(a) {
                darker += 1;
            } else if b == a {
                same += 1;
            }
        }
    }
    assert!(
        darker > 200,
        "{mode:?}: only {darker} skin pixels fell into hair shadow"
    );
    assert!(
        same > 2000,
        "{mode:?}: only {same} skin pixels kept their light"
    );
    assert_ne!(
        lit, shadowed,
        "{mode:?} and none differ where hair occludes the light"
    );
}

#[test]
fn opacity_shadow_maps_fall_on_the_body_under_the_hair_and_only_there() {
    hair_shadows_fall_on_the_body_under_it_and_only_there(ShadowMode::Osm);
}

#[test]
fn classic_shadow_maps_fall_on_the_body_under_the_hair_and_only_there() {
    hair_shadows_fall_on_the_body_under_it_and_only_there(ShadowMode::ShadowMap);
}

#[test]
fn deep_opacity_maps_fall_on_the_body_under_the_hair_and_only_there() {
    hair_shadows_fall_on_the_body_under_it_and_only_there(ShadowMode::DeepOpacity);
}

/// Slices of the straight style's hair on a bald head, in `mode`.
fn slices(mode: ShadowMode) -> Vec<Vec<f32>> {
    slices_with(mode, false, 16)
}

/// Slices as [`slices`], accumulated by layered rendering or with four targets per pass,
/// for K slices.
fn slices_with(mode: ShadowMode, layered: bool, k: u32) -> Vec<Vec<f32>> {
    let gpu = common::gpu();
    let mut style = preset("bald").unwrap();
    style.remove_form("straight");
    style.add(afrohair::render::scene::Hair::Straight(
        StraightHair::default(),
    ));
    style.shadows.mode = mode;
    style.shadows.layered = layered;
    style.shadows.slices = k;
    let renderer = afrohair::render::Renderer::new(&gpu).unwrap();
    let scene = renderer.prepare(&style).unwrap();
    let slices = renderer.opacity_slices(&scene).unwrap();
    common::finish(&gpu, (scene, renderer));
    slices
}

#[test]
fn deep_opacity_layers_start_at_each_texels_nearest_hair() {
    // Where hair covers a texel, the first deep layer already holds the hair nearest the
    // light; the first of K slices over the whole head's depth holds almost none of it.
    let (osm, deep) = (slices(ShadowMode::Osm), slices(ShadowMode::DeepOpacity));
    assert_eq!(deep.len(), 16);
    let last = |s: &Vec<Vec<f32>>| s.len() - 1;
    let covered: Vec<usize> = (0..deep[0].len())
        .filter(|&t| deep[last(&deep)][t] > 0.5)
        .collect();
    assert!(covered.len() > 1000, "hair covers {} texels", covered.len());
    let share = |s: &Vec<Vec<f32>>| {
        covered.iter().filter(|&&t| s[0][t] > 0.05).count() as f64 / covered.len() as f64
    };
    let (d, o) = (share(&deep), share(&osm));
    eprintln!("first layer holds hair in {d:.3} (deep) vs {o:.3} (OSM) of covered texels");
    assert!(
        d > 0.9,
        "deep layer 0 holds hair in only {d:.3} of covered texels"
    );
    assert!(
        o < 0.1,
        "OSM slice 0 holds hair in {o:.3} of covered texels"
    );
    for t in covered {
        for k in 1..deep.len() {
            assert!(
                deep[k][t] >= deep[k - 1][t] - 1e-3,
                "deep opacity falls at {t}"
            );
        }
    }
}

#[test]
fn doubling_the_slices_changes_a_converged_image_little() {
    let mut style = preset("straight").unwrap();
    let camera = Camera {
        yaw: 150.0,
        pitch: 12.0,
        ..Camera::default()
    };
    style.shadows.slices = 16;
    let k16 = render(&style, camera);
    style.shadows.slices = 32;
    let k32 = render(&style, camera);
    let mean = common::flip_mean(&k16, &k32);
    eprintln!("FLIP mean, 16 vs 32 slices: {mean:.4}");
    assert!(
        mean < 0.03,
        "16 → 32 slices changed the image by FLIP {mean}"
    );
}

#[test]
fn transmittance_falls_monotonically_through_the_slices() {
    let gpu = common::gpu();
    let mut style = preset("bald").unwrap();
    style.remove_form("straight");
    style.add(afrohair::render::scene::Hair::Straight(
        StraightHair::default(),
    ));
    let renderer = afrohair::render::Renderer::new(&gpu).unwrap();
    let scene = renderer.prepare(&style).unwrap();
    let slices = renderer.opacity_slices(&scene).unwrap();
    assert_eq!(slices.len(), 16);
    let texels = slices[0].len();
    let mut covered = 0;
    for t in 0..texels {
        for k in 1..slices.len() {
            assert!(
                slices[k][t] >= slices[k - 1][t] - 1e-3,
                "opacity falls from slice {} to {k} at texel {t}",
                k - 1
            );
        }
        if slices[15][t] > 0.5 {
            covered += 1;
        }
    }
    assert!(
        covered > texels / 50,
        "hair covers only {covered} of {texels} texels"
    );
    common::finish(&gpu, (scene, renderer));
}

#[test]
fn every_shadowed_light_has_its_own_maps() {
    // Light 0 from straight below lights nothing the camera sees; light 1 from above casts
    // the hair's shadow on the back. Only with two shadowed lights does that shadow fall.
    let mut style = preset("straight").unwrap();
    style.look.lights = vec![
        Light {
            direction: Vec3::new(0.0, -1.0, 0.0),
            point: false,
            color: Vec3::splat(0.2),
        },
        Light {
            direction: Vec3::new(0.0, 1.0, -0.15),
            point: false,
            color: Vec3::splat(2.5),
        },
    ];
    let camera = Camera {
        yaw: 180.0,
        pitch: 35.0,
        distance: 0.9,
        ..Camera::default()
    };
    for mode in [
        ShadowMode::Osm,
        ShadowMode::DeepOpacity,
        ShadowMode::ShadowMap,
    ] {
        style.shadows.mode = mode;
        style.shadows.lights = 1;
        let one = render(&style, camera);
        style.shadows.lights = 2;
        let two = render(&style, camera);
        let (mut darker, mut brighter) = (0, 0);
        for (a, b) in one.pixels().zip(two.pixels()) {
            let (la, lb) = (common::luma(a), common::luma(b));
            if lb < la - 8.0 {
                darker += 1;
            }
            if lb > la + 8.0 {
                brighter += 1;
            }
        }
        // Shadows only take light away.
        assert!(
            darker > 2000,
            "{mode:?}: light 1's shadow darkens {darker} pixels"
        );
        assert!(
            brighter * 50 < darker,
            "{mode:?}: {brighter} pixels got brighter"
        );
    }
}

#[test]
fn layered_and_multiple_target_accumulation_agree() {
    // The two ways of filling the slices draw the same strands into the same texels.
    if !common::gpu().output_layer {
        eprintln!("skipped: the device cannot write gl_Layer from vertex shaders");
        return;
    }
    for k in [16, 32] {
        let (mrt, layered) = (
            slices_with(ShadowMode::Osm, false, k),
            slices_with(ShadowMode::Osm, true, k),
        );
        assert_eq!(mrt.len(), k as usize);
        assert_eq!(layered.len(), k as usize);
        let total: f32 = mrt[k as usize - 1].iter().sum();
        assert!(total > 1000.0, "the last slice holds {total}");
        let worst = mrt
            .iter()
            .flatten()
            .zip(layered.iter().flatten())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max);
        assert!(worst < 1e-3, "K = {k}: slices differ by up to {worst}");
    }
}
