//! Curly hair as shells (paper §3.1): the generated maps, and the renders of Fig. 7.

mod common;

use afrohair::model::curly::CurlyParams;
use afrohair::model::curly::ShellShading;
use afrohair::render::scene::Scene;
use afrohair::render::{Camera, Renderer};
use afrohair::style::preset;

fn maps(gpu: &afrohair::gpu::Gpu, style: &Scene) -> Vec<(image::RgbaImage, image::RgbaImage)> {
    let renderer = Renderer::new(gpu).unwrap();
    let scene = renderer.prepare(style).unwrap();
    renderer
        .shell_maps(&scene)
        .unwrap()
        .expect("a curly style has shell maps")
}

fn mean_opacity(maps: &[(image::RgbaImage, image::RgbaImage)]) -> f32 {
    let total: u64 = maps
        .iter()
        .flat_map(|(o, _)| o.pixels().map(|p| p[0] as u64))
        .sum();
    total as f32 / (maps.len() as f32 * maps[0].0.len() as f32 / 4.0 * 255.0)
}

#[test]
fn maps_tile_without_seams() {
    let gpu = common::gpu();
    let maps = maps(&gpu, &preset("curly").unwrap());
    assert_eq!(maps.len(), 16);
    let (mut seam, mut inner, mut n) = (0.0f64, 0.0f64, 0usize);
    for (o, _) in &maps {
        let w = o.width();
        for y in 0..w {
            let px = |x: u32| o.get_pixel(x, y)[0] as f64;
            seam += (px(w - 1) - px(0)).abs();
            inner += (px(w / 2) - px(w / 2 + 1)).abs();
            let py = |yy: u32| o.get_pixel(y, yy)[0] as f64;
            seam += (py(w - 1) - py(0)).abs();
            inner += (py(w / 2) - py(w / 2 + 1)).abs();
            n += 2;
        }
    }
    let (seam, inner) = (seam / n as f64, inner / n as f64);
    // Across the wrap, neighbouring texels differ no more than neighbours inside do.
    assert!(inner > 1.0, "the maps have structure ({inner})");
    assert!(
        seam < 1.5 * inner,
        "seam step {seam} vs interior step {inner}"
    );
    common::assert_clean(&gpu);
}

#[test]
fn covered_fraction_rises_with_density() {
    let gpu = common::gpu();
    let mut style = preset("curly").unwrap();
    let mut last = 0.0;
    for density in [60.0, 150.0, 300.0] {
        style.first_mut::<CurlyParams>().unwrap().density = density;
        let cover = mean_opacity(&maps(&gpu, &style));
        assert!(
            cover > last + 0.03,
            "density {density}: covered {cover} after {last}"
        );
        last = cover;
    }
    common::assert_clean(&gpu);
}

#[test]
fn tangents_are_unit_and_follow_a_pure_helix() {
    let gpu = common::gpu();
    let mut style = preset("curly").unwrap();
    let c = style.first_mut::<CurlyParams>().unwrap();
    // A pure helix: no variation, no spongy root, no skips or switchbacks.
    (c.randomness, c.spongy, c.skip, c.switchback) = (0.0, 0.0, 0.0, 0.0);
    let (r, p) = (c.coil_radius, c.pitch);
    // Climb per unit length of a helix of radius r and pitch p: p / √(p² + (2πr)²).
    let climb = p / (p * p + (std::f32::consts::TAU * r).powi(2)).sqrt();
    let mut checked = 0;
    for (o, t) in maps(&gpu, &style) {
        for (op, tp) in o.pixels().zip(t.pixels()) {
            if op[0] < 250 {
                continue;
            }
            let v = glam::Vec3::new(tp[0] as f32, tp[1] as f32, tp[2] as f32) / 127.5 - 1.0;
            assert!((v.length() - 1.0).abs() < 0.03, "tangent {v} is not unit");
            assert!(
                (v.z.abs() - climb).abs() < 0.03,
                "tangent {v} climbs {} not {climb}",
                v.z.abs()
            );
            checked += 1;
        }
    }
    assert!(checked > 1000, "only {checked} opaque texels");
    common::assert_clean(&gpu);
}

