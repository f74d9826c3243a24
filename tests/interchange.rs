//! Interchange: `.hair` files by the published layout, strands exported and imported back,
//! OBJ meshes of every form.

mod common;

use afrohair::interchange::export::{export, strands_of, write_files, Format};
use afrohair::interchange::scene::{gather, PartKind, EXPORT_SHELLS};
use afrohair::model::hair_file::{HairModel, HEADER_BYTES};
use afrohair::render::forms::imported::ImportedHair;
use afrohair::render::forms::straight::StraightHair;
use afrohair::render::scene::{Hair, HairLayer};
use afrohair::render::Renderer;
use afrohair::style::preset;
use glam::Vec3;

/// A scratch directory, removed when the result is dropped.
fn tmp(name: &str) -> common::Scratch {
    common::Scratch::new(&format!("interchange-{name}"), "")
}

fn sample() -> HairModel {
    HairModel {
        strands: vec![
            vec![
                Vec3::ZERO,
                Vec3::new(0.0, -1.0, 0.0),
                Vec3::new(0.5, -2.0, 0.0),
            ],
            vec![Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, -1.5, 0.25)],
        ],
        thickness: vec![vec![0.1, 0.08, 0.02], vec![0.1, 0.05]],
        color: vec![vec![Vec3::X; 3], vec![Vec3::Y; 2]],
        default_thickness: 0.1,
        default_color: Vec3::new(0.1, 0.2, 0.3),
        info: "test model".into(),
    }
}

#[test]
fn hair_file_header_follows_the_published_layout() {
    let bytes = sample().to_bytes().unwrap();
    // Header, 2 segment counts, 5 points, 5 thicknesses, 5 colours.
    assert_eq!(bytes.len(), 128 + 2 * 2 + 5 * 12 + 5 * 4 + 5 * 12);
    assert_eq!(HEADER_BYTES, 128);
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap());
    let f32_at = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap());
    assert_eq!(&bytes[0..4], b"HAIR");
    assert_eq!(u32_at(4), 2, "strand count");
    assert_eq!(u32_at(8), 5, "point count");
    assert_eq!(
        u32_at(12),
        1 | 2 | 4 | 16,
        "segments, points, thickness and colour arrays"
    );
    assert_eq!(u32_at(16), 2, "default segments");
    assert_eq!(f32_at(20), 0.1, "default thickness");
    assert_eq!(
        f32_at(24),
        0.0,
        "default transparency: 0 is opaque in the format"
    );
    assert_eq!([f32_at(28), f32_at(32), f32_at(36)], [0.1, 0.2, 0.3]);
    assert_eq!(&bytes[40..50], b"test model");
    assert_eq!(bytes[50], 0, "information is NUL-terminated");
    // Segment counts (points − 1), then the first point of the second strand.
    assert_eq!(u16::from_le_bytes([bytes[128], bytes[129]]), 2);
    assert_eq!(u16::from_le_bytes([bytes[130], bytes[131]]), 1);
    assert_eq!(f32_at(132 + 3 * 12), 1.0);
}

#[test]
fn hair_files_round_trip() {
    let m = sample();
    let back = HairModel::from_bytes(&m.to_bytes().unwrap(), "x.hair").unwrap();
    assert_eq!(back, m);
}

