//! Style files: what they set, and errors that name file, line, column and key.

use afrohair::model::curly::CurlyParams;
use afrohair::render::forms::braids::BraidHair;
use afrohair::render::forms::imported::ImportedHair;
use afrohair::render::forms::straight::StraightHair;
use afrohair::render::scene::IlluminationMode;
use afrohair::style::file::parse;

fn err(text: &str) -> String {
    parse(text, "my.toml").unwrap_err().to_string()
}

#[test]
fn the_example_file_sets_what_it_says() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/styles/relaxed-bob.toml");
    let style = afrohair::style::file::load(std::path::Path::new(path)).unwrap();
    assert_eq!(style.name, "relaxed-bob");
    assert_eq!(style.seed, 7);
    assert_eq!(style.camera.yaw, 150.0);
    assert_eq!(style.look.mode, IlluminationMode::Hair);
    assert_eq!(style.look.lights.len(), 2);
    let hair = style.first::<StraightHair>().unwrap().clone();
    assert_eq!(hair.strands, 4000);
    assert!((hair.comb.length - 0.2).abs() < 1e-6);
    assert_eq!(hair.deleted, vec![12]);
    assert!((hair.moves[0].offset.z + 0.02).abs() < 1e-6);
    // Dark brown from melanin: red above green above blue.
    let c = style.look.hair_color;
    assert!(c.x > c.y && c.y > c.z);
}

#[test]
fn illumination_table_overrides_the_base() {
    let s = parse(
        "[illumination]\nmode = \"kajiya-kay\"\nks = 0.5\nrho_transmit = 0.25\n",
        "x.toml",
    )
    .unwrap();
    assert_eq!(s.look.mode, IlluminationMode::KajiyaKay);
    assert_eq!(s.look.illumination.ks, 0.5);
    assert_eq!(s.look.illumination.rho_transmit, 0.25);
    assert_eq!(
        s.look.illumination.k, 4.7635,
        "unset keys keep the paper's default"
    );
}

#[test]
fn errors_name_the_place_and_what_is_allowed() {
    // (file, where the message starts, what it says)
    for (text, place, says) in [
        (
            "[illumination]\nkss = 0.3\n",
            "my.toml:2:1",
            &["unknown field `kss`", "did you mean `ks`?"][..],
        ),
        (
            "[camera]\nyaw = 10.0\npitch = 120.0\n",
            "my.toml:3:1",
            &["camera.pitch must be between -89 and 89"],
        ),
        (
            "[illumination]\nrho_reflect = nan\n",
            "my.toml:2:1",
            &["illumination.rho_reflect must be a finite number"],
        ),
        (
            "[straight]\nstrands = 0\n",
            "my.toml:2:1",
            &["straight.strands must be between 1 and"],
        ),
        ("[straight]\nstrands = -3\n", "my.toml:2:11", &[]),
        ("[camera\nyaw = 1\n", "my.toml:1:", &[]),
        (
            "base = \"mohawk\"\n",
            "my.toml",
            &["unknown style 'mohawk'"],
        ),
        (
            "[color]\nhair = \"green\"\n",
            "my.toml",
            &["color.hair: 'green' is not a named colour"],
        ),
        (
            "[[lights]]\ndirection = [0.0, 0.0, 0.0]\n",
            "my.toml",
            &["lights[0].direction must not be zero"],
        ),
        (
            "[curly]\ncoil = \"5z\"\n",
            "my.toml",
            &["curly.coil: '5z' is not a coil type; use 4a, 4b or 4c"],
        ),
        (
            "[curly]\nshells = 100\n",
            "my.toml:2:1",
            &["curly.shells must be between 1 and 64"],
        ),
        (
            "[curly]\ndensity = 1e9\n",
            "my.toml",
            &["curly.density must be between 1 and 1000"],
        ),
    ] {
        let e = err(text);
        assert!(e.starts_with(place), "{text:?}: {e}");
        for s in says {
            assert!(e.contains(s), "{text:?}: {e} lacks {s}");
        }
    }
}

#[test]
fn a_missing_file_is_an_error_not_a_panic() {
    let e = afrohair::style::file::load(std::path::Path::new("/no/such/style.toml")).unwrap_err();
    assert!(
        e.to_string().contains("cannot read /no/such/style.toml"),
        "{e}"
    );
}

#[test]
fn curly_table_sets_the_coils() {
    let s = parse("base = \"curly\"\n[curly]\ncoil = \"4a\"\nshells = 24\nshape = \"afro\"\nheight_mm = 30.0\n", "c.toml").unwrap();
    let c = *s.first::<CurlyParams>().unwrap();
    assert_eq!((c.coil_radius, c.pitch), (2.5, 6.0), "4a's measured coil");
    assert_eq!(c.shells, 24);
    assert_eq!(c.shape, afrohair::model::curly::CurlyShape::Afro);
    assert_eq!(c.height, 30.0);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/styles/short-4b.toml");
    let s = afrohair::style::file::load(std::path::Path::new(path)).unwrap();
    assert_eq!(s.first::<CurlyParams>().unwrap().shells, 20);
}

