//! The straight style end to end on the GPU: what a viewer would see.

mod common;

use afrohair::render::Camera;
use afrohair::style::preset;

const W: u32 = 320;
const H: u32 = 240;

/// Fraction of pixels in a box that are hair: black hair with white highlights is neutral
/// grey (skin is not) and unlike the background; also returns the box's median luma.
fn hair_fraction(img: &image::RgbaImage, x0: u32, y0: u32, x1: u32, y1: u32) -> (f32, f32) {
    let bg = common::luma(img.get_pixel(0, 0));
    let mut hair = 0;
    let mut lumas = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            let p = img.get_pixel(x, y);
            let l = common::luma(p);
            lumas.push(l);
            if (l - bg).abs() > 25.0 && (p[0] as i32 - p[2] as i32).abs() < 15 {
                hair += 1;
            }
        }
    }
    lumas.sort_by(f32::total_cmp);
    (hair as f32 / lumas.len() as f32, lumas[lumas.len() / 2])
}

#[test]
fn straight_hair_covers_top_and_back_and_differs_from_bald() {
    let gpu = common::gpu();
    let straight = preset("straight").unwrap();
    let bald = preset("bald").unwrap();
    let back = Camera {
        yaw: 180.0,
        pitch: 10.0,
        ..Camera::default()
    };
    let hair = common::render(&gpu, &straight, W, H, Some(back));
    let head = common::render(&gpu, &bald, W, H, Some(back));
    hair.save(std::env::temp_dir().join("afrohair-straight-back.png"))
        .unwrap();

    // The background is untouched at the corners, and identical with and without hair.
    let bg = straight.look.background;
    let srgb = |c: f32| {
        (255.0
            * if c <= 0.0031308 {
                12.92 * c
            } else {
                1.055 * c.powf(1.0 / 2.4) - 0.055
            })
        .round()
    };
    for (x, y) in [(0, 0), (W - 1, 0), (0, H - 1), (W - 1, H - 1)] {
        let p = hair.get_pixel(x, y);
        for c in 0..3 {
            assert!(
                (p[c] as f32 - srgb(bg[c])).abs() <= 1.0,
                "corner ({x},{y}) = {p:?}"
            );
        }
        assert_eq!(p, head.get_pixel(x, y));
    }
    // Seen from behind, the back of the head (upper middle of the frame) is dark hair.
    let (back_of_head, median) = hair_fraction(&hair, W * 2 / 5, H / 5, W * 3 / 5, H / 2);
    assert!(
        back_of_head > 0.8,
        "back of the head is {back_of_head} hair"
    );
    assert!(median < 100.0, "hair is dark: median luma {median}");
    // Bald, the same region is skin.
    let (bald_back, _) = hair_fraction(&head, W * 2 / 5, H / 5, W * 3 / 5, H / 2);
    assert!(bald_back < 0.2, "bald back of head is {bald_back} hair");
    // The images differ where the hair is.
    let changed = common::differing(&hair, &head, 0);
    assert!(
        changed > (W * H / 10) as usize,
        "only {changed} pixels changed"
    );

    // From above the top of the head is covered too.
    let top = Camera {
        yaw: 30.0,
        pitch: 80.0,
        target: glam::Vec3::new(0.0, 0.05, -0.02),
        ..Camera::default()
    };
    let hair_top = common::render(&gpu, &straight, W, H, Some(top));
    let bald_top = common::render(&gpu, &bald, W, H, Some(top));
    // Covered: the hair changes the bald crown (skin and background) nearly everywhere.
    // Hair pixels are told by that change, not by colour, since lit highlights come close to
    // the background's grey.
    let (mut covered, mut all) = (0, 0);
    for y in H * 2 / 5..H * 3 / 5 {
        for x in W * 2 / 5..W * 3 / 5 {
            let (a, b) = (hair_top.get_pixel(x, y), bald_top.get_pixel(x, y));
            all += 1;
            covered += (0..3).any(|c| (a[c] as i32 - b[c] as i32).abs() > 30) as u32;
        }
    }
    let crown = covered as f32 / all as f32;
    assert!(crown > 0.9, "crown is {crown} hair");
    common::assert_clean(&gpu);
}

#[test]
fn bald_head_is_visible_and_skin_coloured() {
    let gpu = common::gpu();
    let bald = preset("bald").unwrap();
    let img = common::render(&gpu, &bald, W, H, None);
    let bg = img.get_pixel(0, 0);
    // The head is in the middle of the frame and is brown: red above green above blue.
    let centre = img.get_pixel(W / 2, H / 3);
    assert_ne!(centre, bg);
    assert!(
        centre[0] > centre[1] && centre[1] > centre[2],
        "skin pixel {centre:?}"
    );
    let covered = img.pixels().filter(|p| *p != bg).count() as f32 / (W * H) as f32;
    assert!(
        covered > 0.15 && covered < 0.8,
        "head covers {covered} of the frame"
    );
    common::assert_clean(&gpu);
}

#[test]
fn straight_golden() {
    let gpu = common::gpu();
    let img = common::render(&gpu, &preset("straight").unwrap(), W, H, None);
    // Set on lavapipe (Mesa 22.3.6, LLVM 15): thin strands need the percentile check.
    common::check_golden("straight", &img);
    common::assert_clean(&gpu);
}

#[test]
fn same_seed_same_image_other_seed_other_image() {
    let gpu = common::gpu();
    let mut style = preset("straight").unwrap();
    let a = common::render(&gpu, &style, 160, 120, None);
    let b = common::render(&gpu, &style, 160, 120, None);
    assert_eq!(a, b, "rendering is deterministic");
    style.seed = 99;
    let c = common::render(&gpu, &style, 160, 120, None);
    assert_ne!(a, c, "the seed changes the strands");
    common::assert_clean(&gpu);
}

/// A ribbon over every second point joins points 0–2, 2–4, … 28–30 and then 30–31, the
/// last: sixteen quads over the same two vertices per point as the full ribbon's 31.
#[test]
fn coarse_ribbons_join_every_second_point_and_the_last() {
    use afrohair::render::strand_pass::ribbon_indices;
    let full = ribbon_indices(1);
    assert_eq!(full.len(), 31 * 6);
    let coarse = ribbon_indices(2);
    assert_eq!(coarse.len(), 16 * 6);
    let ends: Vec<(u32, u32)> = coarse
        .chunks_exact(6)
        .map(|q| (q[0] / 2, q[2] / 2))
        .collect();
    for (k, &(a, b)) in ends.iter().enumerate().take(15) {
        assert_eq!((a, b), (2 * k as u32, 2 * k as u32 + 2), "quad {k}");
    }
    assert_eq!(ends[15], (30, 31));
    // Each quad is the full ribbon's corner pattern: both sides of its two points.
    for q in coarse.chunks_exact(6) {
        let (a, b) = (q[0], q[2]);
        assert_eq!(q, [a, a + 1, b, b, a + 1, b + 1]);
    }
}