#[test]
fn malformed_hair_files_are_refused_with_the_reason() {
    let good = sample().to_bytes().unwrap();
    let e = |b: &[u8]| {
        HairModel::from_bytes(b, "bad.hair")
            .unwrap_err()
            .to_string()
    };
    assert!(e(&good[..100]).contains("shorter than the 128-byte header"));
    let mut magic = good.clone();
    magic[0] = b'X';
    assert!(e(&magic).contains("does not start with \"HAIR\""));
    assert!(e(&good[..good.len() - 4]).contains("announces 2 strands and 5 points"));
    let mut counts = good.clone();
    counts[8] = 6;
    let msg = e(&counts);
    assert!(msg.starts_with("bad.hair:"), "{msg}");
    // No segment array, and a strand count that would not fit in memory.
    let mut huge = good.clone();
    huge[12] = 2 | 4 | 16;
    huge[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(
        e(&huge).contains("are not the header's 5 points"),
        "{}",
        e(&huge)
    );
    let mut nan = good;
    nan[132..136].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(e(&nan).contains("not a finite number"));
}

#[test]
fn exported_strands_import_back_to_the_same_picture() {
    let gpu = common::gpu();
    let straight = preset("straight").unwrap();
    let width = straight.first::<StraightHair>().unwrap().width;
    let renderer = Renderer::new(&gpu).unwrap();
    let scene = renderer.prepare(&straight).unwrap();
    let model = strands_of(&renderer.expand_and_read(&scene).unwrap(), width);
    assert_eq!(model.strands.len(), 2720);
    drop(scene);
    drop(renderer);
    let dir = tmp("roundtrip");
    let file = dir.join("straight.hair");
    std::fs::write(&file, model.to_bytes().unwrap()).unwrap();

    let mut imported = preset("bald").unwrap();
    imported.look.scalp_tint = straight.look.scalp_tint;
    imported
        .layers
        .push(HairLayer::new(Hair::Imported(ImportedHair {
            file,
            scale: 1.0,
            z_up: false,
            offset: Vec3::ZERO,
            width,
            every: 1,
        })));
    imported.camera = straight.camera;
    let a = common::render(&gpu, &straight, 200, 150, None);
    let b = common::render(&gpu, &imported, 200, 150, None);
    let bald = common::render(&gpu, &preset("bald").unwrap(), 200, 150, None);
    common::assert_clean(&gpu);
    let hair = common::differing(&a, &bald, 60);
    let changed = common::differing(&a, &b, 60);
    assert!(hair > 2500, "the straight style covers {hair} pixels");
    // Resampling by arc length moves points a little; the picture stays the same hair.
    assert!(changed * 8 < hair, "{changed} of {hair} hair pixels differ");
}

/// Exports `style` in `formats` into a fresh folder; returns it and the files' names.
fn export_style(
    name: &str,
    formats: &[Format],
) -> (
    common::Scratch,
    Vec<String>,
    afrohair::interchange::scene::ExportScene,
) {
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&preset(name).unwrap()).unwrap();
    let dir = tmp(&format!("export-{name}"));
    let gathered = gather(&renderer, &scene, &mut |_| {}).unwrap();
    let written = write_files(&gathered, &dir, formats, &mut |_| {}).unwrap();
    let names = written
        .iter()
        .map(|(p, _)| p.strip_prefix(&dir).unwrap().to_string_lossy().into_owned())
        .collect();
    common::finish(&gpu, (scene, renderer));
    (dir, names, gathered)
}

#[test]
fn export_writes_strands_wisps_caps_and_head() {
    let (dir, names, gathered) = export_style("fringe-braids", &[Format::Hair, Format::Obj]);
    assert_eq!(
        names,
        [
            "strands.hair",
            "strands.obj",
            "head.obj",
            "braids.obj",
            "cap.obj"
        ]
    );
    let hair = HairModel::load(&dir.join("strands.hair")).unwrap();
    assert_eq!(hair.strands.len(), 2720);
    // Strands as two-point segments: Blender 3.4's OBJ reader keeps only two points of a
    // longer `l`, so every `l` has exactly two, and there is one per segment.
    let obj = std::fs::read_to_string(dir.join("strands.obj")).unwrap();
    let lines: Vec<&str> = obj.lines().filter(|l| l.starts_with("l ")).collect();
    assert_eq!(lines.len(), hair.point_count() - hair.strands.len());
    assert!(lines.iter().all(|l| l.split_whitespace().count() == 3));
    // The first strand's first segment joins its first two points, the second strand's
    // starts after the first strand's 32 points.
    assert_eq!(lines[0], "l 1 2");
    assert_eq!(lines[31], "l 33 34");
    // Every fringe strand is rooted on the front of the head (+z), above the ends of the
    // sideburns (the bust's hairline reaches 3 cm below its eyes, at y = -0.018 m).
    for s in &hair.strands {
        assert!(s[0].z > 0.0 && s[0].y > -0.048, "a root at {:?}", s[0]);
    }
    let braids = std::fs::read_to_string(dir.join("braids.obj")).unwrap();
    let faces = braids.lines().filter(|l| l.starts_with("f ")).count();
    let wisps = gathered
        .parts
        .iter()
        .find(|p| p.kind == PartKind::Braids)
        .unwrap();
    assert_eq!(faces, wisps.mesh.indices.len() / 3);
    let cap = std::fs::read_to_string(dir.join("cap.obj")).unwrap();
    assert!(cap.lines().filter(|l| l.starts_with("f ")).count() > 1000);
}

