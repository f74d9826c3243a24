//! Hairstyle files (TOML): every key optional, laid over a preset (`base`, default
//! "straight"). Errors name the file, line, column and key, and say what is allowed.

use super::{presets, Hair, HairLayer, IlluminationMode, Light, PointMove, Region, Style};
use crate::error::{Error, Result};
use crate::shading::melanin_color;
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file's top level.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StyleFile {
    /// Preset the file starts from.
    pub base: Option<String>,
    /// Display name.
    pub name: Option<String>,
    /// Seed of all random variation.
    pub seed: Option<u32>,
    /// `[head]`.
    pub head: Option<HeadTable>,
    /// `[camera]`.
    pub camera: Option<CameraTable>,
    /// `[illumination]`.
    pub illumination: Option<IlluminationTable>,
    /// `[color]`.
    pub color: Option<ColorTable>,
    /// Ambient light La, linear RGB.
    pub ambient: Option<[f32; 3]>,
    /// `[[lights]]`; replaces the base's lights when present.
    pub lights: Option<Vec<LightTable>>,
    /// `[straight]`: straightened hair.
    pub straight: Option<StraightTable>,
    /// `[curly]`: natural curly hair as shells.
    pub curly: Option<CurlyTable>,
    /// `[braids]`: braids or twists.
    pub braids: Option<BraidsTable>,
    /// `[shadows]`: hair shadows.
    pub shadows: Option<ShadowsTable>,
    /// `[[layer]]`: further hair layers, each of one form, added after the base's.
    pub layer: Option<Vec<LayerTable>>,
}

/// `[[layer]]`: one hair layer, holding exactly one of `[layer.straight]`,
/// `[layer.curly]` or `[layer.braids]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LayerTable {
    /// Display name (default: the form's name).
    pub name: Option<String>,
    /// Straightened hair.
    pub straight: Option<StraightTable>,
    /// Natural curly hair.
    pub curly: Option<CurlyTable>,
    /// Braids or twists.
    pub braids: Option<BraidsTable>,
    /// Strands from a `.hair` file.
    pub imported: Option<ImportedTable>,
}

/// `[layer.imported]`: strands read from a `.hair` file.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ImportedTable {
    /// The `.hair` file, relative to the style file.
    pub file: Option<String>,
    /// Metres per file unit.
    pub scale: Option<f32>,
    /// `y` or `z`: the file's up axis.
    pub up: Option<String>,
    /// Offset after scaling, mm.
    pub offset_mm: Option<[f32; 3]>,
    /// Drawn strand width, mm.
    pub width_mm: Option<f32>,
    /// Keep every n-th strand.
    pub every: Option<u32>,
    /// Keep strands rooted in this region of the scalp.
    pub region: Option<RegionTable>,
}

/// `region = { u = [from, to], v = [from, to], feather = .. }`: where a layer grows.
#[derive(Debug, Default, Deserialize, Serialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub struct RegionTable {
    /// Scalp u range, forehead (0) to nape (1).
    pub u: Option<[f32; 2]>,
    /// Scalp v range, left ear (0) to right (1).
    pub v: Option<[f32; 2]>,
    /// Soft edge width, scalp units.
    pub feather: Option<f32>,
}

/// `[shadows]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ShadowsTable {
    /// `osm`, `shadow-map`, `deep-opacity` or `none`.
    pub mode: Option<String>,
    /// Opacity slices K.
    pub slices: Option<u32>,
    /// Map resolution per side.
    pub resolution: Option<u32>,
    /// Extinction per unit opacity.
    pub sigma: Option<f32>,
    /// Deep opacity layer thickness, mm.
    pub deep_layer_mm: Option<f32>,
    /// How many lights cast hair shadows.
    pub lights: Option<u32>,
}

