//! The tables of a style file, as serde reads and writes them: every key optional, the
//! names as the file spells them. `file.rs` lays them over a preset; `print.rs` fills
//! them from a style.

use serde::{Deserialize, Serialize};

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