/// A `.glb` read and validated by the `gltf` crate: each named node's triangle count, and
/// its material's name, base colour and alpha mode.
fn read_glb(path: &std::path::Path) -> Vec<(String, usize, String, [f32; 4], bool)> {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[0..4], b"glTF");
    let g = gltf::Gltf::from_slice(&bytes).expect("a valid glTF binary");
    let blob = g.blob.as_deref().expect("a binary chunk");
    let mut out = Vec::new();
    for node in g.nodes() {
        let Some(mesh) = node.mesh() else { continue };
        let mut triangles = 0;
        for p in mesh.primitives() {
            assert_eq!(p.mode(), gltf::mesh::Mode::Triangles);
            let reader = p.reader(|_| Some(blob));
            let points: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            assert!(indices.iter().all(|&i| (i as usize) < points.len()));
            // Everything lies about the head: within a metre of its centre.
            assert!(points.iter().all(|p| p.iter().all(|c| c.abs() < 1.0)));
            let normals = reader.read_normals().unwrap().count();
            assert_eq!(
                normals,
                points.len(),
                "{}: a normal per point",
                node.name().unwrap()
            );
            triangles += indices.len() / 3;
        }
        let m = mesh.primitives().next().unwrap().material();
        let blend = m.alpha_mode() == gltf::material::AlphaMode::Blend;
        let color = m.pbr_metallic_roughness().base_color_factor();
        let name = node.name().unwrap().to_string();
        out.push((name, triangles, m.name().unwrap().to_string(), color, blend));
    }
    out
}

#[test]
fn glb_export_holds_every_mesh_with_materials_named_by_layer() {
    // Braids with beads and cuffs, over a cap.
    let (dir, names, gathered) = export_style("fulani-braids", &[Format::Glb]);
    assert_eq!(names, ["meshes.glb"]);
    let nodes = read_glb(&dir.join("meshes.glb"));
    assert_eq!(nodes.len(), gathered.parts.len());
    for (part, (name, triangles, _, _, blend)) in gathered.parts.iter().zip(&nodes) {
        assert_eq!(*name, part.name);
        assert_eq!(*triangles, part.mesh.indices.len() / 3, "{name}");
        assert!(!blend);
    }
    let style = preset("fulani-braids").unwrap();
    let layer = &style.layers[0].name;
    let find = |what: &str| {
        let what = what.to_string();
        nodes
            .iter()
            .filter(move |n| n.0.starts_with(&what))
            .collect::<Vec<_>>()
            .into_iter()
    };
    assert_eq!(find("head").count(), 1);
    assert_eq!(find(&format!("{layer}/braids")).count(), 1);
    assert_eq!(find(&format!("{layer}/cap")).count(), 1);
    // Wooden and ivory beads and gold cuffs, each its colour.
    assert!(find(&format!("{layer}/beads")).count() >= 2);
    let metal: Vec<_> = find(&format!("{layer}/metal")).collect();
    assert!(!metal.is_empty());
    let gold = metal[0].3;
    assert!(
        gold[0] > gold[2] && gold[1] > gold[2],
        "gold is yellow: {gold:?}"
    );
    // The hair and skin colours are the style's.
    let hair = style.look.hair_color;
    let braids = find(&format!("{layer}/braids")).next().unwrap();
    assert_eq!(braids.3, [hair.x, hair.y, hair.z, 1.0]);
    let skin = style.look.skin_color;
    assert_eq!(
        find("head").next().unwrap().3,
        [skin.x, skin.y, skin.z, 1.0]
    );

    // Curly hair: its shells, blended, each with its own texture.
    let (dir, _, gathered) = export_style("curly", &[Format::Glb]);
    let nodes = read_glb(&dir.join("meshes.glb"));
    let shells: Vec<_> = nodes.iter().filter(|n| n.4).collect();
    assert_eq!(shells.len() as u32, EXPORT_SHELLS);
    let bytes = std::fs::read(dir.join("meshes.glb")).unwrap();
    let g = gltf::Gltf::from_slice(&bytes).unwrap();
    assert_eq!(g.textures().count() as u32, EXPORT_SHELLS);
    // The outer shells lie further out than the inner: the first point of each rises.
    let shell_parts: Vec<_> = gathered
        .parts
        .iter()
        .filter(|p| p.kind == PartKind::Shell)
        .collect();
    let centre = shell_parts[0].mesh.positions.iter().copied().sum::<Vec3>()
        / shell_parts[0].mesh.positions.len() as f32;
    let reach = |i: usize| {
        let m = &shell_parts[i].mesh;
        m.positions.iter().map(|p| p.distance(centre)).sum::<f32>() / m.positions.len() as f32
    };
    assert!(reach(EXPORT_SHELLS as usize - 1) > reach(0) + 0.005);
}

#[test]
fn a_missing_or_broken_hair_file_is_an_error_that_names_it() {
    let (gpu, renderer) = common::renderer();
    let mut style = preset("bald").unwrap();
    let dir = tmp("missing");
    let hair = |file: std::path::PathBuf| {
        Hair::Imported(ImportedHair {
            file,
            scale: 0.01,
            z_up: true,
            offset: Vec3::ZERO,
            width: 0.0002,
            every: 1,
        })
    };
    style
        .layers
        .push(HairLayer::new(hair(dir.join("nowhere.hair"))));
    let e = refusal(&renderer, &style);
    assert!(e.contains("nowhere.hair"), "{e}");
    std::fs::write(dir.join("broken.hair"), b"HAIR but far too short").unwrap();
    style.layers[0] = HairLayer::new(hair(dir.join("broken.hair")));
    let e = refusal(&renderer, &style);
    assert!(
        e.contains("broken.hair") && e.contains("128-byte header"),
        "{e}"
    );
    drop(renderer);
    common::assert_clean(&gpu);
}

