//! A style written back as a complete TOML style file (`afrohair presets --show NAME`),
//! through the same tables the parser reads, so that parsing the text gives the style back.

use super::file::{
    CameraTable, ColorTable, HairColor, HeadTable, IlluminationTable, LayerTable, LightTable,
    RegionTable, ShadowsTable, SkinColor, StyleFile,
};
use crate::model::names::Named;
use crate::model::obj_head::ObjSource;
use crate::render::forms::{self, FormTable, HairForm};
use crate::render::scene::table::{filled, scaled, BoundTable};
use crate::render::scene::{Hair, HairLayer, Scene};
use glam::Vec3;

fn arr(v: Vec3) -> [f32; 3] {
    v.to_array()
}

/// The names the file uses for an enum value (the command line's names).
fn name_of<T: Named>(v: T) -> Option<String> {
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
        shadows: Some(filled(
            ShadowsTable {
                mode: name_of(style.shadows.mode),
                ..Default::default()
            },
            &style.shadows,
        )),
        layer: Some(style.layers.iter().map(layer_table).collect()),
        ..StyleFile::default()
    }
}

/// Writing each form's table, from the forms' list.
macro_rules! write_forms {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
        /// One layer's table: its name, and its form's table with its region.
        fn layer_table(l: &HairLayer) -> LayerTable {
            let region = (!l.region.is_all()).then(|| filled(RegionTable::default(), &l.region));
            let mut t = LayerTable {
                name: Some(l.name.clone()),
                ..LayerTable::default()
            };
            match &l.hair {
                $(Hair::$variant(h) => t.$name = Some(<$ty as HairForm>::Table::write(h, region)),)*
            }
            t
        }
    };
}

forms::each_form!(write_forms);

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