/// `[braids]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BraidsTable {
    /// Where on the scalp this hair grows (default: all of it).
    pub region: Option<RegionTable>,
    /// `cornrows`, `hanging` (box braids or twists) or `free`.
    pub layout: Option<String>,
    /// `braid` (eq. 3, three wisps) or `twist` (eq. 2, two wisps).
    pub curve: Option<String>,
    /// Width of one braid, mm (sets r, k and the wisp radius in proportion).
    pub width_mm: Option<f32>,
    /// Control-curve radius r, mm.
    pub r_mm: Option<f32>,
    /// Tightness k (z = kθ), mm.
    pub k_mm: Option<f32>,
    /// Flattening f of eq. (3).
    pub f: Option<f32>,
    /// Number of wisps.
    pub wisps: Option<u32>,
    /// Wisp radius, mm.
    pub wisp_radius_mm: Option<f32>,
    /// Where a tapered end begins, 0..1.
    pub taper_start: Option<f32>,
    /// `tapered`, `sealed` or `loose`.
    pub end: Option<String>,
    /// Cornrows: rows; hanging: part rows.
    pub rows: Option<u32>,
    /// Hanging: part columns.
    pub columns: Option<u32>,
    /// Cornrows: sideways wave (scalp v).
    pub wave: Option<f32>,
    /// Cornrows: starting width fraction (feed-in).
    pub feed_in: Option<f32>,
    /// Cornrows: hanging tail, cm.
    pub tail_cm: Option<f32>,
    /// Hanging: length, cm.
    pub length_cm: Option<f32>,
    /// Free: spines as lists of [x, y, z] points in metres.
    pub spines: Option<Vec<Vec<[f32; 3]>>>,
    /// Draw the parted-hair scalp cap.
    pub cap: Option<bool>,
}

/// `[curly]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CurlyTable {
    /// Where on the scalp this hair grows (default: all of it).
    pub region: Option<RegionTable>,
    /// `4a`, `4b` or `4c`: starts from that pattern's measured coils and density.
    pub coil: Option<String>,
    /// `short`, `afro` or `fade`.
    pub shape: Option<String>,
    /// `unlit`, `self-shadow` or `full` (Fig. 7).
    pub shading: Option<String>,
    /// Coil radius, mm.
    pub coil_radius_mm: Option<f32>,
    /// Coil pitch, mm.
    pub pitch_mm: Option<f32>,
    /// Strand diameter, mm.
    pub thickness_mm: Option<f32>,
    /// Strands per cm².
    pub density: Option<f32>,
    /// Texture tile side, mm.
    pub tile_mm: Option<f32>,
    /// Hair height, mm.
    pub height_mm: Option<f32>,
    /// Variation 0..1.
    pub randomness: Option<f32>,
    /// Looser region near the scalp, mm.
    pub spongy_mm: Option<f32>,
    /// Phase locking 0..1.
    pub clumping: Option<f32>,
    /// Strands per clump.
    pub clump_size: Option<f32>,
    /// Half-period skip probability.
    pub skip: Option<f32>,
    /// Curl reversal probability.
    pub switchback: Option<f32>,
    /// Number of shells.
    pub shells: Option<u32>,
    /// Innermost shell brightness.
    pub shadow_floor: Option<f32>,
    /// Ramp exponent.
    pub shadow_gamma: Option<f32>,
    /// Silhouette fins.
    pub fins: Option<bool>,
    /// Draw as explicit coiled strands.
    pub explicit: Option<bool>,
}

/// `[head]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct HeadTable {
    /// Overall scale.
    pub scale: Option<f32>,
    /// A head mesh (Wavefront OBJ) in place of the built-in one, relative to the file.
    pub obj: Option<String>,
    /// Greyscale scalp mask over the OBJ's texture coordinates.
    pub scalp_mask: Option<String>,
    /// Metres per OBJ unit.
    pub obj_scale: Option<f32>,
    /// Offset of the OBJ after scaling, mm.
    pub obj_offset_mm: Option<[f32; 3]>,
    /// `y` or `z`: the OBJ's up axis.
    pub obj_up: Option<String>,
}

/// `[camera]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CameraTable {
    /// Degrees; 0 faces the face.
    pub yaw: Option<f32>,
    /// Degrees above the horizontal.
    pub pitch: Option<f32>,
    /// Metres.
    pub distance: Option<f32>,
    /// Vertical field of view, degrees.
    pub fov: Option<f32>,
    /// The point looked at, metres.
    pub target: Option<[f32; 3]>,
}

/// `[illumination]`: the combined model's parameters and the mode.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct IlluminationTable {
    /// `hair`, `kajiya-kay`, `lambert-phong` or `unlit`.
    pub mode: Option<String>,
    /// Ambient coefficient.
    pub ka: Option<f64>,
    /// Diffuse coefficient.
    pub kd: Option<f64>,
    /// Specular coefficient.
    pub ks: Option<f64>,
    /// Phong exponent.
    pub n: Option<f64>,
    /// Excess-brightness exponent.
    pub k: Option<f64>,
    /// ρ_reflect.
    pub rho_reflect: Option<f64>,
    /// ρ_transmit.
    pub rho_transmit: Option<f64>,
}

