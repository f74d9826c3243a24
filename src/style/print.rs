//! A style written back as a complete TOML style file (`afrohair presets --show NAME`),
//! through the same tables the parser reads, so that parsing the text gives the style back.

use super::file::{AccessoryTable, ImportedTable, LayerTable, RegionTable, SkinColor};
use super::file::{
    BraidsTable, CameraTable, ColorTable, ControlTable, CurlyTable, HairColor, HeadTable,
    IlluminationTable, LightTable, MoveTable, ShadowsTable, StraightTable, StyleFile,
};
use crate::model::braids::{CurveKind, EndStyle, GatherKind, Layout, RowPattern};
use crate::model::curly::CurlyParams;
use crate::model::names::Named as _;
use crate::model::obj_head::ObjSource;
use crate::render::scene::table::{filled, BoundTable};
use crate::render::scene::{BraidHair, Hair, Scene, StraightHair};
use glam::Vec3;

/// The f32 that, divided by `scale` as the parser does, gives `v` back exactly (a value in
/// mm or cm for one stored in metres), written as briefly as it can be.
fn scaled(v: f32, scale: f32) -> f32 {
    let mut c = v * scale;
    // The product can be an ulp off; step towards the value that divides back exactly.
    for _ in 0..8 {
        let back = c / scale;
        if back == v {
            return c;
        }
        c = if back < v { c.next_up() } else { c.next_down() };
    }
    v * scale
}

fn mm(v: f32) -> Option<f32> {
    Some(scaled(v, 1000.0))
}

fn cm(v: f32) -> Option<f32> {
    Some(scaled(v, 100.0))
}

fn arr(v: Vec3) -> [f32; 3] {
    v.to_array()
}

/// The names the file uses for an enum value (the command line's names).
fn name_of<T: crate::model::names::Named>(v: T) -> Option<String> {
    Some(v.name().to_string())
}

/// The tables that describe `style` completely, over the `bald` base.
// Long: one table of the file after another, each a few lines.
pub fn to_file(style: &Scene) -> StyleFile {
    let look = &style.look;
    // An OBJ head from a file is written out with its placement; a built-in one by name.
    let file_head = style.head_mesh.as_ref().and_then(|m| match &m.obj {
        ObjSource::File(path) => Some((m, path)),
        ObjSource::Builtin(_) => None,
    });
    StyleFile {
        base: Some("bald".into()),
        name: Some(style.name.clone()),
        seed: Some(style.seed),
        head: Some(HeadTable {
            scale: Some(style.head.scale),
            model: match style.head_mesh.as_ref().map(|m| &m.obj) {
                None => Some("procedural".into()),
                Some(ObjSource::Builtin(h)) => Some(h.name().into()),
                Some(ObjSource::File(_)) => None,
            },
            obj: file_head.map(|(_, path)| path.display().to_string()),
            scalp_mask: file_head
                .and_then(|(m, _)| m.mask.as_ref().map(|p| p.display().to_string())),
            obj_scale: file_head.map(|(m, _)| m.scale),
            obj_offset_mm: file_head.map(|(m, _)| m.offset.to_array().map(|v| scaled(v, 1000.0))),
            obj_up: file_head.map(|(m, _)| if m.z_up { "z" } else { "y" }.to_string()),
        }),
        camera: Some(filled(CameraTable::default(), &style.camera)),
        illumination: Some(filled(
            IlluminationTable {
                mode: name_of(look.mode),
                ..Default::default()
            },
            &look.illumination,
        )),
        color: Some(filled(
            ColorTable {
                hair: Some(HairColor::Rgb(arr(look.hair_color))),
                skin: Some(SkinColor::Rgb(arr(look.skin_color))),
                ..Default::default()
            },
            look,
        )),
        ambient: Some(arr(look.ambient)),
        lights: Some(
            look.lights
                .iter()
                .map(|l| {
                    let mut t = LightTable {
                        kind: Some(if l.point { "point" } else { "directional" }.into()),
                        direction: arr(l.direction),
                        color: None,
                    };
                    t.fill(l);
                    t
                })
                .collect(),
        ),
        straight: None,
        curly: None,
        braids: None,
        shadows: Some(filled(
            ShadowsTable {
                mode: name_of(style.shadows.mode),
                ..Default::default()
            },
            &style.shadows,
        )),
        layer: Some(
            style
                .layers
                .iter()
                .map(|l| {
                    let region =
                        (!l.region.is_all()).then(|| filled(RegionTable::default(), &l.region));
                    let mut t = LayerTable {
                        name: Some(l.name.clone()),
                        ..LayerTable::default()
                    };
                    match &l.hair {
                        Hair::Straight(h) => t.straight = Some(straight_table(h, region)),
                        Hair::Curly(c) => t.curly = Some(curly_table(c, region)),
                        Hair::Braids(b) => t.braids = Some(braids_table(b, region)),
                        Hair::Imported(h) => {
                            t.imported = Some(ImportedTable {
                                file: Some(h.file.display().to_string()),
                                scale: Some(h.scale),
                                up: Some(if h.z_up { "z" } else { "y" }.into()),
                                offset_mm: Some(h.offset.to_array().map(|v| scaled(v, 1000.0))),
                                width_mm: mm(h.width),
                                every: Some(h.every),
                                region,
                            })
                        }
                    }
                    t
                })
                .collect(),
        ),
    }
}

