//! Braids and twists (paper §3.3): extruded geometry checked against the equations, and the
//! renders.

mod common;

use afrohair::model::braids::{CurveKind, CurveParams, Layout};
use afrohair::render::forms::braids::BraidHair;
use afrohair::render::scene::Scene;
use afrohair::shared::{BRAID_RING, BRAID_RING_SMALL, BRAID_RING_TINY};
use afrohair::style::preset;
use glam::Vec3;

const RING: usize = BRAID_RING as usize;

fn mesh(style: &Scene) -> (Vec<[f32; 12]>, Vec<u32>, Option<u64>) {
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(style).unwrap();
    let (v, i) = renderer.braid_mesh(&scene).unwrap().unwrap();
    let tris = scene.braid_triangles();
    common::finish(&gpu, (scene, renderer));
    (v, i, tris)
}

/// A straight free spine along +x above the head: its frame is N = +y, B = +z throughout.
fn straight(curve: CurveParams) -> Scene {
    let mut style = preset("bald").unwrap();
    let spine = vec![Vec3::new(-0.1, 0.3, 0.3), Vec3::new(0.1, 0.3, 0.3)];
    style.remove_form("braids");
    style.add(afrohair::render::scene::Hair::Braids(BraidHair {
        layout: Layout::Free(vec![spine]),
        curve,
        cap: false,
        accessories: Vec::new(),
    }));
    style
}

/// Ring centres: [wisp][sample].
fn centres(v: &[[f32; 12]], wisps: usize) -> Vec<Vec<Vec3>> {
    let per_wisp = v.len() / wisps;
    (0..wisps)
        .map(|w| {
            v[w * per_wisp..(w + 1) * per_wisp]
                .chunks(RING)
                .map(|ring| {
                    ring.iter()
                        .map(|p| Vec3::new(p[0], p[1], p[2]))
                        .sum::<Vec3>()
                        / RING as f32
                })
                .collect()
        })
        .collect()
}