/// A hair colour: a named preset, linear RGB, or melanin concentrations.
#[derive(Debug, Deserialize, Serialize)]
#[serde(untagged)]
pub enum HairColor {
    /// `"black"`, `"dark-brown"` or `"auburn"`.
    Named(String),
    /// Linear RGB.
    Rgb([f32; 3]),
    /// `{ eumelanin = 8.0, pheomelanin = 0.0 }`.
    Melanin {
        /// Eumelanin concentration.
        eumelanin: f64,
        /// Pheomelanin concentration.
        #[serde(default)]
        pheomelanin: f64,
    },
}

/// `[color]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ColorTable {
    /// Hair colour.
    pub hair: Option<HairColor>,
    /// Specular colour, linear RGB.
    pub specular: Option<[f32; 3]>,
    /// Skin albedo, linear RGB.
    pub skin: Option<[f32; 3]>,
    /// Background, linear RGB.
    pub background: Option<[f32; 3]>,
    /// How much the scalp under hair takes the hair colour, 0..1.
    pub scalp_tint: Option<f32>,
}

/// `[[lights]]`.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LightTable {
    /// `directional` (default) or `point`.
    pub kind: Option<String>,
    /// Towards the light, or its position for a point light.
    pub direction: [f32; 3],
    /// RGB intensity (default 1, 1, 1).
    pub color: Option<[f32; 3]>,
}

/// `[straight]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StraightTable {
    /// Where on the scalp this hair grows (default: all of it).
    pub region: Option<RegionTable>,
    /// Control hairs.
    pub control_hairs: Option<u32>,
    /// Total strands.
    pub strands: Option<u32>,
    /// Length, cm.
    pub length_cm: Option<f32>,
    /// Scalp v of the parting.
    pub part: Option<f32>,
    /// Root stand-off, 0..1.
    pub lift: Option<f32>,
    /// Gravity against stiffness, 0..1.
    pub gravity: Option<f32>,
    /// Drawn strand width, mm.
    pub width_mm: Option<f32>,
    /// Relative length variation.
    pub length_jitter: Option<f32>,
    /// Tip looseness, mm.
    pub frizz_mm: Option<f32>,
    /// Where the tip taper starts along the strand.
    pub taper_start: Option<f32>,
    /// Strands to delete.
    pub delete: Option<Vec<u32>>,
    /// Point moves.
    #[serde(rename = "move")]
    pub moves: Option<Vec<MoveTable>>,
    /// `[[straight.control]]`: control hairs given by hand.
    pub control: Option<Vec<ControlTable>>,
}

/// `[[straight.control]]`: one control hair.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ControlTable {
    /// Root in scalp coordinates (u from the forehead to the nape, v from ear to ear).
    pub root: [f32; 2],
    /// The curve's points after the root, as offsets from the root in mm.
    pub points_mm: Vec<[f32; 3]>,
}