fn straight_table(h: &StraightHair, region: Option<RegionTable>) -> StraightTable {
    StraightTable {
        region,
        control_hairs: Some(h.comb.count),
        strands: Some(h.strands),
        length_cm: cm(h.comb.length),
        part: Some(h.comb.part),
        lift: Some(h.comb.lift),
        gravity: Some(h.comb.gravity),
        width_mm: mm(h.width),
        length_jitter: Some(h.length_jitter),
        frizz_mm: mm(h.frizz),
        taper_start: Some(h.taper_start),
        delete: Some(h.deleted.clone()),
        moves: Some(
            h.moves
                .iter()
                .map(|mv| MoveTable {
                    strand: mv.strand,
                    point: mv.point,
                    offset_mm: [mv.offset.x, mv.offset.y, mv.offset.z].map(|v| scaled(v, 1000.0)),
                })
                .collect(),
        ),
        control: (!h.controls.is_empty()).then(|| {
            h.controls
                .iter()
                .map(|c| ControlTable {
                    root: c.root_uv.to_array(),
                    points_mm: c
                        .offsets
                        .iter()
                        .map(|o| o.to_array().map(|v| scaled(v, 1000.0)))
                        .collect(),
                })
                .collect()
        }),
    }
}

fn curly_table(p: &CurlyParams, region: Option<RegionTable>) -> CurlyTable {
    CurlyTable {
        region,
        coil: None,
        shape: name_of(p.shape),
        shading: name_of(p.shading),
        coil_radius_mm: Some(p.coil_radius),
        pitch_mm: Some(p.pitch),
        thickness_mm: Some(p.thickness),
        density: Some(p.density),
        tile_mm: Some(p.tile),
        height_mm: Some(p.height),
        randomness: Some(p.randomness),
        spongy_mm: Some(p.spongy),
        clumping: Some(p.clumping),
        clump_size: Some(p.clump_size),
        skip: Some(p.skip),
        switchback: Some(p.switchback),
        shells: Some(p.shells),
        shadow_floor: Some(p.shadow_floor),
        shadow_gamma: Some(p.shadow_gamma),
        frizz: Some(p.frizz),
        fins: Some(p.fins),
        line_up: Some(p.line_up),
        edges: Some(p.edges),
        explicit: Some(p.explicit),
    }
}

