//! The built-in heads (assets/heads/, made by tools/make-heads from MakeHuman's CC0 mesh):
//! they load, sit where the procedural head does, carry an anatomical hairline, and can be
//! chosen by `[head] model` and `--head`, with clear errors for bad names.

mod common;

use afrohair::model::head::Head;
use afrohair::model::heads::HeadChoice;
use afrohair::model::obj_head::{self, HeadMesh, ObjSource};
use afrohair::render::forms::braids::BraidHair;
use afrohair::shared::{SURFACE_CUT, SURFACE_EYE_MIN};
use afrohair::style::preset;
use glam::Vec3;

const HEADS: [(&str, HeadChoice); 2] = [("female", HeadChoice::Female), ("male", HeadChoice::Male)];

fn builtin(choice: HeadChoice) -> HeadMesh {
    HeadMesh {
        obj: ObjSource::Builtin(choice),
        mask: None,
        scale: 1.0,
        offset: Vec3::ZERO,
        z_up: false,
    }
}

/// The asset's own vertices: position, scalp mask (red) and surface (green: 0.5 eye, 1 the
/// bust's cut).
fn vertices(choice: HeadChoice) -> Vec<(Vec3, f32, f32)> {
    let text = std::str::from_utf8(choice.obj().unwrap()).unwrap();
    text.lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let f: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            (Vec3::new(f[0], f[1], f[2]), f[3], f[4])
        })
        .collect()
}

/// Whether an asset vertex's green channel marks an eye (0.5), not skin (0) or the cut (1).
fn is_eye(green: f32) -> bool {
    (0.25..0.75).contains(&green)
}

#[test]
fn the_built_in_heads_load_as_busts_around_the_scalp_centre() {
    for (name, choice) in HEADS {
        let (mesh, mask, _scalp) = obj_head::load(&builtin(choice), Head::default()).unwrap();
        assert!(
            mesh.positions.len() > 4000,
            "{name}: {} vertices",
            mesh.positions.len()
        );
        assert_eq!(mask.len(), mesh.positions.len());
        let (lo, hi) = mesh
            .positions
            .iter()
            .fold((Vec3::MAX, Vec3::MIN), |(lo, hi), &p| {
                (lo.min(p), hi.max(p))
            });
        // A bust in metres: the crown near the procedural head's, shoulders below the chin.
        assert!((hi.y - 0.088).abs() < 0.002, "{name}: crown at {}", hi.y);
        assert!(lo.y < -0.2 && lo.y > -0.35, "{name}: cut at {}", lo.y);
        assert!(hi.x > 0.15 && hi.x < 0.25, "{name}: shoulders {}", hi.x);
        // Smooth normals, unit length, facing out on the crown.
        assert!(mesh.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-3));
        let top = (0..mesh.positions.len())
            .max_by(|&a, &b| mesh.positions[a].y.total_cmp(&mesh.positions[b].y))
            .unwrap();
        assert!(
            mesh.normals[top].y > 0.9,
            "{name}: crown normal {}",
            mesh.normals[top]
        );
        // Eyes are part of the head, and the shader knows where on each eyeball a vertex
        // lies: the centre of the gaze (the pupil) faces +z.
        let eyes = vertices(choice).iter().filter(|v| is_eye(v.2)).count();
        assert!(eyes > 100, "{name}: {eyes} eye vertices");
        let on_eyes: Vec<(Vec3, f32)> = (mesh.positions.iter().copied())
            .zip(mesh.surface.iter().copied())
            .filter(|&(_, s)| s > SURFACE_EYE_MIN && s < SURFACE_CUT)
            .collect();
        assert!(
            on_eyes.len() >= eyes,
            "{name}: {} shaded as eyes",
            on_eyes.len()
        );
        assert!(on_eyes.iter().all(|&(_, s)| (1.0..=3.0).contains(&s)));
        // The bust is closed where it was cut: flat caps, coded as the cut, on the cut
        // planes (tools/make-heads' CUT_Y, the lowest point, and CUT_X = 0.23 m), facing
        // down and out.
        let cut: Vec<usize> = (0..mesh.positions.len())
            .filter(|&i| mesh.surface[i] == SURFACE_CUT)
            .collect();
        assert!(cut.len() > 50, "{name}: {} cut vertices", cut.len());
        for &i in &cut {
            let (p, n) = (mesh.positions[i], mesh.normals[i]);
            let bottom = (p.y - lo.y).abs() < 1e-4 && n.y < -0.999;
            let side = (p.x.abs() - 0.23).abs() < 1e-4 && n.x * p.x.signum() > 0.999;
            assert!(bottom || side, "{name}: cut vertex at {p} facing {n}");
        }
        let pupil = on_eyes.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        let back = on_eyes.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert!(
            pupil.0.z > back.0.z + 0.015,
            "{name}: pupil {} behind {}",
            pupil.0,
            back.0
        );
    }
}