#[test]
fn centrelines_follow_eqs_2_and_3() {
    for kind in [CurveKind::Twist, CurveKind::Braid] {
        let curve = match kind {
            CurveKind::Twist => CurveParams::twist(0.01),
            CurveKind::Braid => CurveParams::braid(0.01),
        };
        let (v, _, _) = mesh(&straight(curve));
        let c = centres(&v, curve.wisps as usize);
        let n = c[0].len();
        for (w, wisp) in c.iter().enumerate() {
            let phase = std::f32::consts::TAU * w as f32 / curve.wisps as f32;
            for (s, got) in wisp.iter().enumerate() {
                let z = 0.2 * s as f32 / (n - 1) as f32;
                let theta = z / curve.k + phase;
                // Eq. (2): (r cos θ, r sin θ); eq. (3): (r cos θ, (r/f) sin 2θ), in (N, B) = (y, z).
                let (x, y) = match kind {
                    CurveKind::Twist => (curve.r * theta.cos(), curve.r * theta.sin()),
                    CurveKind::Braid => (
                        curve.r * theta.cos(),
                        curve.r / curve.f * (2.0 * theta).sin(),
                    ),
                };
                let want = Vec3::new(-0.1 + z, 0.3 + x, 0.3 + y);
                assert!(
                    got.distance(want) < 2e-5,
                    "{kind:?} wisp {w} sample {s}: {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn braid_wisps_interleave_and_do_not_coincide() {
    let curve = CurveParams::braid(0.01);
    let (v, _, _) = mesh(&straight(curve));
    let c = centres(&v, 3);
    for a in 0..3 {
        for b in a + 1..3 {
            let mut crossings = 0;
            let mut last = 0.0f32;
            for (s, (pa, pb)) in c[a].iter().zip(&c[b]).enumerate() {
                let d = *pa - *pb;
                assert!(
                    d.length() > 0.3 * curve.r,
                    "wisps {a} and {b} coincide at sample {s}"
                );
                // Which wisp is on top (along B) flips as they cross over each other.
                if last != 0.0 && d.z.signum() != last.signum() {
                    crossings += 1;
                }
                last = d.z;
            }
            assert!(
                crossings >= 4,
                "wisps {a} and {b} cross only {crossings} times"
            );
        }
    }
}

/// Each ring's quads close it, and its triangles turn counter-clockwise seen from outside
/// the wisp: the camera pass culls back faces, so a wisp wound the other way would show
/// its inside (about 98 % face out here; wound the other way, under 2 % would).
#[test]
fn rings_are_closed_and_face_outwards() {
    let curve = CurveParams::twist(0.01);
    let (v, idx, tris) = mesh(&straight(curve));
    // The last quad of each ring joins its last vertex back to the first.
    let quad = (RING - 1) * 6;
    assert_eq!(idx[quad], (RING - 1) as u32);
    assert_eq!(idx[quad + 1], 0, "ring closes on its first vertex");
    // Where the helix bends tighter than the wisp is thick, the inside of the bend folds
    // over itself (and lies inside the twist); everywhere else faces out.
    let point = |k: u32| Vec3::from_slice(&v[k as usize][..3]);
    let (mut out, mut all) = (0, 0);
    for t in idx.chunks_exact(3).filter(|t| t[0] != t[1]) {
        let [a, b, c] = [t[0], t[1], t[2]].map(point);
        let outward = Vec3::from_slice(&v[t[0] as usize][4..7]);
        out += ((b - a).cross(c - a).dot(outward) > 0.0) as u32;
        all += 1;
    }
    assert!(
        out as f32 > 0.95 * all as f32,
        "only {out} of {all} triangles face out of their wisps"
    );
    // Every ring's vertices lie at the wisp radius from its centre.
    let c = centres(&v, 2);
    for (r, ring) in v[..RING * 5].chunks(RING).enumerate() {
        for p in ring {
            let d = Vec3::new(p[0], p[1], p[2]).distance(c[0][r]);
            assert!((d - curve.wisp_radius).abs() < 1e-5, "ring {r}: {d}");
        }
    }
    assert!(tris.unwrap() > 0);
}

/// The six- and four-sided wisps the camera draws where wisps are small: the same
/// centreline as the eight-sided ones, rings as wide on average over their turns, closed and
/// facing out. A regular N-gon of circumradius R is on average 2R·N·sin(π/N)/π wide, so N
/// sides match eight at R = r·8·sin(π/8)/(N·sin(π/N)): about 1.021 r for six, 1.082 r for
/// four.
#[test]
fn smaller_rings_follow_the_eight_sided_ones_and_are_as_wide() {
    let curve = CurveParams::twist(0.01);
    let style = straight(curve);
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&style).unwrap();
    let (v8, _) = renderer.braid_mesh(&scene).unwrap().unwrap();
    let pi = std::f32::consts::PI;
    let point = |p: &[f32; 12]| Vec3::new(p[0], p[1], p[2]);
    for (sides, widen) in [(BRAID_RING_SMALL, 1.021), (BRAID_RING_TINY, 1.082)] {
        let (vn, idx) = renderer.small_braid_mesh(&scene, sides).unwrap().unwrap();
        let n = sides as usize;
        assert_eq!(
            vn.len() / n,
            v8.len() / RING,
            "a {n}-sided ring for every eight-sided one"
        );
        let want = curve.wisp_radius * 8.0 * (pi / 8.0).sin() / (n as f32 * (pi / n as f32).sin());
        assert!(
            (want / curve.wisp_radius - widen).abs() < 0.001,
            "{n} sides: {want}"
        );
        for (r, (ring, eight)) in vn.chunks(n).zip(v8.chunks(RING)).enumerate() {
            let c = ring.iter().map(point).sum::<Vec3>() / n as f32;
            let c8 = eight.iter().map(point).sum::<Vec3>() / RING as f32;
            assert!(
                c.distance(c8) < 1e-5,
                "{n} sides, ring {r}: centres {c} and {c8}"
            );
            // The first rings, before the end tapers.
            for p in ring.iter().filter(|_| r < 5) {
                let d = point(p).distance(c);
                assert!(
                    (d - want).abs() < 1e-5,
                    "{n} sides, ring {r}: {d} against {want}"
                );
            }
        }
        // The first ring's last quad closes it; most triangles face out.
        let quad = (n - 1) * 6;
        assert_eq!(idx[quad..quad + 2], [(n - 1) as u32, 0]);
        let facing_out = idx
            .chunks_exact(3)
            .filter(|t| {
                let [a, b, c] = [t[0], t[1], t[2]].map(|k| point(&vn[k as usize]));
                // Out of the wisp: its corners' normals together (one corner's is 45°
                // off its faces on a square).
                let outward: Vec3 = t
                    .iter()
                    .map(|&k| Vec3::from_slice(&vn[k as usize][4..7]))
                    .sum();
                (b - a).cross(c - a).dot(outward) > 0.0
            })
            .count();
        let all = idx.len() / 3;
        assert!(
            facing_out as f32 > 0.95 * all as f32,
            "{n} sides: {facing_out} of {all} triangles face out"
        );
    }
    common::finish(&gpu, (scene, renderer));
}

/// Into the light's maps a wisp a couple of map cells across is drawn as a ribbon facing
/// the light, as wide as the wisp is on average: each wisp of a straight sealed twist, 5 mm
/// across (2 cells of two 1.25 mm texels at 512), 0.2 m long, lying slantwise across the
/// map and lit from straight above, covers in the last slice, at the opacity 2 a wisp
/// carries for both its walls, its length times the mean width of its eight-sided ring,
/// 2 r · 8 sin(π/8)/π (the sealed tip rounds off 0.3 % of it). Its four-sided ring alone
/// would cast 1.53 r to 2.16 r, by how it happens to turn.
#[test]
fn the_lights_ribbons_cast_a_wisps_mean_width() {
    let r = 0.0025;
    let curve = CurveParams {
        kind: CurveKind::Twist,
        // About the least the style allows: the centre winds 0.25 mm about the spine.
        r: 0.00025,
        k: 0.01,
        f: 1.0,
        wisps: 2,
        wisp_radius: r,
        taper_start: 0.9,
        end: afrohair::model::braids::EndStyle::Sealed,
    };
    let mut style = preset("bald").unwrap();
    style.remove_form("braids");
    let spine = vec![Vec3::new(-0.08, 0.2, -0.06), Vec3::new(0.08, 0.2, 0.06)];
    style.add(afrohair::render::scene::Hair::Braids(BraidHair {
        layout: Layout::Free(vec![spine]),
        curve,
        cap: false,
        accessories: Vec::new(),
    }));
    style.look.lights = vec![afrohair::render::scene::Light {
        direction: Vec3::Y,
        point: false,
        color: Vec3::ONE,
    }];
    style.shadows.mode = afrohair::render::scene::ShadowMode::Osm;
    style.shadows.resolution = 512;
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&style).unwrap();
    let slices = renderer.opacity_slices(&scene).unwrap();
    let texel = 2.0 * afrohair::render::uniforms::LIGHT_RADIUS / 512.0;
    // Each of the two wisps adds opacity 2 where it covers the map.
    let covered: f32 = slices.last().unwrap().iter().sum::<f32>() / 4.0 * texel * texel;
    let pi = std::f32::consts::PI;
    let want = 0.2 * 2.0 * r * 8.0 * (pi / 8.0).sin() / pi;
    assert!(
        (covered / want - 1.0).abs() < 0.03,
        "the wisp's shadow covers {:.1} mm², its mean width {:.1}",
        covered * 1e6,
        want * 1e6
    );
    common::finish(&gpu, (scene, renderer));
}

/// The light's slices of box braids at 512² (their wisps 1.9 map cells across, drawn as
/// ribbons) are the same splatted by compute as rasterized: in every slice the same
/// opacity in all (within 0.1 %), and texel by texel within what the rasterized maps' own
/// half-float sums round off (0.5 % of a texel's opacity, and 1/32). Texels on a ribbon's
/// edge may fall either way, so a few (under 0.5 %) differ by up to one wisp's opacity.
#[test]
fn the_splat_puts_the_braids_ribbons_where_the_rasterizer_does() {
    use afrohair::render::forms::BraidLayer;
    let mut style = preset("braids").unwrap();
    style.shadows.mode = afrohair::render::scene::ShadowMode::Osm;
    style.shadows.resolution = 512;
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&style).unwrap();
    let cell_m = afrohair::render::uniforms::light_cell_m(512);
    let layer = scene.layers_of::<BraidLayer>().next().unwrap();
    assert!(
        afrohair::render::forms::braids::splat::splats(&layer.buffers, cell_m),
        "box braids at 512² go into the slices by the splat"
    );
    let splat = renderer.opacity_slices_by(&scene, true).unwrap();
    let raster = renderer.opacity_slices_by(&scene, false).unwrap();
    assert_eq!(splat.len(), raster.len());
    for (k, (s, r)) in splat.iter().zip(&raster).enumerate() {
        let (ts, tr) = (s.iter().sum::<f32>(), r.iter().sum::<f32>());
        assert!(
            (ts - tr).abs() <= 0.001 * tr,
            "slice {k}: {ts:.1} splatted against {tr:.1} rasterized"
        );
        let off = s
            .iter()
            .zip(r)
            .filter(|(a, b)| (*a - *b).abs() > 1.0 / 32.0 + 0.005 * b.abs())
            .count();
        assert!(
            off * 200 < s.len(),
            "slice {k}: {off} of {} texels differ",
            s.len()
        );
    }
    let last: f32 = raster.last().unwrap().iter().sum();
    assert!(last > 1000.0, "the last slice holds all the braids: {last}");
    common::finish(&gpu, (scene, renderer));
}

/// Bytes the frames' braid extrusion has written so far.
fn extruded_bytes(scene: &afrohair::render::PreparedScene) -> u64 {
    let written = scene.bytes_written();
    written
        .iter()
        .find(|(n, _)| *n == "braid extrusion")
        .unwrap()
        .1
}

/// A frame extrudes only the meshes it draws: cornrows at 320×180, drawn with four sides by
/// the camera and the light, write the four-sided rings alone (48 bytes a vertex). Closing
/// in to where the camera draws eight sides extrudes those then, vertices and triangles,
/// and the image is the one a fresh scene renders there.
#[test]
fn frames_extrude_only_the_meshes_they_draw_and_what_a_closer_view_adds() {
    use afrohair::render::RenderSettings;
    let style = preset("cornrows").unwrap();
    let (gpu, mut renderer) = common::renderer();
    let scene = renderer.prepare(&style).unwrap();
    renderer
        .render(&scene, &RenderSettings::new(320, 180, style.camera))
        .unwrap();
    let far = extruded_bytes(&scene);
    let close = afrohair::render::Camera {
        distance: 0.5,
        ..style.camera
    };
    let near = RenderSettings::new(960, 540, close);
    let closer = renderer.render(&scene, &near).unwrap().image;
    let both = extruded_bytes(&scene);

    let fresh_scene = renderer.prepare(&style).unwrap();
    let fresh = renderer.render(&fresh_scene, &near).unwrap().image;
    assert!(
        closer == fresh,
        "the closer view, topped up, against a fresh scene's"
    );

    let (v8, i8) = renderer.braid_mesh(&scene).unwrap().unwrap();
    let (v4, _) = renderer
        .small_braid_mesh(&scene, BRAID_RING_TINY)
        .unwrap()
        .unwrap();
    assert_eq!(far, 48 * v4.len() as u64, "the far frame: four sides only");
    assert_eq!(
        both,
        far + 48 * v8.len() as u64 + 4 * i8.len() as u64,
        "the close frame adds the eight-sided wisps"
    );
    common::finish(&gpu, (fresh_scene, scene, renderer));
}

#[test]
fn cornrows_lie_on_the_scalp_and_box_braids_stay_out_of_the_head() {
    let (gpu, renderer) = common::renderer();
    let style = preset("cornrows").unwrap();
    let curve = style.first::<BraidHair>().unwrap().curve;
    let scene = renderer.prepare(&style).unwrap();
    let (v, _) = renderer.braid_mesh(&scene).unwrap().unwrap();
    // The default head's body: the bust's distance field.
    let head = &scene.head.body;
    let reach = curve.r / curve.f + 2.0 * curve.wisp_radius + curve.r;
    for p in &v {
        let d = head.sdf(Vec3::new(p[0], p[1], p[2]));
        assert!(
            d < reach + 0.002,
            "a cornrow vertex is {d} m off the scalp (reach {reach})"
        );
        // Pressed onto the scalp: the wisps' undersides dip about 2 mm into it, and the
        // bust's field is good to about a millimetre.
        assert!(
            d > -0.003,
            "a cornrow vertex at {p:?} is {d} m inside the head"
        );
    }
    let braids = renderer.prepare(&preset("braids").unwrap()).unwrap();
    let (v, _) = renderer.braid_mesh(&braids).unwrap().unwrap();
    // The bust ends at its cut; braids hanging past it are below the body, not in it.
    let bottom = scene
        .head
        .mesh
        .positions
        .iter()
        .map(|p| p.y)
        .fold(f32::MAX, f32::min);
    let inside = v
        .iter()
        .filter(|p| p[1] > bottom && head.sdf(Vec3::new(p[0], p[1], p[2])) < -0.001)
        .count();
    assert!(
        inside * 1000 < v.len(),
        "{inside} of {} box-braid vertices are inside the body",
        v.len()
    );
    common::finish(&gpu, (scene, braids, renderer));
}

fn render(name: &str) -> image::RgbaImage {
    let gpu = common::gpu();
    let style = preset(name).unwrap();
    let img = common::render(&gpu, &style, 320, 240, None);
    common::assert_clean(&gpu);
    img
}

#[test]
fn cornrows_golden() {
    common::check_golden("cornrows", &render("cornrows"));
}

#[test]
fn box_braids_golden() {
    common::check_golden("braids", &render("braids"));
}

#[test]
fn twists_golden() {
    common::check_golden("twists", &render("twists"));
}

#[test]
fn loose_ends_fray_into_separate_strands_only_at_the_tip() {
    use afrohair::model::braids::EndStyle;
    let curve = CurveParams {
        end: EndStyle::Loose,
        ..CurveParams::braid(0.01)
    };
    let (v, _, _) = mesh(&straight(curve));
    let per_wisp = v.len() / 3;
    for (i, p) in v[..per_wisp].iter().enumerate() {
        let t = (i / RING) as f32 / (per_wisp / RING - 1) as f32;
        let fray = p[11].fract();
        if t < 0.84 {
            assert_eq!(fray, 0.0, "sample at {t} frays");
        }
        if t > 0.95 {
            assert!(fray > 0.5, "tip at {t} frays only {fray}");
        }
    }
}

/// Background pixels between the hair's top and bottom edge, summed over the image's
/// columns: the gaps that show through the hair.
fn enclosed_background(img: &image::RgbaImage, background: [u8; 3]) -> usize {
    let bg = |x: u32, y: u32| {
        let p = img.get_pixel(x, y);
        (0..3).all(|c| (p[c] as i32 - background[c] as i32).abs() <= 6)
    };
    (0..img.width())
        .map(|x| {
            let hair: Vec<u32> = (0..img.height()).filter(|&y| !bg(x, y)).collect();
            match (hair.first(), hair.last()) {
                (Some(&a), Some(&b)) => (a..=b).filter(|&y| bg(x, y)).count(),
                _ => 0,
            }
        })
        .sum()
}

#[test]
fn loose_ends_show_their_strands_apart_in_the_image() {
    // The free braid's tip, close up from the side: a loose end's strands part (its
    // pipeline discards between them), a sealed end's wisps stay solid.
    use afrohair::model::braids::EndStyle;
    let gpu = common::gpu();
    let camera = afrohair::render::camera::Camera {
        yaw: 0.0,
        pitch: 0.0,
        distance: 0.06,
        fov: 30.0,
        target: Vec3::new(0.09, 0.3, 0.3),
    };
    let gaps = |end| {
        let style = straight(CurveParams {
            end,
            ..CurveParams::braid(0.01)
        });
        let img = common::render(&gpu, &style, 320, 240, Some(camera));
        let corner = img.get_pixel(0, 0);
        enclosed_background(&img, [corner[0], corner[1], corner[2]])
    };
    let (loose, sealed) = (gaps(EndStyle::Loose), gaps(EndStyle::Sealed));
    eprintln!("loose {loose} sealed {sealed}");
    common::assert_clean(&gpu);
    assert!(
        loose > 10 * sealed.max(50),
        "loose {loose}, sealed {sealed}"
    );
}

#[test]
fn jumbo_braids_golden() {
    common::check_golden("jumbo-braids", &render("jumbo-braids"));
}

#[test]
fn knotless_braids_golden() {
    common::check_golden("knotless-braids", &render("knotless-braids"));
}

#[test]
fn senegalese_twists_golden() {
    common::check_golden("senegalese-twists", &render("senegalese-twists"));
}

#[test]
fn locs_golden() {
    common::check_golden("locs", &render("locs"));
}

#[test]
fn starter_locs_render_short_and_clean() {
    // Rendered with validation on (render() asserts a clean log): the short locs stand on
    // the scalp, so the image has hair, and none of it below the chin.
    let img = render("starter-locs");
    assert!(common::brightness(&img) > 0);
}

/// A preset's hanging spines, with the body they hang over.
fn preset_spines(name: &str) -> (Vec<afrohair::model::braids::Spine>, f32, Vec3) {
    let style = preset(name).unwrap();
    let model = style.head_model().unwrap();
    let b = style.first::<BraidHair>().unwrap();
    let spines = afrohair::model::braids::spines(&*model.body, &model.scalp, &b.layout, &b.curve);
    let scale = model.head.scale;
    (spines, scale, model.head.cranium_center())
}

#[test]
fn only_braids_resting_off_the_scalp_hold_the_head_to_its_contact_limit() {
    // Rows, twists and knots laid on the scalp stay over its kept vertices; braids and locs
    // hanging down the back rest on the shoulders.
    let rests = |name: &str| {
        let style = preset(name).unwrap();
        let model = style.head_model().unwrap();
        let b = style.first::<BraidHair>().unwrap();
        let spines =
            afrohair::model::braids::spines(&*model.body, &model.scalp, &b.layout, &b.curve);
        let radius = b.curve.r + b.curve.wisp_radius;
        afrohair::model::braids::rests_off_scalp(&*model.body, &model.scalp, &spines, radius)
    };
    for name in ["cornrows", "cornrows-curved", "flat-twists"] {
        assert!(!rests(name), "{name}");
    }
    for name in ["braids", "locs", "jumbo-braids", "cornrows-tails"] {
        assert!(rests(name), "{name}");
    }
}

/// Arc length from the root to each point of a spine, and each point's width scale.
fn widths(s: &afrohair::model::braids::Spine) -> Vec<(f32, f32)> {
    let mut arc = 0.0;
    let mut out = Vec::new();
    for (k, p) in s.points.iter().enumerate() {
        if k > 0 {
            arc += p.truncate().distance(s.points[k - 1].truncate());
        }
        out.push((arc, p.w));
    }
    out
}

/// Knotless braids are fed in: each starts at `feed_in` of its width, with no knot, and is
/// whole 4 cm down. Box braids start whole.
#[test]
fn knotless_braids_start_thin_and_are_fed_in() {
    let (spines, ..) = preset_spines("knotless-braids");
    assert!(spines.len() >= 80, "{} knotless braids", spines.len());
    for s in &spines {
        let w = widths(s);
        assert!(
            (w[0].1 - 0.3).abs() < 1e-4,
            "the root is {} of the width",
            w[0].1
        );
        let after = w
            .iter()
            .find(|(a, _)| *a >= 0.04)
            .expect("a braid 4 cm long");
        assert!((after.1 - 1.0).abs() < 1e-4, "4 cm down: {}", after.1);
        // Widening all the way, never narrowing again on the way.
        let ramp: Vec<f32> = w
            .iter()
            .take_while(|(a, _)| *a <= 0.04)
            .map(|p| p.1)
            .collect();
        assert!(ramp.windows(2).all(|p| p[1] >= p[0] - 1e-6));
    }
    let (boxed, ..) = preset_spines("braids");
    assert!(boxed.iter().all(|s| s.points[0].w == 1.0));
}

/// Locs swell and thin along their length, each differently: the width scale ranges over at
/// least ±15 % along a loc, and no two locs follow the same profile.
#[test]
fn locs_vary_in_thickness_along_their_length() {
    let (spines, ..) = preset_spines("locs");
    assert!(
        (60..=120).contains(&spines.len()),
        "{} locs (the issue asks 60 to 120)",
        spines.len()
    );
    for s in &spines {
        let (lo, hi) = s.points.iter().fold((f32::MAX, f32::MIN), |(lo, hi), p| {
            (lo.min(p.w), hi.max(p.w))
        });
        assert!(
            lo <= 0.85 && hi >= 1.15,
            "a loc's width ranges {lo}..{hi} only"
        );
        assert!(lo > 0.5, "a loc thins to {lo}");
    }
    let profile = |s: &afrohair::model::braids::Spine| s.points[20].w;
    assert!(
        (profile(&spines[0]) - profile(&spines[1])).abs() > 1e-3,
        "two locs swell alike"
    );
}

/// No hanging braid falls over the face: between the brow and the chin and within 4 cm of
/// the midline, no spine point lies 3 cm or more in front of the cranium's centre (the front
/// braids are swept back over the scalp first). Below the chin they may hang over the chest.
#[test]
fn hanging_braids_leave_the_face_clear() {
    for name in [
        "braids",
        "twists",
        "jumbo-braids",
        "knotless-braids",
        "locs",
    ] {
        let (spines, scale, c) = preset_spines(name);
        let (brow, chin) = (c.y - 0.01 * scale, c.y - 0.13 * scale);
        let face = |p: &glam::Vec4| {
            p.y < brow && p.y > chin && p.x.abs() < 0.04 * scale && p.z > c.z + 0.03 * scale
        };
        let over_face = spines
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| face(p))
            .count();
        let first = spines
            .iter()
            .enumerate()
            .flat_map(|(i, s)| s.points.iter().enumerate().map(move |(k, p)| (i, k, *p)))
            .find(|(_, _, p)| face(p));
        assert_eq!(
            over_face, 0,
            "{name}: {over_face} spine points over the face, first {first:?}"
        );
    }
}

