//! The paper's Fig. 6a and 6b: Lambert/Phong on cylinders against the hair model on line
//! primitives, as goldens and as the difference the paper describes.

mod common;

use afrohair::render::scene::{IlluminationMode, ShadowMode};
use afrohair::render::Camera;
use afrohair::style::preset;

const W: u32 = 320;
const H: u32 = 240;

fn figure(mode: IlluminationMode) -> image::RgbaImage {
    figure_with(mode, ShadowMode::None)
}

fn figure_with(mode: IlluminationMode, shadows: ShadowMode) -> image::RgbaImage {
    let gpu = common::gpu();
    let mut style = preset("straight").unwrap();
    style.look.mode = mode;
    style.shadows.mode = shadows;
    let camera = Camera {
        yaw: 150.0,
        pitch: 12.0,
        ..Camera::default()
    };
    let img = common::render(&gpu, &style, W, H, Some(camera));
    common::assert_clean(&gpu);
    img
}

/// Fraction of hair pixels (neutral, unlike the background) in the hair box that are a
/// bright highlight.
fn highlight_fraction(img: &image::RgbaImage) -> f32 {
    let bg = common::luma(img.get_pixel(0, 0));
    let (mut hair, mut bright) = (0, 0);
    for y in H / 5..H * 3 / 5 {
        for x in W / 3..W * 2 / 3 {
            let p = img.get_pixel(x, y);
            let l = common::luma(p);
            if (p[0] as i32 - p[2] as i32).abs() < 20 && (l - bg).abs() > 20.0 {
                hair += 1;
                if l > 90.0 {
                    bright += 1;
                }
            }
        }
    }
    assert!(hair > 1000, "the hair box holds only {hair} hair pixels");
    bright as f32 / hair as f32
}

#[test]
fn fig6a_lambert_phong_on_tubes() {
    let img = figure(IlluminationMode::LambertPhong);
    common::check_golden("fig6a-lambert-phong", &img);
}

#[test]
fn fig6b_hair_model_on_lines() {
    let img = figure(IlluminationMode::Hair);
    common::check_golden("fig6b-hair-model", &img);
}

#[test]
fn fig6c_hair_model_with_shadows() {
    let img = figure_with(IlluminationMode::Hair, ShadowMode::Osm);
    common::check_golden("fig6c-shadows", &img);
    // Shadows only take light away.
    let plain = figure(IlluminationMode::Hair);
    assert!(common::brightness(&img) < common::brightness(&plain));
}

#[test]
fn hair_model_shows_highlight_bands_that_lambert_phong_cannot() {
    let hair = highlight_fraction(&figure(IlluminationMode::Hair));
    let phong = highlight_fraction(&figure(IlluminationMode::LambertPhong));
    eprintln!("highlight fraction: hair model {hair:.3}, Lambert/Phong {phong:.3}");
    assert!(
        hair > 0.08,
        "the hair model shows highlights on {hair} of the hair"
    );
    assert!(
        hair > 4.0 * phong,
        "hair model {hair} vs Lambert/Phong {phong}"
    );
}

#[test]
fn unlit_hair_is_flat_colour() {
    let img = figure(IlluminationMode::Unlit);
    let style = preset("straight").unwrap();
    let c = style.look.hair_color;
    let srgb = |x: f32| {
        255.0
            * if x <= 0.0031308 {
                12.92 * x
            } else {
                1.055 * x.powf(1.0 / 2.4) - 0.055
            }
    };
    // The middle of the back of the head is exactly the hair colour (MSAA resolve aside).
    let p = img.get_pixel(W / 2, H * 2 / 5);
    for ch in 0..3 {
        assert!(
            (p[ch] as f32 - srgb(c[ch])).abs() <= 3.0,
            "{p:?} vs hair colour {c}"
        );
    }
}