/// Mean scalp mask of the skin vertices in an azimuth band (0 at the face, 90° at the
/// ears, 180° at the nape) and a height band relative to the eyes.
fn band(head: &[(Vec3, f32, f32)], az: (f32, f32), dy: (f32, f32)) -> f32 {
    let eyes: Vec<_> = head.iter().filter(|v| is_eye(v.2)).collect();
    let eye_y = eyes.iter().map(|v| v.0.y).sum::<f32>() / eyes.len() as f32;
    let m: Vec<f32> = head
        .iter()
        .filter(|v| v.2 < 0.25)
        .filter(|(p, _, _)| {
            let a = p.x.abs().atan2(p.z + 0.004).to_degrees();
            let d = p.y - eye_y;
            (az.0..=az.1).contains(&a) && (dy.0..=dy.1).contains(&d)
        })
        .map(|v| v.1)
        .collect();
    assert!(!m.is_empty(), "no vertices in {az:?} {dy:?}");
    m.iter().sum::<f32>() / m.len() as f32
}

#[test]
fn the_hairline_covers_forehead_temples_sideburns_and_nape_and_spares_face_ears_and_neck() {
    for (name, choice) in HEADS {
        let head = vertices(choice);
        for (what, az, dy, lo, hi) in [
            ("crown", (0.0, 180.0), (0.09, 0.2), 0.99, 1.0),
            ("forehead", (0.0, 20.0), (0.07, 0.09), 0.99, 1.0),
            ("temples", (40.0, 55.0), (0.065, 0.08), 0.99, 1.0),
            ("sideburns", (64.0, 72.0), (-0.015, 0.0), 0.3, 1.0),
            ("nape", (165.0, 180.0), (-0.07, -0.06), 0.99, 1.0),
            ("face", (0.0, 30.0), (-0.05, 0.03), 0.0, 0.0),
            ("ears", (85.0, 100.0), (-0.04, 0.0), 0.0, 0.02),
            ("neck", (150.0, 180.0), (-0.2, -0.11), 0.0, 0.0),
        ] {
            let m = band(&head, az, dy);
            assert!((lo..=hi).contains(&m), "{name}: {what} has mask {m}");
        }
    }
}

#[test]
fn a_style_picks_its_head_by_model_and_bad_names_are_refused() {
    let s = afrohair::style::file::parse("base = \"bald\"\n[head]\nmodel = \"male\"\n", "h.toml")
        .unwrap();
    assert_eq!(
        s.head_mesh.unwrap().obj,
        ObjSource::Builtin(HeadChoice::Male)
    );
    let s = afrohair::style::file::parse("[head]\nmodel = \"procedural\"\n", "h.toml").unwrap();
    assert!(s.head_mesh.is_none());
    for (text, says) in [
        (
            "[head]\nmodel = \"alien\"\n",
            "head.model: 'alien' is not allowed; use one of female, male, procedural",
        ),
        ("[head]\nmodel = \"female\"\nobj = \"x.obj\"\n", "not both"),
        (
            "[head]\nmodel = \"female\"\nobj_scale = 2.0\n",
            "not with model",
        ),
    ] {
        let e = afrohair::style::file::parse(text, "h.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains(says) && e.starts_with("h.toml"), "{e}");
    }
    // `presets --show` writes the head back by name, and it parses to the same style.
    let mut style = preset("bald").unwrap();
    style.set_head(HeadChoice::Female);
    let text = afrohair::style::print::to_toml(&style);
    assert!(text.contains("model = \"female\""), "{text}");
    let back = afrohair::style::file::parse(&text, "back.toml").unwrap();
    assert_eq!(back.head_mesh, style.head_mesh);
}

#[test]
fn a_real_head_renders_a_face_where_the_mannequin_had_none() {
    let gpu = common::gpu();
    let mut style = preset("bald").unwrap();
    style.set_head(HeadChoice::Procedural);
    let mannequin = common::render(&gpu, &style, 200, 150, None);
    style.set_head(HeadChoice::Female);
    let bust = common::render(&gpu, &style, 200, 150, None);
    common::assert_clean(&gpu);
    let changed = common::differing(&mannequin, &bust, 30);
    assert!(changed > 2000, "the bust changed only {changed} pixels");
    // The face is lit skin: bright, warm pixels in the head's middle.
    let skin = (70..130)
        .flat_map(|x| (40..90).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let p = bust.get_pixel(x, y);
            p[0] > p[2] && p[0] > 60
        })
        .count();
    assert!(skin > 1000, "only {skin} skin pixels on the face");
}