/// Braids whose wisps would not fit one storage buffer are refused with the reason and
/// what to change, before anything is drawn (lavapipe's limit is 128 MB).
#[test]
fn too_many_braid_vertices_are_refused_with_the_reason() {
    let gpu = common::gpu();
    let text = "base = \"knotless-braids\"\n[braids]\nrows = 40\ncolumns = 50\nlength_cm = 150\n";
    let style = afrohair::style::file::parse(text, "huge.toml").unwrap();
    let err = match afrohair::render::PreparedScene::new(&gpu, &style) {
        Ok(_) => panic!("the braids were accepted"),
        Err(e) => e.to_string(),
    };
    assert!(err.contains("largest storage buffer"), "{err}");
    assert!(err.contains("fewer rows or columns"), "{err}");
    common::assert_clean(&gpu);
}

#[test]
fn bantu_knots_golden() {
    common::check_golden("bantu-knots", &render("bantu-knots"));
}

#[test]
fn flat_twists_golden() {
    common::check_golden("flat-twists", &render("flat-twists"));
}

/// Bantu knots sit on the scalp: 8 to 16 of them, each spine starting on its part (half a
/// twist's thickness off the head), never inside the head, and coiling up into a cone at
/// least 1.5 cm tall that draws in towards its top.
#[test]
fn bantu_knots_lie_on_the_scalp() {
    let style = preset("bantu-knots").unwrap();
    let model = style.head_model().unwrap();
    let b = style.first::<BraidHair>().unwrap();
    let spines = afrohair::model::braids::spines(&*model.body, &model.scalp, &b.layout, &b.curve);
    assert!((8..=16).contains(&spines.len()), "{} knots", spines.len());
    let thickness = 2.0 * (b.curve.r + b.curve.wisp_radius);
    let body = &*model.body;
    for (i, s) in spines.iter().enumerate() {
        let base = s.points[0].truncate();
        let on = body.sdf(base);
        assert!(
            (on - 0.5 * thickness).abs() < 0.003,
            "knot {i} starts {on} m off the head"
        );
        let deepest = s
            .points
            .iter()
            .map(|p| body.sdf(p.truncate()))
            .fold(f32::MAX, f32::min);
        assert!(
            deepest > -0.001,
            "knot {i} runs {deepest} m inside the head"
        );
        let top = s.points.last().unwrap().truncate();
        let height = (top - base).dot(s.hint);
        assert!(height >= 0.015, "knot {i} is {height} m tall");
        // Drawn in: the top lies nearer the part's axis than the base's rim does.
        let off_axis = |p: Vec3| {
            let d = p - base;
            (d - s.hint * d.dot(s.hint)).length()
        };
        let rim = s
            .points
            .iter()
            .map(|p| off_axis(p.truncate()))
            .fold(0.0, f32::max);
        let inward = off_axis(top) / rim;
        assert!(
            inward < 0.6,
            "knot {i} is not a cone: its top is {inward} of the rim out"
        );
    }
}