/// `[[straight.move]]`.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MoveTable {
    /// Strand index.
    pub strand: u32,
    /// Control point 1..=15.
    pub point: u32,
    /// Offset, mm.
    pub offset_mm: [f32; 3],
}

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
fn enum_value<T: super::names::Named>(key: &str, name: &str) -> Result<T> {
    T::from_name(name).ok_or_else(|| {
        Error::Input(format!(
            "{key}: '{name}' is not allowed; use one of {}",
            T::names()
        ))
    })
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// "did you mean" for toml's "unknown field `x`, expected one of `a`, `b`" messages.
fn suggest(message: &str) -> Option<String> {
    let unknown = message.split("unknown field `").nth(1)?.split('`').next()?;
    let expected = message.split("expected").nth(1)?;
    let best = expected
        .split('`')
        .skip(1)
        .step_by(2)
        .min_by_key(|cand| edit_distance(unknown, cand))?;
    (edit_distance(unknown, best) <= 3).then(|| format!("did you mean `{best}`?"))
}

/// 1-based line and column of `table.key` in the source, by a light scan of the text.
/// Line and column of key path `path` in `text`: `camera.pitch`, `lights[1].color` (the
/// second `[[lights]]` table) or `straight.move[0].point`; a path naming a table alone
/// (`straight.move[0]`) points at that table's header.
fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    // `name[i]` → (name, Some(i)).
    let indexed = |p: &str| match p.split_once('[') {
        Some((name, rest)) => (
            name.to_string(),
            rest.trim_end_matches(']').parse::<usize>().ok(),
        ),
        None => (p.to_string(), None),
    };
    let find = |table: &str, index: Option<usize>, key: Option<&str>| {
        let (mut current, mut seen) = (String::new(), 0usize);
        for (i, line) in text.lines().enumerate() {
            let t = line.trim();
            if t.starts_with('[') {
                current = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
                if current == table {
                    seen += 1;
                    if key.is_none() && index.is_none_or(|n| seen == n + 1) {
                        return Some((i + 1, 1));
                    }
                }
                continue;
            }
            let here = current == table && index.is_none_or(|n| seen == n + 1);
            if let Some(k) = key {
                if here && t.split('=').next().is_some_and(|x| x.trim() == k) {
                    return Some((i + 1, line.find(k).unwrap_or(0) + 1));
                }
            }
        }
        None
    };
    // `layer[2].straight.width_mm`: look inside the third `[[layer]]` block, whose
    // sub-tables are headed `[layer.straight]`, `[[layer.straight.control]]`.
    if let Some(rest) = path.strip_prefix("layer[") {
        let (k, inner) = match rest.split_once("].") {
            Some((k, inner)) => (k, Some(inner)),
            None => (rest.trim_end_matches(']'), None),
        };
        let k: usize = k.parse().ok()?;
        let lines: Vec<&str> = text.lines().collect();
        let starts: Vec<usize> = (0..lines.len())
            .filter(|&i| {
                lines[i]
                    .trim()
                    .trim_matches(|c| c == '[' || c == ']')
                    .trim()
                    == "layer"
                    && lines[i].trim().starts_with("[[")
            })
            .collect();
        let first = *starts.get(k)?;
        let block: Vec<String> = lines[first + 1..]
            .iter()
            .take_while(|l| {
                let t = l.trim();
                !t.starts_with('[')
                    || t.trim_matches(|c| c == '[' || c == ']')
                        .trim()
                        .starts_with("layer.")
            })
            .map(|l| {
                let t = l.trim_start();
                if t.starts_with('[') {
                    l.replacen("layer.", "", 1)
                } else {
                    l.to_string()
                }
            })
            .collect();
        let sub = block.join("\n");
        return match inner.and_then(|inner| locate(&sub, inner)) {
            Some((line, col)) => Some((first + 1 + line, col)),
            None => Some((first + 1, 1)),
        };
    }
    // `lights[1].color.y` is a component of the `color` key.
    let path = ["x", "y", "z"]
        .iter()
        .find_map(|c| path.strip_suffix(&format!(".{c}")))
        .unwrap_or(path);
    let (table, key) = path.rsplit_once('.').unwrap_or(("", path));
    let (table, index) = indexed(table);
    find(&table, index, Some(key))
        .or_else(|| {
            let (whole, index) = indexed(path);
            find(&whole, index, None)
        })
        // `straight.region.u` is a field of the inline table `region`: try its parent.
        .or_else(|| {
            path.rsplit_once('.')
                .and_then(|(parent, _)| locate(text, parent))
        })
}

fn rgb(v: [f32; 3]) -> Vec3 {
    Vec3::from(v)
}