#[test]
fn hair_keeps_clear_of_a_real_head_and_its_shoulders() {
    for (name, choice) in HEADS {
        let mut style = preset("twists").unwrap();
        style.set_head(choice);
        let model = style.head_model().unwrap();
        let body = &*model.body;
        // The field: zero on the surface, negative inside, positive outside.
        let far = model
            .mesh
            .positions
            .iter()
            .step_by(97)
            .map(|&p| body.sdf(p).abs());
        assert!(
            far.fold(0.0f32, f32::max) < 0.004,
            "{name}: the surface is not at zero"
        );
        assert!(
            body.sdf(Vec3::new(0.0, 0.0, -0.01)) < -0.04,
            "{name}: the cranium is not inside"
        );
        assert!(
            body.sdf(Vec3::new(0.0, 0.2, 0.0)) > 0.08,
            "{name}: above the head is inside"
        );
        // Hanging twists are laid over the shoulders, not through them.
        let b = style.first::<BraidHair>().unwrap();
        let spines = afrohair::model::braids::spines(body, &model.scalp, &b.layout, &b.curve);
        let deepest = spines
            .iter()
            .flat_map(|s| s.points.iter().skip(2))
            .map(|p| body.sdf(p.truncate()))
            .fold(f32::MAX, f32::min);
        assert!(
            deepest > -0.002,
            "{name}: a twist runs {deepest} m inside the body"
        );
        // Laid against the procedural head instead, the same twists would run through the
        // bust: the real head's own field is what keeps them out.
        let mannequin = Head::default();
        let old = afrohair::model::braids::spines(&mannequin, &model.scalp, &b.layout, &b.curve);
        let inside = old
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| body.sdf(p.truncate()) < -0.005)
            .count();
        assert!(
            inside > 0,
            "{name}: the mannequin's twists already clear the bust"
        );
    }
}

#[test]
fn skin_tones_are_named_from_light_brown_to_ebony() {
    let tone = |name: &str| {
        let text = format!("base = \"bald\"\n[color]\nskin = \"{name}\"\n");
        afrohair::style::file::parse(&text, "s.toml")
            .unwrap()
            .look
            .skin_color
    };
    let tones: Vec<Vec3> = afrohair::render::scene::keys::SKIN_TONES
        .iter()
        .map(|t| tone(t.0))
        .collect();
    // Darker down the list, and warm (red over green over blue) throughout.
    for pair in tones.windows(2) {
        assert!(pair[1].element_sum() < pair[0].element_sum(), "{pair:?}");
    }
    assert!(tones.iter().all(|c| c.x > c.y && c.y > c.z));
    assert_eq!(tone("brown"), preset("bald").unwrap().look.skin_color);
}

#[test]
fn an_obj_of_ones_own_keeps_its_vertex_colours_out_of_the_mask_and_shading() {
    // The female bust's bytes, loaded as a user's file: its colours are not read as codes,
    // so the scalp takes the built-in hairline by direction and every surface is skin.
    let obj = HeadChoice::Female.obj().unwrap();
    let placement = HeadMesh {
        obj: ObjSource::File("mine.obj".into()),
        ..builtin(HeadChoice::Female)
    };
    let (mesh, mask, _) =
        obj_head::parse(obj, "mine.obj", None, &placement, Head::default()).unwrap();
    let (_, coded, _) = obj_head::load(&builtin(HeadChoice::Female), Head::default()).unwrap();
    assert!(
        mesh.surface.is_empty(),
        "a user's OBJ got eyes or lips from its colours"
    );
    assert_ne!(
        mask, coded,
        "a user's OBJ took its red channel as the scalp mask"
    );
}

