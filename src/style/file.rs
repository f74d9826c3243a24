//! Hairstyle files (TOML): every key optional, laid over a preset (`base`, default
//! "straight"). Errors name the file, line, column and key, and say what is allowed.

use super::presets;
use crate::error::{Error, Result};
use crate::model::heads::HeadChoice;
use crate::render::scene::table::BoundTable;
use crate::render::scene::{Hair, HairLayer, IlluminationMode, Light, PointMove, Region, Scene};
use crate::shading::melanin_color;
use glam::Vec3;
use std::path::Path;

use super::diagnostics::{locate, suggest};
pub use super::tables::*;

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

/// The value of a mode enum named as on the command line (`kajiya-kay`, `shadow-map`),
/// or an error for `key` that lists the names allowed.
fn enum_value<T: crate::model::names::Named>(key: &str, name: &str) -> Result<T> {
    T::from_name(name).ok_or_else(|| {
        Error::Input(format!(
            "{key}: '{name}' is not allowed; use one of {}",
            T::names()
        ))
    })
}

fn rgb(v: [f32; 3]) -> Vec3 {
    Vec3::from(v)
}

impl StyleFile {
    /// Lays the file over its base preset. Also gives, per layer, the key path of the
    /// table that set it (`straight`, `layer[2].braids`), for error messages.
    fn apply(mut self) -> Result<(Scene, Vec<Option<String>>)> {
        let base = self.base.as_deref().unwrap_or("straight");
        let mut style = super::preset(base).map_err(|e| Error::Input(format!("base: {e}")))?;
        if let Some(n) = self.name.take() {
            style.name = n;
        }
        if let Some(s) = self.seed {
            style.seed = s;
        }
        if let Some(h) = self.head.take() {
            apply_head(h, &mut style)?;
        }
        apply_view(&mut self, &mut style)?;
        let mut paths: Vec<Option<String>> = vec![None; style.layers.len()];
        if let Some(mut t) = self.straight {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "straight", region, |h| {
                let base = h.and_then(|h| h.straight().cloned());
                Ok(Hair::Straight(straight_from(t, base)))
            })?;
        }
        if let Some(mut t) = self.braids {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "braids", region, |h| {
                let base = h.and_then(|h| h.braids().cloned());
                Ok(Hair::Braids(braids_from(t, base, "braids")?))
            })?;
        }
        if let Some(mut t) = self.curly {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "curly", region, |h| {
                let base = h.and_then(|h| h.curly().copied());
                Ok(Hair::Curly(curly_from(t, base, "curly")?))
            })?;
        }
        for (k, l) in self
            .layer
            .take()
            .unwrap_or_default()
            .into_iter()
            .enumerate()
        {
            let (layer, path) = layer_from(k, l)?;
            style.layers.push(layer);
            paths.push(Some(path));
        }
        Ok((style, paths))
    }
}