impl StyleFile {
    /// Lays the file over its base preset. Also gives, per layer, the key path of the
    /// table that set it (`straight`, `layer[2].braids`), for error messages.
    fn apply(self) -> Result<(Style, Vec<Option<String>>)> {
        let base = self.base.as_deref().unwrap_or("straight");
        let mut style = presets::preset(base).map_err(|e| Error::Input(format!("base: {e}")))?;
        if let Some(n) = self.name {
            style.name = n;
        }
        if let Some(s) = self.seed {
            style.seed = s;
        }
        if let Some(h) = self.head {
            style.head.scale = h.scale.unwrap_or(style.head.scale);
            let others = h.scalp_mask.is_some()
                || h.obj_scale.is_some()
                || h.obj_offset_mm.is_some()
                || h.obj_up.is_some();
            match h.obj {
                Some(obj) => {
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
                        obj: obj.into(),
                        mask: h.scalp_mask.map(Into::into),
                        scale: h.obj_scale.unwrap_or(1.0),
                        offset: h.obj_offset_mm.map_or(Vec3::ZERO, |o| rgb(o) / 1000.0),
                        z_up,
                    });
                }
                None if others => {
                    return Err(Error::Input(
                        "head: scalp_mask, obj_scale, obj_offset_mm and obj_up go with obj = \"head.obj\"".into(),
                    ))
                }
                None => {}
            }
        }
        if let Some(c) = self.camera {
            let cam = &mut style.camera;
            cam.yaw = c.yaw.unwrap_or(cam.yaw);
            cam.pitch = c.pitch.unwrap_or(cam.pitch);
            cam.distance = c.distance.unwrap_or(cam.distance);
            cam.fov = c.fov.unwrap_or(cam.fov);
            cam.target = c.target.map_or(cam.target, rgb);
        }
        let look = &mut style.look;
        if let Some(i) = self.illumination {
            if let Some(m) = i.mode {
                look.mode = enum_value::<IlluminationMode>("illumination.mode", &m)?;
            }
            let m = &mut look.illumination;
            m.ka = i.ka.unwrap_or(m.ka);
            m.kd = i.kd.unwrap_or(m.kd);
            m.ks = i.ks.unwrap_or(m.ks);
            m.n = i.n.unwrap_or(m.n);
            m.k = i.k.unwrap_or(m.k);
            m.rho_reflect = i.rho_reflect.unwrap_or(m.rho_reflect);
            m.rho_transmit = i.rho_transmit.unwrap_or(m.rho_transmit);
        }
        if let Some(c) = self.color {
            match c.hair {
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
                        if !c.is_finite() || !(0.0..=50.0).contains(&c) {
                            return Err(Error::Input(format!(
                                "color.hair.{what} must be between 0 and 50, got {c}"
                            )));
                        }
                    }
                    let (a, s) = melanin_color(eumelanin, pheomelanin);
                    look.hair_color = a.as_vec3();
                    look.spec_color = s.as_vec3();
                }
                None => {}
            }
            look.spec_color = c.specular.map_or(look.spec_color, rgb);
            look.skin_color = c.skin.map_or(look.skin_color, rgb);
            look.background = c.background.map_or(look.background, rgb);
            look.scalp_tint = c.scalp_tint.unwrap_or(look.scalp_tint);
        }
        if let Some(a) = self.ambient {
            look.ambient = rgb(a);
        }
        if let Some(lights) = self.lights {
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
                    Ok(Light {
                        direction: rgb(l.direction),
                        point,
                        color: l.color.map_or(Vec3::ONE, rgb),
                    })
                })
                .collect::<Result<_>>()?;
        }
        if let Some(t) = self.shadows {
            let s = &mut style.shadows;
            if let Some(m) = t.mode {
                s.mode = enum_value::<super::ShadowMode>("shadows.mode", &m)?;
            }
            s.slices = t.slices.unwrap_or(s.slices);
            s.resolution = t.resolution.unwrap_or(s.resolution);
            s.sigma = t.sigma.unwrap_or(s.sigma);
            s.deep_layer_mm = t.deep_layer_mm.unwrap_or(s.deep_layer_mm);
            s.lights = t.lights.unwrap_or(s.lights);
        }
        let mut paths: Vec<Option<String>> = vec![None; style.layers.len()];
        if let Some(mut t) = self.straight {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "straight", region, |h| {
                Ok(Hair::Straight(straight_from(
                    t,
                    match h {
                        Some(Hair::Straight(x)) => Some(x),
                        _ => None,
                    },
                )))
            })?;
        }
        if let Some(mut t) = self.braids {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "braids", region, |h| {
                let base = match h {
                    Some(Hair::Braids(x)) => Some(x),
                    _ => None,
                };
                Ok(Hair::Braids(braids_from(t, base, "braids")?))
            })?;
        }
        if let Some(mut t) = self.curly {
            let region = t.region.take();
            set_top(&mut style, &mut paths, "curly", region, |h| {
                let base = match h {
                    Some(Hair::Curly(x)) => Some(x),
                    _ => None,
                };
                Ok(Hair::Curly(curly_from(t, base, "curly")?))
            })?;
        }
        for (k, l) in self.layer.unwrap_or_default().into_iter().enumerate() {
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
            style.layers.push(HairLayer {
                name: l.name.unwrap_or_else(|| form.to_string()),
                region,
                hair,
            });
            paths.push(Some(format!("layer[{k}].{form}")));
        }
        Ok((style, paths))
    }
}