/// Distance from `p` to triangle `abc`.
fn to_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let n = (b - a).cross(c - a);
    if n.length_squared() < 1e-20 {
        return f32::MAX;
    }
    let n = n.normalize();
    let q = p - n * n.dot(p - a);
    let inside = [(a, b), (b, c), (c, a)]
        .iter()
        .all(|&(u, v)| (v - u).cross(q - u).dot(n) >= 0.0);
    if inside {
        return (p - q).length();
    }
    let to_edge = |u: Vec3, v: Vec3| {
        let t = ((p - u).dot(v - u) / (v - u).length_squared()).clamp(0.0, 1.0);
        (p - (u + (v - u) * t)).length()
    };
    to_edge(a, b).min(to_edge(b, c)).min(to_edge(c, a))
}

#[test]
fn coarser_head_levels_keep_the_face_and_stay_near_the_full_mesh() {
    use afrohair::model::head_lod::{coarsest_within, head_lods};
    for ((name, choice), hair) in HEADS.into_iter().flat_map(|h| [(h, false), (h, true)]) {
        let (mesh, mask, _) = obj_head::load(&builtin(choice), Head::default()).unwrap();
        let lods = head_lods(&mesh, &mask, hair);
        let name = format!("{name}{}", if hair { " under hair" } else { "" });
        assert_eq!(
            lods[0].indices.len(),
            mesh.indices.len(),
            "{name}: level 0 is the mesh"
        );
        assert_eq!(lods[0].error_m, 0.0);
        assert!(lods.len() >= 5, "{name}: {} levels", lods.len());
        for (i, w) in lods.windows(2).enumerate() {
            assert!(
                w[1].indices.len() < w[0].indices.len(),
                "{name}: level {}",
                i + 1
            );
            assert!(w[1].error_m >= w[0].error_m, "{name}: level {}", i + 1);
            assert!(w[1].error_m <= 0.003, "{name}: level {}", i + 1);
        }
        let last = lods.last().unwrap();
        let share = if hair { 2 } else { 4 };
        assert!(
            last.indices.len() * share < mesh.indices.len(),
            "{name}: the coarsest level"
        );
        // The eyes, lips and cut keep every vertex they have, and so does the scalp inside
        // the hairline under hair.
        let kept = |v: usize| {
            let s = mesh.surface[v];
            (s != 0.0 && s < 4.0) || (hair && mask[v] > 0.01)
        };
        for (i, lod) in lods.iter().enumerate().skip(1) {
            let used: std::collections::HashSet<u32> = lod.indices.iter().copied().collect();
            let lost = (0..mesh.positions.len())
                .filter(|&v| kept(v) && !used.contains(&(v as u32)))
                .count();
            assert_eq!(lost, 0, "{name}, level {i}: kept vertices dropped");
            // Every 25th vertex of the full mesh lies within 1.5 times the level's error of
            // its surface (the error is the simplifier's estimate, normals counted in).
            let tris: Vec<[Vec3; 3]> = lod
                .indices
                .chunks_exact(3)
                .map(|t| [0, 1, 2].map(|k| mesh.positions[t[k] as usize]))
                .collect();
            let worst = mesh
                .positions
                .iter()
                .step_by(25)
                .map(|&p| {
                    tris.iter()
                        .map(|t| to_triangle(p, t[0], t[1], t[2]))
                        .fold(f32::MAX, f32::min)
                })
                .fold(0.0, f32::max);
            println!(
                "{name} level {i}: {} triangles, error {:.3} mm, farthest vertex {:.3} mm",
                lod.indices.len() / 3,
                lod.error_m * 1e3,
                worst * 1e3
            );
            assert!(
                worst <= 1.5 * lod.error_m + 1e-5,
                "{name}, level {i}: {worst} m away"
            );
        }
        // A view of 1 mm pixels allowing 0.6 px takes the coarsest level under 0.6 mm.
        let errors = lods.iter().map(|l| l.error_m);
        let picked = coarsest_within(errors.clone(), 0.6e-3);
        assert!(lods[picked].error_m <= 0.6e-3);
        assert!(picked + 1 == lods.len() || lods[picked + 1].error_m > 0.6e-3);
        assert_eq!(
            coarsest_within(errors, 0.0),
            0,
            "{name}: nothing allowed, the full mesh"
        );
    }
}