/// The built-in head exported as OBJ (texture coordinates = scalp coordinates).
fn exported_head(dir: &std::path::Path) -> std::path::PathBuf {
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&preset("bald").unwrap()).unwrap();
    export(&renderer, &scene, dir, &[Format::Obj], &mut |_| {}).unwrap();
    common::finish(&gpu, (scene, renderer));
    dir.join("head.obj")
}

fn obj_head(
    obj: std::path::PathBuf,
    mask: Option<std::path::PathBuf>,
) -> afrohair::model::obj_head::HeadMesh {
    afrohair::model::obj_head::HeadMesh {
        obj: afrohair::model::obj_head::ObjSource::File(obj),
        mask,
        scale: 1.0,
        offset: Vec3::ZERO,
        z_up: false,
    }
}

#[test]
fn an_obj_head_renders_like_the_built_in_one() {
    let dir = tmp("objhead");
    let obj = exported_head(&dir);
    let gpu = common::gpu();
    let builtin = preset("straight").unwrap();
    let mut imported = builtin.clone();
    imported.head_mesh = Some(obj_head(obj, None));
    let a = common::render(&gpu, &builtin, 200, 150, None);
    let b = common::render(&gpu, &imported, 200, 150, None);
    common::assert_clean(&gpu);
    // The scalp map is rasterized from the mesh, not ray cast, so roots move by a fraction
    // of a millimetre and single strands shift by a pixel: compare 5×5 pixel means.
    let small = |img: &image::RgbaImage| {
        image::imageops::resize(img, 40, 30, image::imageops::FilterType::Triangle)
    };
    let (a, b) = (small(&a), small(&b));
    let differ = common::differing(&a, &b, 45);
    // Hair covers about 300 of the 1200 blocks; a misplaced scalp would change most.
    assert!(differ < 60, "{differ} of 1200 blocks differ");
}

#[test]
fn an_obj_heads_scalp_mask_decides_where_hair_grows() {
    let dir = tmp("objmask");
    let obj = exported_head(&dir);
    // White over the front half of the scalp (u < 0.45), inside the built-in hairline.
    let (w, h) = (128u32, 128u32);
    let mask = image::GrayImage::from_fn(w, h, |x, y| {
        let uv = glam::Vec2::new(
            (x as f32 + 0.5) / w as f32,
            1.0 - (y as f32 + 0.5) / h as f32,
        );
        let on = uv.x < 0.45 && afrohair::model::scalp::hairline_mask(uv) > 0.5;
        image::Luma([if on { 255 } else { 0 }])
    });
    let mask_path = dir.join("front.png");
    mask.save(&mask_path).unwrap();
    let mut style = preset("straight").unwrap();
    style.head_mesh = Some(obj_head(obj, Some(mask_path)));
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(&style).unwrap();
    let points = renderer.expand_and_read(&scene).unwrap();
    let centre = scene.head.head.scalp_center();
    let uvs: Vec<glam::Vec2> = points
        .chunks(afrohair::shared::STRAND_POINTS as usize)
        .filter_map(|s| afrohair::model::scalp::coordinates(s[0].truncate() - centre))
        .collect();
    assert!(uvs.len() > 2000, "{} strands", uvs.len());
    let worst = uvs.iter().map(|uv| uv.x).fold(0.0, f32::max);
    assert!(worst < 0.5, "a root at u = {worst}, behind the mask's edge");
    common::finish(&gpu, (scene, renderer));
}

#[test]
fn a_broken_obj_head_is_an_error_that_names_it() {
    let dir = tmp("objbad");
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nf 1 2 3\n").unwrap();
    let (gpu, renderer) = common::renderer();
    let mut style = preset("straight").unwrap();
    style.head_mesh = Some(obj_head(bad, None));
    let e = refusal(&renderer, &style);
    assert!(e.contains("bad.obj"), "{e}");
    style.head_mesh = Some(obj_head(dir.join("none.obj"), None));
    let e = refusal(&renderer, &style);
    assert!(e.contains("none.obj"), "{e}");
    common::finish(&gpu, renderer);
}

/// Why `renderer` refuses to prepare `style`.
fn refusal(renderer: &Renderer, style: &afrohair::render::scene::Scene) -> String {
    match renderer.prepare(style) {
        Ok(_) => panic!("the style was accepted"),
        Err(e) => e.to_string(),
    }
}
