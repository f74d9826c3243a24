//! The top of a style file and its layers, as serde reads and writes them; the tables
//! with keys of their own are declared with those keys in `keys.rs`.

use serde::{Deserialize, Serialize};

pub use crate::render::scene::keys::braids::{AccessoryTable, BraidsTable};
pub use crate::render::scene::keys::camera::CameraTable;
pub use crate::render::scene::keys::color::ColorTable;
pub use crate::render::scene::keys::curly::CurlyTable;
pub use crate::render::scene::keys::head::HeadTable;
pub use crate::render::scene::keys::illumination::IlluminationTable;
pub use crate::render::scene::keys::imported::ImportedTable;
pub use crate::render::scene::keys::lights::LightTable;
pub use crate::render::scene::keys::region::RegionTable;
pub use crate::render::scene::keys::shadows::ShadowsTable;
pub use crate::render::scene::keys::straight::{ControlTable, MoveTable, StraightTable};
pub use crate::render::scene::keys::{HairColor, SkinColor};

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
