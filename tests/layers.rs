//! Hair layers: any number, of any form, each grown only inside its region of the scalp.

mod common;

use afrohair::model::scalp::coordinates;
use afrohair::render::head_model::head_model;
use afrohair::render::scene::{Hair, Region};
use afrohair::render::Camera;
use afrohair::style::file::parse;
use afrohair::style::preset;

/// Scalp coordinates of every expanded strand's root.
fn root_uvs(style: &afrohair::render::scene::Scene) -> Vec<glam::Vec2> {
    let (gpu, renderer) = common::renderer();
    let scene = renderer.prepare(style).unwrap();
    let points = renderer.expand_and_read(&scene).unwrap();
    common::assert_clean(&gpu);
    let centre = head_model(style.head).head.scalp_center();
    points
        .chunks(afrohair::shared::STRAND_POINTS as usize)
        .filter_map(|s| coordinates(s[0].truncate() - centre))
        .collect()
}

#[test]
fn a_straight_layer_grows_only_inside_its_region() {
    let mut style = preset("straight").unwrap();
    let all = root_uvs(&style);
    assert!(
        all.iter().any(|uv| uv.x > 0.6),
        "the whole-scalp layer reaches the nape"
    );
    style.layers[0].region = Region {
        u: [0.0, 0.3],
        v: [0.0, 1.0],
        feather: 0.02,
    };
    let front = root_uvs(&style);
    assert!(front.len() > 1000, "{} strands", front.len());
    let worst = front.iter().map(|uv| uv.x).fold(0.0, f32::max);
    assert!(worst < 0.3 + 0.02 + 0.01, "a root at u = {worst}");
}

#[test]
fn cornrows_in_a_region_end_at_its_edge() {
    let style = preset("cornrows-puff").unwrap();
    let head = head_model(style.head);
    let layer = &style.layers[0];
    let Hair::Braids(b) = &layer.hair else {
        panic!("the first layer is the cornrows")
    };
    let scalp = head.scalp.restricted(|uv| layer.region.weight(uv));
    let spines = afrohair::model::braids::spines(&head.head, &scalp, &b.layout, &b.curve);
    assert!(spines.len() >= 8, "{} rows", spines.len());
    let centre = head.head.scalp_center();
    for s in &spines {
        let last = s.points.last().unwrap().truncate();
        let uv = coordinates(last - centre).unwrap();
        // Region u ends at 0.5, softened by a 0.03 feather.
        assert!(uv.x < 0.53 && uv.x > 0.35, "a row ends at u = {}", uv.x);
    }
}

#[test]
fn hair_in_half_a_region_covers_only_that_half_of_the_head() {
    // Straight hair on the head's right half only (v from 0.5 to 1), seen from the front:
    // the head's right is the image's left.
    let gpu = common::gpu();
    let mut style = preset("straight").unwrap();
    style.layers[0].region = Region {
        u: [0.0, 1.0],
        v: [0.5, 1.0],
        feather: 0.02,
    };
    let camera = Camera {
        yaw: 0.0,
        pitch: 5.0,
        ..style.camera
    };
    let img = common::render(&gpu, &style, 160, 120, Some(camera));
    let bald = common::render(&gpu, &preset("bald").unwrap(), 160, 120, Some(camera));
    common::assert_clean(&gpu);
    // Pixels the hair changes, in each half of the image.
    let changed = |x0: u32, x1: u32| {
        (0..120)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let (a, b) = (img.get_pixel(x, y), bald.get_pixel(x, y));
                (0..3)
                    .map(|c| (a[c] as i32 - b[c] as i32).abs())
                    .sum::<i32>()
                    > 30
            })
            .count()
    };
    let (left, right) = (changed(0, 80), changed(80, 160));
    assert!(left > 600, "hair on the head's right: {left} pixels");
    assert!(
        right * 10 < left,
        "hair leaked to the other half: {right} against {left}"
    );
}

#[test]
fn a_file_adds_layers_and_names_their_keys_in_errors() {
    let text = "base = \"bald\"\n\
                [[layer]]\nname = \"fringe\"\n[layer.straight]\nlength_cm = 10\nregion = { u = [0.0, 0.2] }\n\
                [[layer]]\n[layer.braids]\nlayout = \"hanging\"\nregion = { u = [0.2, 1.0], feather = 0.05 }\n";
    let s = parse(text, "two.toml").unwrap();
    assert_eq!(s.layers.len(), 2);
    assert_eq!(s.layers[0].name, "fringe");
    assert_eq!(s.layers[0].region.u, [0.0, 0.2]);
    assert!(
        matches!(s.layers[0].hair, Hair::Straight(ref h) if (h.comb.length - 0.1).abs() < 1e-6)
    );
    assert_eq!(s.layers[1].name, "braids");
    assert_eq!(s.layers[1].region.feather, 0.05);

    let bad = text.replace("layout = \"hanging\"", "layout = \"hanging\"\nrows = 0");
    let e = parse(&bad, "two.toml").unwrap_err().to_string();
    assert!(
        e.starts_with("two.toml:10:1")
            && e.contains("layer[1].braids.rows × layer[1].braids.columns"),
        "{e}"
    );

    let bad = text.replace("[0.0, 0.2]", "[0.4, 0.2]");
    let e = parse(&bad, "two.toml").unwrap_err().to_string();
    assert!(
        e.starts_with("two.toml:6:1")
            && e.contains("layer[0].straight.region.u")
            && e.contains("from < to"),
        "{e}"
    );

    let bad = "[[layer]]\nname = \"x\"\n[layer.curly]\n[layer.braids]\n";
    let e = parse(bad, "two.toml").unwrap_err().to_string();
    assert!(
        e.starts_with("two.toml:1:1") && e.contains("exactly one of"),
        "{e}"
    );

    let bad = "[[layer]]\n[layer.straight]\nregion = { u = [0.0, 0.5], w = 1 }\n";
    let e = parse(bad, "two.toml").unwrap_err().to_string();
    assert!(
        e.contains("two.toml:3:") && e.contains("unknown field `w`"),
        "{e}"
    );
}