/// Close on the crown, where the shells' texture shows.
const CLOSE: Camera = Camera {
    yaw: 30.0,
    pitch: 25.0,
    distance: 0.55,
    ..Camera::DEFAULT
};

fn render_curly(shells: u32, shading: ShellShading) -> image::RgbaImage {
    let gpu = common::gpu();
    let mut style = preset("curly").unwrap();
    let c = style.first_mut::<CurlyParams>().unwrap();
    c.shells = shells;
    c.shading = shading;
    let camera = CLOSE;
    let img = common::render(&gpu, &style, 320, 240, Some(camera));
    common::assert_clean(&gpu);
    img
}

#[test]
fn shell_count_changes_the_image_smoothly() {
    let s15 = render_curly(15, ShellShading::Full);
    let s16 = render_curly(16, ShellShading::Full);
    let s8 = render_curly(8, ShellShading::Full);
    let (near, far) = (common::flip_mean(&s15, &s16), common::flip_mean(&s8, &s16));
    eprintln!("FLIP 15 vs 16 shells {near:.4}, 8 vs 16 shells {far:.4}");
    assert!(near < 0.05, "one shell more changes the image by {near}");
    assert!(
        far > near,
        "halving the shells ({far}) changes less than one more ({near})"
    );
}

#[test]
fn fig7a_unlit() {
    common::check_golden("fig7a-unlit", &render_curly(16, ShellShading::Unlit));
}

#[test]
fn fig7b_self_shadow() {
    let img = render_curly(16, ShellShading::SelfShadow);
    common::check_golden("fig7b-self-shadow", &img);
    // Self-shadowing only darkens: never lighter than the unlit colour.
    let unlit = render_curly(16, ShellShading::Unlit);
    assert!(common::brightness(&img) < common::brightness(&unlit));
}

#[test]
fn fig7c_full() {
    common::check_golden("fig7c-full", &render_curly(16, ShellShading::Full));
}

#[test]
fn explicit_coils_render_through_the_strand_path() {
    let gpu = common::gpu();
    let mut style = preset("curly").unwrap();
    let c = style.first_mut::<CurlyParams>().unwrap();
    c.explicit = true;
    c.density = 8.0; // a few thousand strands keep lavapipe quick
    let renderer = Renderer::new(&gpu).unwrap();
    let scene = renderer.prepare(&style).unwrap();
    let n = scene.coiled_strands().unwrap();
    // Density × hair-bearing scalp (roughly 450–650 cm² on this head).
    assert!((8 * 450..8 * 650).contains(&n), "{n} strands at 8/cm²");
    drop(scene);
    drop(renderer);
    let camera = CLOSE;
    let with = common::render(&gpu, &style, 320, 240, Some(camera));
    style.remove_form("curly");
    let without = common::render(&gpu, &style, 320, 240, Some(camera));
    let changed = common::differing(&with, &without, 0);
    assert!(
        changed > 2000,
        "coiled strands changed only {changed} pixels"
    );
    common::assert_clean(&gpu);
}

#[test]
fn explicit_coils_read_back_without_a_hazard() {
    // The coil expansion hands its strands to every reader: the copy of a read-back
    // (`afrohair export`) as well as the strand pass's vertex shaders.
    let (gpu, renderer) = common::renderer();
    let mut style = preset("curly").unwrap();
    let c = style.first_mut::<CurlyParams>().unwrap();
    c.explicit = true;
    c.density = 8.0;
    let scene = renderer.prepare(&style).unwrap();
    let read = renderer.strands_of_layers(&scene).unwrap();
    assert_eq!(read.len(), 1, "one curly layer drawn as coils");
    let points = read[0].1.len() as u32;
    assert_eq!(
        points,
        scene.coiled_strands().unwrap() * afrohair::shared::STRAND_POINTS
    );
    drop(scene);
    drop(renderer);
    common::assert_clean(&gpu);
}