#[test]
fn finger_coils_golden() {
    common::check_golden("finger-coils", &render("finger-coils"));
}

/// Finger coils are springs: 150 or more of them, each spine winding round its axis, so it
/// runs 1.7 or more times as far as from its root to its tip; twists hang straight.
#[test]
fn finger_coils_wind_round_their_axis() {
    let path_over_chord = |s: &afrohair::model::braids::Spine| {
        let path: f32 = s
            .points
            .windows(2)
            .map(|w| w[0].truncate().distance(w[1].truncate()))
            .sum();
        let chord = s.points[0]
            .truncate()
            .distance(s.points.last().unwrap().truncate());
        path / chord.max(1e-6)
    };
    let (coils, ..) = preset_spines("finger-coils");
    assert!(coils.len() >= 150, "{} finger coils", coils.len());
    for s in &coils {
        let ratio = path_over_chord(s);
        assert!(ratio >= 1.7, "a coil runs {ratio}× its chord");
    }
    // The twists' paths bend (the front ones are swept back first), but most run nearly
    // straight from root to tip.
    let (twists, ..) = preset_spines("twists");
    let mut ratios: Vec<f32> = twists.iter().map(path_over_chord).collect();
    ratios.sort_by(f32::total_cmp);
    let median = ratios[ratios.len() / 2];
    assert!(
        median < 1.2,
        "the twists' median path is {median}× its chord"
    );
}