/// Lays a top-level `[straight]`, `[curly]` or `[braids]` table over the first layer of its
/// form, or adds a whole-scalp layer when the base has none.
fn set_top(
    style: &mut Style,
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
fn imported_from(t: ImportedTable, p: &str) -> Result<super::ImportedHair> {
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
    Ok(super::ImportedHair {
        file: file.into(),
        scale: t.scale.unwrap_or(0.01),
        z_up,
        offset: t.offset_mm.map_or(Vec3::ZERO, |o| rgb(o) / 1000.0),
        width: t.width_mm.map_or(0.0002, |w| w / 1000.0),
        every: t.every.unwrap_or(1),
    })
}

/// A region from its table, over `base`.
fn region_from(t: RegionTable, base: Region) -> Region {
    Region {
        u: t.u.unwrap_or(base.u),
        v: t.v.unwrap_or(base.v),
        feather: t.feather.unwrap_or(base.feather),
    }
}

/// Straight hair from its table, over `base` (or the straight preset's hair).
fn straight_from(t: StraightTable, base: Option<super::StraightHair>) -> super::StraightHair {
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
    c.shells = t.shells.unwrap_or(c.shells);
    c.fins = t.fins.unwrap_or(c.fins);
    c.explicit = t.explicit.unwrap_or(c.explicit);
    Ok(c)
}

fn braids_from(
    t: BraidsTable,
    base: Option<super::BraidHair>,
    p: &str,
) -> Result<super::BraidHair> {
    use crate::model::braids::{CurveParams, EndStyle, Layout};
    let mut b = base.unwrap_or(super::BraidHair {
        layout: Layout::Hanging {
            rows: 11,
            columns: 14,
            length: 0.3,
        },
        curve: CurveParams::braid(0.01),
        cap: true,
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
        (Some("cornrows"), _) | (None, Layout::Cornrows { .. }) => {
            let (rows0, wave0, feed0, tail0) = match old {
                Layout::Cornrows {
                    rows,
                    wave,
                    feed_in,
                    tail,
                } => (rows, wave, feed_in, tail),
                _ => (10, 0.0, 0.45, 0.0),
            };
            Layout::Cornrows {
                rows: t.rows.unwrap_or(rows0),
                wave: t.wave.unwrap_or(wave0),
                feed_in: t.feed_in.unwrap_or(feed0),
                tail: t.tail_cm.map_or(tail0, |v| v / 100.0),
            }
        }
        (Some("hanging"), _) | (None, Layout::Hanging { .. }) => {
            let (r0, c0, l0) = match old {
                Layout::Hanging {
                    rows,
                    columns,
                    length,
                } => (rows, columns, length),
                _ => (11, 14, 0.3),
            };
            Layout::Hanging {
                rows: t.rows.unwrap_or(r0),
                columns: t.columns.unwrap_or(c0),
                length: t.length_cm.map_or(l0, |v| v / 100.0),
            }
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
                "{p}.layout: '{l}' is not a layout; use cornrows, hanging or free"
            )))
        }
    };
    b.cap = t.cap.unwrap_or(b.cap);
    Ok(b)
}

/// Parses and validates a style from TOML text; `origin` names it in messages.
pub fn parse(text: &str, origin: &str) -> Result<Style> {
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
    let (style, paths) = file.apply().map_err(with_place)?;
    style
        .validate_with(|i, form| paths[i].clone().unwrap_or_else(|| form.to_string()))
        .map_err(with_place)?;
    Ok(style)
}

/// Reads, parses and validates a style file.
pub fn load(path: &Path) -> Result<Style> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        action: "read",
        path: path.to_path_buf(),
        source,
    })?;
    let mut style = parse(&text, &path.display().to_string())?;
    // Imported hair files and head meshes are found next to the style file.
    let dir = path.parent().unwrap_or(Path::new(""));
    if let Some(m) = &mut style.head_mesh {
        for p in std::iter::once(&mut m.obj).chain(m.mask.as_mut()) {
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
    let named = toml::from_str::<toml::Table>(&text).is_ok_and(|t| t.contains_key("name"));
    if !named || style.name.is_empty() {
        style.name = path
            .file_stem()
            .map_or(style.name.clone(), |s| s.to_string_lossy().into_owned());
    }
    Ok(style)
}