/// The soft silhouette edge of a preset seen from the front at 640×480 (see
/// `common::soft_edge`).
fn front_soft_edge(gpu: &afrohair::gpu::Gpu, name: &str) -> f32 {
    let style = preset(name).unwrap();
    let mut bald = preset("bald").unwrap();
    bald.head_mesh = style.head_mesh.clone();
    let camera = Camera {
        yaw: 0.0,
        ..style.camera
    };
    let hair = common::render(gpu, &style, 640, 480, Some(camera));
    let head = common::render(gpu, &bald, 640, 480, Some(camera));
    common::soft_edge(&hair, &head)
}

#[test]
fn curly_presets_have_a_soft_silhouette() {
    let gpu = common::gpu();
    for name in ["curly", "twa", "afro"] {
        let edge = front_soft_edge(&gpu, name);
        eprintln!("{name}: soft edge {edge:.2} px");
        // A halo several pixels wide, not a hard cut.
        assert!(edge >= 3.0, "{name}: soft edge {edge:.2} px");
    }
    common::assert_clean(&gpu);
}

/// Of the pixels between the hair's edge and the face's profile, row by row, the share that
/// shows the background: seen from beside and below, the eye looks past the face into the
/// far side's hair, from inside.
fn holes_in_front_of_the_face(gpu: &afrohair::gpu::Gpu) -> f32 {
    let style = preset("afro").unwrap();
    let mut bald = preset("bald").unwrap();
    bald.head_mesh = style.head_mesh.clone();
    let camera = Camera {
        yaw: 60.0,
        pitch: -10.0,
        distance: 0.6,
        ..style.camera
    };
    let hair = common::render(gpu, &style, 480, 270, Some(camera));
    let head = common::render(gpu, &bald, 480, 270, Some(camera));
    let background = *head.get_pixel(0, 0);
    let near = |a: &image::Rgba<u8>, b: &image::Rgba<u8>| {
        (0..3)
            .map(|c| (a[c] as i32 - b[c] as i32).abs())
            .sum::<i32>()
            <= 12
    };
    let (mut holes, mut span) = (0, 0);
    for y in 0..hair.height() {
        let first = |f: &dyn Fn(u32) -> bool| (0..hair.width()).find(|&x| f(x));
        let edge = first(&|x| !near(hair.get_pixel(x, y), head.get_pixel(x, y)));
        let face = first(&|x| !near(head.get_pixel(x, y), &background));
        let (Some(edge), Some(face)) = (edge, face) else {
            continue;
        };
        if face < edge + 3 {
            continue;
        }
        span += face - edge;
        holes += (edge..face)
            .filter(|&x| near(hair.get_pixel(x, y), &background))
            .count() as u32;
    }
    assert!(span > 2000, "only {span} pixels in front of the face");
    holes as f32 / span as f32
}

#[test]
fn the_far_side_of_an_afro_is_hair_past_the_face() {
    let gpu = common::gpu();
    let holes = holes_in_front_of_the_face(&gpu);
    eprintln!("background in front of the face: {:.1} %", 100.0 * holes);
    // 1.8 % measured; without the shells seen from inside, 5.3 %.
    assert!(holes < 0.03, "{:.1} % background", 100.0 * holes);
    common::assert_clean(&gpu);
}

#[test]
fn distant_shells_draw_about_one_per_pixel_of_hair() {
    use afrohair::model::curly::{lod_shells, LOD_MIN_SHELLS};
    // 12 mm of hair where a pixel spans 1.6 mm: 8 pixels, raised to the minimum of 12.
    assert_eq!(lod_shells(64, 0.012, 0.0016), LOD_MIN_SHELLS);
    // 100 mm over 2 mm pixels: 50 of 64; close up, all 64.
    assert_eq!(lod_shells(64, 0.1, 0.002), 50);
    assert_eq!(lod_shells(64, 0.1, 0.0001), 64);
    // Never more than there are, nor fewer than the minimum while there are that many.
    assert_eq!(lod_shells(8, 0.012, 0.01), 8);
    // It falls one shell at a time as the view recedes.
    let counts: Vec<u32> = (0..400)
        .map(|k| lod_shells(64, 0.1, 0.0015 + k as f32 * 1e-5))
        .collect();
    assert!(counts.windows(2).all(|w| w[1] <= w[0] && w[0] - w[1] <= 1));
}