fn braids_table(b: &BraidHair, region: Option<RegionTable>) -> BraidsTable {
    let cv = &b.curve;
    let mut t = BraidsTable {
        curve: Some(
            match cv.kind {
                CurveKind::Braid => "braid",
                CurveKind::Twist => "twist",
            }
            .into(),
        ),
        r_mm: mm(cv.r),
        k_mm: mm(cv.k),
        f: Some(cv.f),
        wisps: Some(cv.wisps),
        wisp_radius_mm: mm(cv.wisp_radius),
        taper_start: Some(cv.taper_start),
        end: Some(
            match cv.end {
                EndStyle::Tapered => "tapered",
                EndStyle::Sealed => "sealed",
                EndStyle::Loose => "loose",
            }
            .into(),
        ),
        cap: Some(b.cap),
        region,
        accessory: match b.accessories.is_empty() {
            true => None,
            false => Some(
                b.accessories
                    .iter()
                    .map(|a| AccessoryTable {
                        kind: Some(a.kind.name().into()),
                        at: Some(a.at),
                        every: Some(a.every),
                        count: Some(a.count),
                        size_mm: mm(a.size),
                        color: Some(a.color.to_array()),
                    })
                    .collect(),
            ),
        },
        ..BraidsTable::default()
    };
    match &b.layout {
        Layout::Cornrows(c) => {
            t.layout = Some("cornrows".into());
            t.rows = Some(c.rows);
            t.wave = Some(c.wave);
            t.feed_in = Some(c.feed_in);
            t.tail_cm = cm(c.tail);
            t.pattern = Some(
                match c.pattern {
                    RowPattern::Back => "back",
                    RowPattern::Fulani => "fulani",
                }
                .into(),
            );
        }
        Layout::Hanging(h) => {
            t.layout = Some("hanging".into());
            t.rows = Some(h.rows);
            t.columns = Some(h.columns);
            t.length_cm = cm(h.length);
            t.feed_in = Some(h.feed_in);
            t.swell = Some(h.swell);
            t.spring_mm = Some(h.spring * 1000.0);
            t.fuzz = Some(h.fuzz);
            t.gather = Some(
                match h.gather.kind {
                    GatherKind::None => "none",
                    GatherKind::Ponytail => "ponytail",
                    GatherKind::Bun => "bun",
                }
                .into(),
            );
            t.gather_at = Some(h.gather.at.to_array());
            t.gather_mm = mm(h.gather.radius);
        }
        Layout::Knots(k) => {
            t.layout = Some("knots".into());
            t.rows = Some(k.rows);
            t.columns = Some(k.columns);
            t.knot_mm = Some(k.radius * 1000.0);
            t.turns = Some(k.turns);
        }
        Layout::Free(spines) => {
            t.layout = Some("free".into());
            t.spines = Some(
                spines
                    .iter()
                    .map(|s| s.iter().map(|p| p.to_array()).collect())
                    .collect(),
            );
        }
    }
    t
}

/// Shortens every float that holds an f32 to the briefest decimal that reads back as the
/// same f32 (the serializer writes f32 fields through f64: 0.1 would print as
/// 0.10000000149011612).
fn tidy(v: &mut toml::Value) {
    match v {
        toml::Value::Float(x) => {
            let f = *x as f32;
            if f64::from(f) == *x {
                if let Ok(short) = format!("{f}").parse::<f64>() {
                    *x = short;
                }
            }
        }
        toml::Value::Array(a) => a.iter_mut().for_each(tidy),
        toml::Value::Table(t) => t.iter_mut().for_each(|(_, v)| tidy(v)),
        _ => {}
    }
}

/// `style` as the text of a style file that parses back to it.
pub fn to_toml(style: &Scene) -> String {
    let mut value = toml::Value::try_from(to_file(style)).expect("style tables serialize");
    tidy(&mut value);
    let body = toml::to_string(&value).expect("a TOML table prints");
    format!(
        "# afrohair style '{}', complete (see docs/STYLE_FORMAT.md); every key may be edited.\n{body}",
        style.name
    )
}