#[test]
fn braids_table_sets_layout_and_curve() {
    use afrohair::model::braids::{Cornrows, CurveKind, EndStyle, Layout};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/styles/feed-in-cornrows.toml");
    let s = afrohair::style::file::load(std::path::Path::new(path)).unwrap();
    let b = s.first::<BraidHair>().unwrap().clone();
    assert_eq!(
        b.layout,
        Layout::Cornrows(Cornrows {
            rows: 12,
            wave: -0.05,
            feed_in: 0.3,
            tail: 0.12,
            pattern: afrohair::model::braids::RowPattern::Back,
        })
    );
    assert_eq!(b.curve.kind, CurveKind::Braid);
    assert_eq!(b.curve.end, EndStyle::Tapered);
    assert!((b.curve.r - 0.003).abs() < 1e-6, "r follows the width");
    let s = parse("base = \"bald\"\n[braids]\nlayout = \"free\"\ncurve = \"twist\"\nspines = [[[0.0, 0.1, 0.0], [0.0, 0.12, -0.05]]]\n", "f.toml").unwrap();
    assert!(
        matches!(s.first::<BraidHair>().unwrap().clone().layout, Layout::Free(ref v) if v.len() == 1)
    );
    let e = err("[braids]\nlayout = \"dreads\"\n");
    assert!(
        e.contains("braids.layout: 'dreads' is not a layout; use cornrows, hanging, knots or free"),
        "{e}"
    );
    let e = err("base = \"braids\"\n[braids]\nrows = 0\n");
    assert!(e.contains("braids.rows"), "{e}");
    let e = err("base = \"braids\"\n[braids]\nwisps = 1\n");
    assert!(
        e.contains("my.toml:3:1") && e.contains("braids.wisps must be between 2 and 8"),
        "{e}"
    );
}

#[test]
fn every_preset_prints_as_a_file_that_parses_back_to_it() {
    for p in afrohair::style::presets::PRESETS {
        let name = p.name;
        let style = afrohair::style::preset(name).unwrap();
        let text = afrohair::style::print::to_toml(&style);
        let back = parse(&text, &format!("{name}.toml"))
            .unwrap_or_else(|e| panic!("{name} does not parse back: {e}\n{text}"));
        assert_eq!(back, style, "{name} changed on the way through:\n{text}");
        // And printing is stable.
        assert_eq!(afrohair::style::print::to_toml(&back), text);
    }
}

#[test]
fn control_hairs_given_by_hand_replace_the_combed_ones() {
    let text = "base = \"straight\"\n\
        [straight]\n\
        strands = 80\n\
        [[straight.control]]\n\
        root = [0.3, 0.4]\n\
        points_mm = [[0, -50, 20], [0, -150, 40]]\n\
        [[straight.control]]\n\
        root = [0.5, 0.6]\n\
        points_mm = [[0, -100, -30]]\n";
    let style = parse(text, "hand.toml").unwrap();
    let head = afrohair::render::head_model::head_model(style.head);
    let model = afrohair::render::forms::straight::straight_model(
        style.first::<StraightHair>().unwrap(),
        style.seed,
        &head.head,
        &head.scalp,
    )
    .expect("straight hair");
    assert_eq!(model.controls.len(), 2);
    let first = &model.controls[0];
    let root = head.scalp.sample(glam::Vec2::new(0.3, 0.4)).position;
    let n = first.points.len();
    assert_eq!(n, afrohair::shared::CONTROL_POINTS as usize);
    // Root and tip are where the file puts them; the length is the polyline's.
    assert!(first.points[0].distance(root) < 1e-6);
    let tip = root + glam::Vec3::new(0.0, -0.150, 0.040);
    assert!(
        first.points[n - 1].distance(tip) < 1e-5,
        "{:?}",
        first.points[n - 1]
    );
    let length =
        (0.05f32.powi(2) + 0.02f32.powi(2)).sqrt() + (0.1f32.powi(2) + 0.02f32.powi(2)).sqrt();
    assert!(
        (first.length - length).abs() < 1e-5,
        "{} vs {length}",
        first.length
    );
    // Evenly spaced along the curve.
    let seg = first.points[0].distance(first.points[1]);
    assert!((seg - length / (n - 1) as f32).abs() < 1e-5);
    // A bad root names its entry and line.
    let e = parse(
        "[straight]\n[[straight.control]]\nroot = [0.3, 0.4]\npoints_mm = [[0, -50, 0]]\n\
         [[straight.control]]\nroot = [1.5, 0.4]\npoints_mm = [[0, -50, 0]]\n",
        "hand.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("hand.toml:6:1")
            && e.contains("straight.control[1].root must be between 0 and 1"),
        "{e}"
    );
}