#[test]
fn fewer_shells_in_a_distant_view_look_the_same() {
    // At 320×240 a 64-shell curly style draws 12 (one per pixel of its 12 mm, raised to
    // the minimum); rendered at 1280×960 it draws all 64. Scaled down, the two agree.
    let gpu = common::gpu();
    let mut style = preset("curly").unwrap();
    style.first_mut::<CurlyParams>().unwrap().shells = 64;
    let small = common::render(&gpu, &style, 320, 240, None);
    let big = common::render(&gpu, &style, 1280, 960, None);
    common::assert_clean(&gpu);
    let big = image::imageops::resize(&big, 320, 240, image::imageops::FilterType::Lanczos3);
    let flip = common::flip_mean(&small, &big);
    eprintln!("FLIP {flip:.4} between 12 shells far and 64 near");
    assert!(flip < 0.03, "FLIP {flip} between 12 shells far and 64 near");
}

/// Laid edges lie on the skin of the forehead, run out of the hair towards the face, and
/// are laid in swoops: the hairs of one 12 mm section share a direction, as edges combed and
/// set together do, while neighbouring sections differ.
#[test]
fn laid_edges_lie_on_the_skin_in_swoops() {
    use afrohair::shared::STRAND_POINTS;
    let style = preset("puff").unwrap();
    let model = style.head_model().unwrap();
    let curly = style
        .layers
        .iter()
        .find_map(|l| match &l.hair {
            afrohair::render::scene::Hair::Curly(c) => Some(*c),
            _ => None,
        })
        .expect("puff has curly hair");
    assert!(curly.edges);
    let mesh = afrohair::model::curly::shell_mesh(&model.scalp, &curly);
    let points = afrohair::model::frizz::edges(&mesh, style.seed);
    let n = STRAND_POINTS as usize;
    let strands: Vec<&[glam::Vec4]> = points.chunks_exact(n).collect();
    assert!(strands.len() > 100, "{} edge hairs", strands.len());
    let mut sections: std::collections::HashMap<i32, Vec<glam::Vec3>> = Default::default();
    for (i, s) in strands.iter().enumerate() {
        let (root, tip) = (s[0].truncate(), s[n - 1].truncate());
        // Every tenth hair against the mesh (the distance is a brute-force search).
        if i % 10 == 0 {
            for p in [root, s[n / 2].truncate(), tip] {
                let d = common::mesh_distance(&model.mesh, p);
                assert!(d < 0.0025, "an edge hair is {d} m off the skin");
            }
        }
        // Towards the face: forwards or down, not back into the hair.
        let dir = (tip - root).normalize();
        assert!(dir.z > -0.2 || dir.y < 0.0, "an edge hair runs back: {dir}");
        // Its section (away from the boundaries, which the roots' jitter may cross), and its
        // way out of the root over its first half.
        let at = root.x / 0.012;
        if (at - at.round()).abs() > 0.22 {
            let first_half = (s[n / 2].truncate() - root).normalize();
            sections
                .entry(at.floor() as i32)
                .or_default()
                .push(first_half);
        }
    }
    // Within a section the directions agree (mean resultant length near 1; hairs each laid
    // their own way measured 0.76).
    let mut means = Vec::new();
    for dirs in sections.values().filter(|d| d.len() >= 6) {
        let sum: glam::Vec3 = dirs.iter().copied().sum();
        let r = sum.length() / dirs.len() as f32;
        assert!(r > 0.93, "a swoop's hairs spread: resultant {r}");
        means.push(sum.normalize());
    }
    assert!(means.len() >= 4, "{} swoops", means.len());
}
