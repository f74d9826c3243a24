//! Hairstyle files (TOML): every key optional, laid over a preset (`base`, default
//! "straight"). Errors name the file, line, column and key, and say what is allowed.

use super::{presets, IlluminationMode, Light, PointMove, Style};
use crate::error::{Error, Result};
use crate::shading::melanin_color;
use glam::Vec3;
use serde::Deserialize;
use std::path::Path;

/// The file's top level.
#[derive(Debug, Default, Deserialize)]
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
}

/// `[curly]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurlyTable {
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
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadTable {
    /// Overall scale.
    pub scale: Option<f32>,
}

/// `[camera]`.
#[derive(Debug, Default, Deserialize)]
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
}

/// `[illumination]`: the combined model's parameters and the mode.
#[derive(Debug, Default, Deserialize)]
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
#[derive(Debug, Deserialize)]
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
#[derive(Debug, Default, Deserialize)]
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
#[derive(Debug, Deserialize)]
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
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StraightTable {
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
}

/// `[[straight.move]]`.
#[derive(Debug, Deserialize)]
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

/// Parses an illumination mode name.
pub fn parse_mode(name: &str) -> Option<IlluminationMode> {
    match name {
        "hair" => Some(IlluminationMode::Hair),
        "kajiya-kay" => Some(IlluminationMode::KajiyaKay),
        "lambert-phong" => Some(IlluminationMode::LambertPhong),
        "unlit" => Some(IlluminationMode::Unlit),
        _ => None,
    }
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
fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    let (table, key) = path.rsplit_once('.').unwrap_or(("", path));
    let table = table.split('[').next().unwrap_or(table);
    let mut current = String::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            current = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
            continue;
        }
        if current == table && t.split('=').next().is_some_and(|k| k.trim() == key) {
            return Some((i + 1, line.find(key).unwrap_or(0) + 1));
        }
    }
    None
}

fn rgb(v: [f32; 3]) -> Vec3 {
    Vec3::from(v)
}

impl StyleFile {
    /// Lays the file over its base preset.
    fn apply(self) -> Result<Style> {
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
        }
        if let Some(c) = self.camera {
            let cam = &mut style.camera;
            cam.yaw = c.yaw.unwrap_or(cam.yaw);
            cam.pitch = c.pitch.unwrap_or(cam.pitch);
            cam.distance = c.distance.unwrap_or(cam.distance);
            cam.fov = c.fov.unwrap_or(cam.fov);
        }
        let look = &mut style.look;
        if let Some(i) = self.illumination {
            if let Some(m) = i.mode {
                look.mode = parse_mode(&m).ok_or_else(|| {
                    Error::Input(format!(
                        "illumination.mode: '{m}' is not a mode; use hair, kajiya-kay, lambert-phong or unlit"
                    ))
                })?;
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
        if let Some(t) = self.straight {
            let hair = style.straight.get_or_insert_with(presets::straight_hair);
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
        }
        if let Some(t) = self.curly {
            use crate::model::curly::{CoilType, CurlyShape, ShellShading};
            let mut c = match t.coil.as_deref() {
                None => style.curly.unwrap_or_else(|| CoilType::T4c.params()),
                Some(name) => {
                    let coil = match name {
                        "4a" => CoilType::T4a,
                        "4b" => CoilType::T4b,
                        "4c" => CoilType::T4c,
                        _ => {
                            return Err(Error::Input(format!(
                                "curly.coil: '{name}' is not a coil type; use 4a, 4b or 4c"
                            )))
                        }
                    };
                    let base = style.curly.unwrap_or_else(|| coil.params());
                    crate::model::curly::CurlyParams {
                        shape: base.shape,
                        height: base.height,
                        shells: base.shells,
                        ..coil.params()
                    }
                }
            };
            if let Some(shape) = t.shape {
                c.shape = match shape.as_str() {
                    "short" => CurlyShape::Short,
                    "afro" => CurlyShape::Afro,
                    "fade" => CurlyShape::Fade,
                    _ => {
                        return Err(Error::Input(format!(
                            "curly.shape: '{shape}' is not a shape; use short, afro or fade"
                        )))
                    }
                };
            }
            if let Some(shading) = t.shading {
                c.shading = match shading.as_str() {
                    "unlit" => ShellShading::Unlit,
                    "self-shadow" => ShellShading::SelfShadow,
                    "full" => ShellShading::Full,
                    _ => {
                        return Err(Error::Input(format!(
                            "curly.shading: '{shading}' is not a shading; use unlit, self-shadow or full"
                        )))
                    }
                };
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
            style.curly = Some(c);
        }
        Ok(style)
    }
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
    let style = file.apply().map_err(with_place)?;
    style.validate().map_err(with_place)?;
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
    if style.name == "straight" || style.name.is_empty() {
        style.name = path
            .file_stem()
            .map_or(style.name.clone(), |s| s.to_string_lossy().into_owned());
    }
    Ok(style)
}