/// Locs are fuzzy: their strays start just inside a loc's surface and stand out of it, as
/// many as `fuzz` per cm asks (up to the cap), a third or so at the roots.
#[test]
fn locs_fuzz_stands_out_of_their_surface() {
    use afrohair::model::frizz::{loc_strays, MAX_LOC_STRAYS};
    use afrohair::shared::STRAND_POINTS;
    let style = preset("locs").unwrap();
    let b = style.first::<BraidHair>().unwrap();
    let Layout::Hanging(h) = &b.layout else {
        panic!("locs hang")
    };
    let (spines, ..) = preset_spines("locs");
    let radius = b.curve.r + b.curve.wisp_radius;
    let points = loc_strays(&spines, radius, h.fuzz, 1);
    let n = STRAND_POINTS as usize;
    let count = points.len() / n;
    let total_cm: f32 = spines
        .iter()
        .map(|s| {
            s.points
                .windows(2)
                .map(|w| w[0].truncate().distance(w[1].truncate()))
                .sum::<f32>()
        })
        .sum::<f32>()
        * 100.0;
    let wanted = ((h.fuzz * total_cm).round() as u32).min(MAX_LOC_STRAYS) as usize;
    assert_eq!(count, wanted);
    assert!(count >= 5000, "{count} strays");
    let nearest = |p: Vec3| {
        spines
            .iter()
            .flat_map(|s| s.points.iter())
            .map(|q| (q.truncate().distance(p), q.truncate()))
            .fold((f32::MAX, Vec3::ZERO), |a, b| if b.0 < a.0 { b } else { a })
    };
    let (mut at_root, mut out) = (0, 0);
    for stray in points.chunks(n).step_by(97) {
        let (first, last) = (stray[0].truncate(), stray[n - 1].truncate());
        let (d0, spine) = nearest(first);
        assert!(d0 <= 1.3 * radius, "a stray starts {d0} m from its loc");
        // Out of their own loc; one pointing at a neighbouring loc may end nearer it.
        out += (last.distance(spine) > d0 + 0.001) as usize;
        let root = spines
            .iter()
            .any(|s| s.points[0].truncate().distance(first) < 0.045);
        at_root += root as usize;
    }
    let sampled = points.chunks(n).step_by(97).count();
    assert!(
        4 * at_root >= sampled,
        "{at_root} of {sampled} strays at the roots"
    );
    assert!(
        10 * out >= 9 * sampled,
        "only {out} of {sampled} strays stand out"
    );
}
