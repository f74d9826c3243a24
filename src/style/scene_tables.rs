//! The scene's own tables of a style file (`[head]`, `[camera]`, `[illumination]`,
//! `[color]`, `ambient`, `[[lights]]`, `[shadows]`) laid over the base's: the keys their
//! declarations bind (`render::scene::keys`), and by hand the names, colours and heads.

use super::tables::{ColorTable, HairColor, HeadTable, SkinColor, StyleFile};
use crate::error::{Error, Result};
use crate::model::heads::HeadChoice;
use crate::model::names::Named;
use crate::render::scene::table::BoundTable;
use crate::render::scene::{IlluminationMode, Light, Look, Scene, ShadowMode};
use crate::shading::melanin_color;
use glam::Vec3;

/// The named hair colours, linear RGB diffuse and specular tint from melanin.
pub fn named_hair_color(name: &str) -> Option<(Vec3, Vec3)> {
    let (eu, pheo) = match name {
        "black" => (8.0, 0.0),
        "dark-brown" => (1.3, 0.0),
        "auburn" => (0.6, 1.6),
        _ => return None,
    };
    let (a, s) = melanin_color(eu, pheo);
    Some((a.as_vec3(), s.as_vec3()))
}

fn rgb(v: [f32; 3]) -> Vec3 {
    Vec3::from(v)
}

/// Lays `[color]` over the base's colours.
fn apply_color(mut c: ColorTable, look: &mut Look) -> Result<()> {
    match c.hair.take() {
        Some(HairColor::Named(n)) => {
            let (a, s) = named_hair_color(&n).ok_or_else(|| {
                Error::Input(format!(
                    "color.hair: '{n}' is not a named colour; use black, dark-brown, auburn, \
                     [r, g, b] or {{ eumelanin = .., pheomelanin = .. }}"
                ))
            })?;
            look.hair_color = a;
            look.spec_color = s;
        }
        Some(HairColor::Rgb(v)) => look.hair_color = rgb(v),
        Some(HairColor::Melanin {
            eumelanin,
            pheomelanin,
        }) => {
            for (what, c) in [("eumelanin", eumelanin), ("pheomelanin", pheomelanin)] {
                crate::render::scene::keys::MELANIN.check(&format!("color.hair.{what}"), c)?;
            }
            let (a, s) = melanin_color(eumelanin, pheomelanin);
            look.hair_color = a.as_vec3();
            look.spec_color = s.as_vec3();
        }
        None => {}
    }
    c.lay_over(look);
    match c.skin.take() {
        Some(SkinColor::Rgb(v)) => look.skin_color = rgb(v),
        Some(SkinColor::Named(n)) => {
            let tone = crate::render::scene::keys::SKIN_TONES
                .iter()
                .find(|(t, _)| *t == n);
            let Some((_, v)) = tone else {
                let names: Vec<&str> = crate::render::scene::keys::SKIN_TONES
                    .iter()
                    .map(|t| t.0)
                    .collect();
                return Err(Error::Input(format!(
                    "color.skin: '{n}' is not a skin tone; use one of {}, or [r, g, b]",
                    names.join(", ")
                )));
            };
            look.skin_color = rgb(*v);
        }
        None => {}
    }
    Ok(())
}

/// Lays `[head]` over the base's head.
pub(super) fn apply_head(h: HeadTable, style: &mut Scene) -> Result<()> {
    h.lay_over(&mut style.head);
    let others = h.scalp_mask.is_some()
        || h.obj_scale.is_some()
        || h.obj_offset_mm.is_some()
        || h.obj_up.is_some();
    let model = h
        .model
        .as_deref()
        .map(|m| HeadChoice::from_key("head.model", m))
        .transpose()?;
    match (h.obj, model) {
        (Some(_), Some(_)) => {
            return Err(Error::Input(
                "head: give obj = \"head.obj\" (a mesh of your own) or model (a built-in head), not both".into(),
            ))
        }
        (None, Some(choice)) if !others => style.set_head(choice),
        (None, Some(_)) => {
            return Err(Error::Input(
                "head: scalp_mask, obj_scale, obj_offset_mm and obj_up go with obj = \"head.obj\", not with model".into(),
            ))
        }
        (Some(obj), None) => {
            let z_up = match h.obj_up.as_deref() {
                None | Some("y") => false,
                Some("z") => true,
                Some(u) => {
                    return Err(Error::Input(format!(
                        "head.obj_up: '{u}' is not an axis; use y or z"
                    )))
                }
            };
            style.head_mesh = Some(crate::model::obj_head::HeadMesh {
                obj: crate::model::obj_head::ObjSource::File(obj.into()),
                mask: h.scalp_mask.map(Into::into),
                scale: h.obj_scale.unwrap_or(1.0),
                offset: h.obj_offset_mm.map_or(Vec3::ZERO, |o| rgb(o) / 1000.0),
                z_up,
            });
        }
        (None, None) if others => {
            return Err(Error::Input(
                "head: scalp_mask, obj_scale, obj_offset_mm and obj_up go with obj = \"head.obj\""
                    .into(),
            ))
        }
        (None, None) => {}
    }
    Ok(())
}

/// Lays the camera, illumination, colours, ambient, lights and shadows over the base's.
pub(super) fn apply_view(f: &mut StyleFile, style: &mut Scene) -> Result<()> {
    if let Some(c) = f.camera.take() {
        c.lay_over(&mut style.camera);
    }
    let look = &mut style.look;
    if let Some(mut i) = f.illumination.take() {
        if let Some(m) = i.mode.take() {
            look.mode = IlluminationMode::from_key("illumination.mode", &m)?;
        }
        i.lay_over(&mut look.illumination);
    }
    if let Some(c) = f.color.take() {
        apply_color(c, look)?;
    }
    if let Some(a) = f.ambient {
        look.ambient = rgb(a);
    }
    if let Some(lights) = f.lights.take() {
        look.lights = lights
            .into_iter()
            .enumerate()
            .map(|(i, l)| {
                let point = match l.kind.as_deref() {
                    None | Some("directional") => false,
                    Some("point") => true,
                    Some(k) => {
                        return Err(Error::Input(format!(
                            "lights[{i}].kind: '{k}' is not a light kind; use directional or point"
                        )))
                    }
                };
                let mut light = Light {
                    direction: rgb(l.direction),
                    point,
                    color: Vec3::ONE,
                };
                l.lay_over(&mut light);
                Ok(light)
            })
            .collect::<Result<_>>()?;
    }
    if let Some(mut t) = f.shadows.take() {
        let s = &mut style.shadows;
        if let Some(m) = t.mode.take() {
            s.mode = ShadowMode::from_key("shadows.mode", &m)?;
        }
        t.lay_over(s);
    }
    Ok(())
}