#[test]
fn imported_hair_and_obj_heads_print_back_to_the_same_style() {
    let text = "base = \"cornrows-puff\"\n\
        [head]\nobj = \"/data/their-head.obj\"\nscalp_mask = \"/data/mask.png\"\nobj_scale = 0.01\nobj_offset_mm = [0, 5, -2]\nobj_up = \"z\"\n\
        [shadows]\nlights = 2\n\
        [[layer]]\nname = \"theirs\"\n[layer.imported]\nfile = \"/data/wCurly.hair\"\nscale = 0.01\nup = \"z\"\noffset_mm = [1, 2, 3]\nwidth_mm = 0.25\nevery = 4\nregion = { u = [0.1, 0.9], v = [0.2, 0.8], feather = 0.05 }\n";
    let style = parse(text, "theirs.toml").unwrap();
    assert_eq!(style.layers.len(), 3);
    assert_eq!(style.shadows.lights, 2);
    let m = style.head_mesh.as_ref().expect("an OBJ head");
    assert!(m.z_up && m.scale == 0.01);
    let printed = afrohair::style::print::to_toml(&style);
    let back = parse(&printed, "printed.toml").unwrap_or_else(|e| panic!("{e}\n{printed}"));
    assert_eq!(back, style, "changed on the way through:\n{printed}");
    assert!(
        printed.contains("[layer.imported]") && printed.contains("obj = \"/data/their-head.obj\"")
    );
}

#[test]
fn every_preset_file_is_a_listed_preset_and_every_preset_but_bald_has_a_file() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("styles/presets");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let mut listed: Vec<String> = afrohair::style::presets::PRESETS
        .iter()
        .filter(|p| p.name != "bald")
        .map(|p| p.name.to_string())
        .collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "styles/presets/ and the PRESETS table disagree"
    );
    // Each file loads from disk to the same style as the built-in preset.
    for name in &files {
        let from_disk = afrohair::style::file::load(&dir.join(format!("{name}.toml"))).unwrap();
        assert_eq!(from_disk, afrohair::style::preset(name).unwrap(), "{name}");
    }
}

#[test]
fn a_height_without_a_shell_count_gets_shells_about_a_millimetre_apart() {
    use afrohair::style::file::parse;
    let shells = |text: &str| {
        parse(text, "t.toml")
            .unwrap()
            .first::<CurlyParams>()
            .unwrap()
            .shells
    };
    // 40 mm: 40 shells; 150 mm: the cap of 64; 5 mm: the paper's 16.
    assert_eq!(shells("base = \"curly\"\n[curly]\nheight_mm = 40.0\n"), 40);
    assert_eq!(shells("base = \"curly\"\n[curly]\nheight_mm = 150.0\n"), 64);
    assert_eq!(shells("base = \"curly\"\n[curly]\nheight_mm = 5.0\n"), 16);
    // A count given is kept.
    assert_eq!(
        shells("base = \"curly\"\n[curly]\nheight_mm = 40.0\nshells = 20\n"),
        20
    );
}

#[test]
fn a_top_level_form_table_adds_its_layer_or_edits_the_first() {
    // Every form has a top-level table, imported hair too: over a base without that form
    // it adds a layer over the whole scalp.
    let s = parse(
        "base = \"bald\"\n[imported]\nfile = \"x.hair\"\nwidth_mm = 0.3\n",
        "t.toml",
    )
    .unwrap();
    let h = s.first::<ImportedHair>().expect("an imported layer");
    assert_eq!(h.file, std::path::PathBuf::from("x.hair"));
    assert!((h.width - 0.0003).abs() < 1e-9, "width {}", h.width);
    assert_eq!(
        (h.scale, h.every),
        (0.01, 1),
        "the rest is the form's default"
    );
    // Without a file, and none in the base, it names the key and the table's line.
    let e = err("base = \"bald\"\n[imported]\nwidth_mm = 0.3\n");
    assert!(
        e.contains("imported.file: give the path of a .hair file"),
        "{e}"
    );
    // Over a base that has the form, it edits that layer and keeps the rest of it.
    let s = parse("base = \"curly\"\n[curly]\nheight_mm = 30\n", "t.toml").unwrap();
    assert_eq!(s.layers.len(), 1);
    let base = afrohair::style::preset("curly").unwrap();
    let (c, b) = (
        s.first::<CurlyParams>().unwrap(),
        base.first::<CurlyParams>().unwrap(),
    );
    assert_eq!((c.height, c.coil_radius), (30.0, b.coil_radius));
}