/// Lays `[color]` over the base's colours.
fn apply_color(mut c: ColorTable, look: &mut crate::render::scene::Look) -> Result<()> {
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
fn apply_head(h: HeadTable, style: &mut Scene) -> Result<()> {
    h.lay_over(&mut style.head);
    let others = h.scalp_mask.is_some()
        || h.obj_scale.is_some()
        || h.obj_offset_mm.is_some()
        || h.obj_up.is_some();
    let model = h
        .model
        .as_deref()
        .map(|m| enum_value::<HeadChoice>("head.model", m))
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
fn apply_view(f: &mut StyleFile, style: &mut Scene) -> Result<()> {
    if let Some(c) = f.camera.take() {
        c.lay_over(&mut style.camera);
    }
    let look = &mut style.look;
    if let Some(mut i) = f.illumination.take() {
        if let Some(m) = i.mode.take() {
            look.mode = enum_value::<IlluminationMode>("illumination.mode", &m)?;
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
            s.mode = enum_value::<crate::render::scene::ShadowMode>("shadows.mode", &m)?;
        }
        t.lay_over(s);
    }
    Ok(())
}

/// `[[layer]]` number `k`: its layer, and the key path of its form's table.
fn layer_from(k: usize, l: LayerTable) -> Result<(HairLayer, String)> {
    let forms = [
        l.straight.is_some(),
        l.curly.is_some(),
        l.braids.is_some(),
        l.imported.is_some(),
    ];
    if forms.iter().filter(|&&f| f).count() != 1 {
        return Err(Error::Input(format!(
            "layer[{k}]: a layer holds exactly one of [layer.straight], [layer.curly], [layer.braids] or [layer.imported], got {}",
            forms.iter().filter(|&&f| f).count()
        )));
    }
    let (hair, region, form) = if let Some(mut t) = l.straight {
        let region = t.region.take();
        (Hair::Straight(straight_from(t, None)), region, "straight")
    } else if let Some(mut t) = l.curly {
        let region = t.region.take();
        let p = format!("layer[{k}].curly");
        (Hair::Curly(curly_from(t, None, &p)?), region, "curly")
    } else if let Some(mut t) = l.braids {
        let region = t.region.take();
        let p = format!("layer[{k}].braids");
        (Hair::Braids(braids_from(t, None, &p)?), region, "braids")
    } else if let Some(mut t) = l.imported {
        let region = t.region.take();
        let p = format!("layer[{k}].imported");
        (Hair::Imported(imported_from(t, &p)?), region, "imported")
    } else {
        unreachable!("exactly one form was checked above")
    };
    let region = match region {
        Some(r) => region_from(r, Region::ALL),
        None => Region::ALL,
    };
    let layer = HairLayer {
        name: l.name.unwrap_or_else(|| form.to_string()),
        region,
        hair,
    };
    Ok((layer, format!("layer[{k}].{form}")))
}

/// Lays a top-level `[straight]`, `[curly]` or `[braids]` table over the first layer of its
/// form, or adds a whole-scalp layer when the base has none.
fn set_top(
    style: &mut Scene,
    paths: &mut Vec<Option<String>>,
    form: &str,
    region: Option<RegionTable>,
    make: impl FnOnce(Option<Hair>) -> Result<Hair>,
) -> Result<()> {
    let i = match style.layers.iter().position(|l| l.hair.form() == form) {
        Some(i) => {
            let old = style.layers[i].hair.clone();
            style.layers[i].hair = make(Some(old))?;
            i
        }
        None => {
            style.layers.push(HairLayer::new(make(None)?));
            paths.push(None);
            style.layers.len() - 1
        }
    };
    if let Some(r) = region {
        style.layers[i].region = region_from(r, style.layers[i].region);
    }
    paths[i] = Some(form.to_string());
    Ok(())
}

/// Imported strands from their table; `p` is the table's key path.
fn imported_from(t: ImportedTable, p: &str) -> Result<crate::render::scene::ImportedHair> {
    let file = t
        .file
        .ok_or_else(|| Error::Input(format!("{p}.file: give the path of a .hair file")))?;
    let z_up = match t.up.as_deref() {
        None | Some("z") => true,
        Some("y") => false,
        Some(u) => {
            return Err(Error::Input(format!(
                "{p}.up: '{u}' is not an axis; use y or z"
            )))
        }
    };
    Ok(crate::render::scene::ImportedHair {
        file: file.into(),
        scale: t.scale.unwrap_or(0.01),
        z_up,
        offset: t.offset_mm.map_or(Vec3::ZERO, |o| rgb(o) / 1000.0),
        width: t.width_mm.map_or(0.0002, |w| w / 1000.0),
        every: t.every.unwrap_or(1),
    })
}

/// A region from its table, over `base`.
fn region_from(t: RegionTable, mut base: Region) -> Region {
    t.lay_over(&mut base);
    base
}

/// Straight hair from its table, over `base` (or the straight preset's hair).
fn straight_from(
    t: StraightTable,
    base: Option<crate::render::scene::StraightHair>,
) -> crate::render::scene::StraightHair {
    let mut hair = base.unwrap_or_else(presets::straight_hair);
    let hair = &mut hair;
    let comb = &mut hair.comb;
    comb.count = t.control_hairs.unwrap_or(comb.count);
    comb.length = t.length_cm.map_or(comb.length, |cm| cm / 100.0);
    comb.part = t.part.unwrap_or(comb.part);
    comb.lift = t.lift.unwrap_or(comb.lift);
    comb.gravity = t.gravity.unwrap_or(comb.gravity);
    hair.strands = t.strands.unwrap_or(hair.strands);
    hair.width = t.width_mm.map_or(hair.width, |mm| mm / 1000.0);
    hair.length_jitter = t.length_jitter.unwrap_or(hair.length_jitter);
    hair.frizz = t.frizz_mm.map_or(hair.frizz, |mm| mm / 1000.0);
    hair.taper_start = t.taper_start.unwrap_or(hair.taper_start);
    if let Some(controls) = t.control {
        hair.controls = controls
            .into_iter()
            .map(|c| crate::model::control_hairs::ExplicitControl {
                root_uv: c.root.into(),
                offsets: c.points_mm.into_iter().map(|p| rgb(p) / 1000.0).collect(),
            })
            .collect();
    }
    hair.deleted = t.delete.unwrap_or_default();
    hair.moves = t
        .moves
        .unwrap_or_default()
        .into_iter()
        .map(|m| PointMove {
            strand: m.strand,
            point: m.point,
            offset: rgb(m.offset_mm) / 1000.0,
        })
        .collect();
    hair.clone()
}

/// Curly hair from its table, over `base` (or the 4c pattern); `p` is the table's key path.
fn curly_from(
    t: CurlyTable,
    base: Option<crate::model::curly::CurlyParams>,
    p: &str,
) -> Result<crate::model::curly::CurlyParams> {
    use crate::model::curly::{CoilType, CurlyShape, ShellShading};
    let mut c = match t.coil.as_deref() {
        None => base.unwrap_or_else(|| CoilType::T4c.params()),
        Some(name) => {
            let coil = match name {
                "4a" => CoilType::T4a,
                "4b" => CoilType::T4b,
                "4c" => CoilType::T4c,
                _ => {
                    return Err(Error::Input(format!(
                        "{p}.coil: '{name}' is not a coil type; use 4a, 4b or 4c"
                    )))
                }
            };
            let base = base.unwrap_or_else(|| coil.params());
            crate::model::curly::CurlyParams {
                shape: base.shape,
                height: base.height,
                shells: base.shells,
                ..coil.params()
            }
        }
    };
    if let Some(shape) = t.shape {
        c.shape = enum_value::<CurlyShape>(&format!("{p}.shape"), &shape)?;
    }
    if let Some(shading) = t.shading {
        c.shading = enum_value::<ShellShading>(&format!("{p}.shading"), &shading)?;
    }
    let set = |slot: &mut f32, v: Option<f32>| *slot = v.unwrap_or(*slot);
    set(&mut c.coil_radius, t.coil_radius_mm);
    set(&mut c.pitch, t.pitch_mm);
    set(&mut c.thickness, t.thickness_mm);
    set(&mut c.density, t.density);
    set(&mut c.tile, t.tile_mm);
    set(&mut c.height, t.height_mm);
    set(&mut c.randomness, t.randomness);
    set(&mut c.spongy, t.spongy_mm);
    set(&mut c.clumping, t.clumping);
    set(&mut c.clump_size, t.clump_size);
    set(&mut c.skip, t.skip);
    set(&mut c.switchback, t.switchback);
    set(&mut c.shadow_floor, t.shadow_floor);
    set(&mut c.shadow_gamma, t.shadow_gamma);
    set(&mut c.frizz, t.frizz);
    // A height without a shell count gets shells about 1 mm apart, between the paper's 16
    // and the cap; the level of detail draws fewer where they would be under a pixel apart.
    c.shells = match (t.shells, t.height_mm) {
        (Some(n), _) => n,
        (None, Some(h)) => crate::model::curly::shells_for_height(h),
        (None, None) => c.shells,
    };
    c.fins = t.fins.unwrap_or(c.fins);
    c.line_up = t.line_up.unwrap_or(c.line_up);
    c.edges = t.edges.unwrap_or(c.edges);
    c.explicit = t.explicit.unwrap_or(c.explicit);
    Ok(c)
}

// Long: the `[braids]` keys one after another, each a line or two.
fn braids_from(
    t: BraidsTable,
    base: Option<crate::render::scene::BraidHair>,
    p: &str,
) -> Result<crate::render::scene::BraidHair> {
    use crate::model::braids::{
        Cornrows, CurveParams, EndStyle, Gather, GatherKind, Hanging, Knots, Layout, RowPattern,
    };
    let mut b = base.unwrap_or(crate::render::scene::BraidHair {
        layout: Layout::Hanging(Hanging::default()),
        curve: CurveParams::braid(0.01),
        cap: true,
        accessories: Vec::new(),
    });
    let width = t.width_mm.map(|w| w / 1000.0);
    match t.curve.as_deref() {
        None => {
            if let Some(w) = width {
                b.curve = CurveParams {
                    end: b.curve.end,
                    ..if b.curve.wisps == 2 {
                        CurveParams::twist(w)
                    } else {
                        CurveParams::braid(w)
                    }
                };
            }
        }
        Some("braid") => b.curve = CurveParams::braid(width.unwrap_or(0.01)),
        Some("twist") => b.curve = CurveParams::twist(width.unwrap_or(0.011)),
        Some(c) => {
            return Err(Error::Input(format!(
                "{p}.curve: '{c}' is not a curve; use braid or twist"
            )))
        }
    }
    let c = &mut b.curve;
    c.r = t.r_mm.map_or(c.r, |v| v / 1000.0);
    c.k = t.k_mm.map_or(c.k, |v| v / 1000.0);
    c.f = t.f.unwrap_or(c.f);
    c.wisps = t.wisps.unwrap_or(c.wisps);
    c.wisp_radius = t.wisp_radius_mm.map_or(c.wisp_radius, |v| v / 1000.0);
    c.taper_start = t.taper_start.unwrap_or(c.taper_start);
    if let Some(e) = t.end {
        c.end = match e.as_str() {
            "tapered" => EndStyle::Tapered,
            "sealed" => EndStyle::Sealed,
            "loose" => EndStyle::Loose,
            _ => {
                return Err(Error::Input(format!(
                    "{p}.end: '{e}' is not an end; use tapered, sealed or loose"
                )))
            }
        };
    }
    let layout = t.layout.as_deref().map(str::to_string);
    let old = std::mem::replace(&mut b.layout, Layout::Free(Vec::new()));
    b.layout = match (layout.as_deref(), &old) {
        (Some("cornrows"), _) | (None, Layout::Cornrows(_)) => {
            let c = match old {
                Layout::Cornrows(c) => c,
                _ => Cornrows::default(),
            };
            Layout::Cornrows(Cornrows {
                rows: t.rows.unwrap_or(c.rows),
                wave: t.wave.unwrap_or(c.wave),
                feed_in: t.feed_in.unwrap_or(c.feed_in),
                tail: t.tail_cm.map_or(c.tail, |v| v / 100.0),
                pattern: match t.pattern.as_deref() {
                    None => c.pattern,
                    Some("back") => RowPattern::Back,
                    Some("fulani") => RowPattern::Fulani,
                    Some(x) => {
                        return Err(Error::Input(format!(
                            "{p}.pattern: '{x}' is not a cornrow pattern; use back or fulani"
                        )))
                    }
                },
            })
        }
        (Some("hanging"), _) | (None, Layout::Hanging(_)) => {
            let h = match old {
                Layout::Hanging(h) => h,
                _ => Hanging::default(),
            };
            Layout::Hanging(Hanging {
                rows: t.rows.unwrap_or(h.rows),
                columns: t.columns.unwrap_or(h.columns),
                length: t.length_cm.map_or(h.length, |v| v / 100.0),
                feed_in: t.feed_in.unwrap_or(h.feed_in),
                swell: t.swell.unwrap_or(h.swell),
                spring: t.spring_mm.map_or(h.spring, |v| v / 1000.0),
                fuzz: t.fuzz.unwrap_or(h.fuzz),
                gather: Gather {
                    kind: match t.gather.as_deref() {
                        None => h.gather.kind,
                        Some("none") => GatherKind::None,
                        Some("ponytail") => GatherKind::Ponytail,
                        Some("bun") => GatherKind::Bun,
                        Some(x) => {
                            return Err(Error::Input(format!(
                                "{p}.gather: '{x}' is not a way to gather braids; use none, ponytail or bun"
                            )))
                        }
                    },
                    at: t.gather_at.map_or(h.gather.at, glam::Vec2::from),
                    radius: t.gather_mm.map_or(h.gather.radius, |v| v / 1000.0),
                },
            })
        }
        (Some("knots"), _) | (None, Layout::Knots(_)) => {
            let k = match old {
                Layout::Knots(k) => k,
                _ => Knots::default(),
            };
            Layout::Knots(Knots {
                rows: t.rows.unwrap_or(k.rows),
                columns: t.columns.unwrap_or(k.columns),
                radius: t.knot_mm.map_or(k.radius, |v| v / 1000.0),
                turns: t.turns.unwrap_or(k.turns),
            })
        }
        (Some("free"), _) | (None, Layout::Free(_)) => {
            let spines = t.spines.ok_or_else(|| {
                Error::Input(format!(
                    "{p}.spines: a free layout needs spines = [[[x, y, z], ...], ...]"
                ))
            })?;
            Layout::Free(
                spines
                    .into_iter()
                    .map(|s| s.into_iter().map(Vec3::from).collect())
                    .collect(),
            )
        }
        (Some(l), _) => {
            return Err(Error::Input(format!(
                "{p}.layout: '{l}' is not a layout; use cornrows, hanging, knots or free"
            )))
        }
    };
    b.cap = t.cap.unwrap_or(b.cap);
    if let Some(list) = t.accessory {
        b.accessories = list
            .into_iter()
            .enumerate()
            .map(|(i, a)| accessory_from(a, &format!("{p}.accessory[{i}]")))
            .collect::<Result<_>>()?;
    }
    Ok(b)
}

/// One `[[braids.accessory]]`; `p` is its key path. Unset keys take the kind's defaults.
fn accessory_from(a: AccessoryTable, p: &str) -> Result<crate::model::accessories::Accessory> {
    use crate::model::accessories::{Accessory, AccessoryKind};
    let names = || AccessoryKind::ALL.map(AccessoryKind::name).join(", ");
    let kind = match a.kind.as_deref() {
        None => {
            return Err(Error::Input(format!(
                "{p}.kind: say what the accessory is: one of {}",
                names()
            )))
        }
        Some(k) => AccessoryKind::from_name(k).ok_or_else(|| {
            Error::Input(format!(
                "{p}.kind: '{k}' is not an accessory; use one of {}",
                names()
            ))
        })?,
    };
    let (size, color) = match kind {
        AccessoryKind::Bead => (8.0, [0.22, 0.1, 0.035]),
        AccessoryKind::TubeBead => (6.0, [0.45, 0.44, 0.42]),
        AccessoryKind::Cuff => (6.0, [1.0, 0.78, 0.34]),
        AccessoryKind::Band => (8.0, [0.02, 0.02, 0.02]),
    };
    Ok(Accessory {
        kind,
        at: a.at.unwrap_or(0.9),
        every: a.every.unwrap_or(1),
        count: a.count.unwrap_or(1),
        size: a.size_mm.unwrap_or(size) / 1000.0,
        color: rgb(a.color.unwrap_or(color)),
    })
}

/// Parses and validates a style from TOML text; `origin` names it in messages.
pub fn parse(text: &str, origin: &str) -> Result<Scene> {
    parse_named(text, origin).map(|(style, _)| style)
}

/// [`parse`], and whether the file has a `name` key.
fn parse_named(text: &str, origin: &str) -> Result<(Scene, bool)> {
    let file: StyleFile = toml::from_str(text).map_err(|e| {
        let message = e.message().to_string();
        let place = e
            .span()
            .map(|s| {
                let line = text[..s.start].matches('\n').count() + 1;
                let col = s.start - text[..s.start].rfind('\n').map_or(0, |i| i + 1) + 1;
                format!("{origin}:{line}:{col}")
            })
            .unwrap_or_else(|| origin.to_string());
        let hint = suggest(&message)
            .map(|h| format!(" ({h})"))
            .unwrap_or_default();
        Error::Input(format!("{place}: {message}{hint}"))
    })?;
    let with_place = |e: Error| match e {
        Error::Input(m) => {
            let key = m.split([':', ' ']).next().unwrap_or("");
            match locate(text, key) {
                Some((line, col)) => Error::Input(format!("{origin}:{line}:{col}: {m}")),
                None => Error::Input(format!("{origin}: {m}")),
            }
        }
        other => other,
    };
    let named = file.name.is_some();
    let (style, paths) = file.apply().map_err(with_place)?;
    style
        .validate_with(|i, form| paths[i].clone().unwrap_or_else(|| form.to_string()))
        .map_err(with_place)?;
    Ok((style, named))
}

/// Reads, parses and validates a style file.
pub fn load(path: &Path) -> Result<Scene> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        action: "read",
        path: path.to_path_buf(),
        source,
    })?;
    let (mut style, named) = parse_named(&text, &path.display().to_string())?;
    // Imported hair files and head meshes are found next to the style file.
    let dir = path.parent().unwrap_or(Path::new(""));
    if let Some(m) = &mut style.head_mesh {
        let obj = match &mut m.obj {
            crate::model::obj_head::ObjSource::File(p) => Some(p),
            crate::model::obj_head::ObjSource::Builtin(_) => None,
        };
        for p in obj.into_iter().chain(m.mask.as_mut()) {
            if p.is_relative() {
                *p = dir.join(&*p);
            }
        }
    }
    for l in &mut style.layers {
        if let Hair::Imported(h) = &mut l.hair {
            if h.file.is_relative() {
                h.file = dir.join(&h.file);
            }
        }
    }
    // Without a `name` key the style is named after its file, not after its base preset.
    if !named || style.name.is_empty() {
        style.name = path
            .file_stem()
            .map_or(style.name.clone(), |s| s.to_string_lossy().into_owned());
    }
    Ok(style)
}
