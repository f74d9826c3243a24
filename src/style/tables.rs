//! The top of a style file and its layers, as serde reads and writes them: the scene's own
//! tables (`render::scene::keys`), and each form's table (`HairForm::Table`) both at the top
//! (`[curly]`, laid over the base's first layer of that form) and in `[[layer]]`.

use crate::render::forms::{self, FormTable, HairForm};
use crate::render::scene::keys::{self, Key};
pub use crate::render::scene::keys::{
    CameraTable, ColorTable, HairColor, HeadTable, IlluminationTable, LightTable, RegionTable,
    ShadowsTable, SkinColor,
};
use serde::{Deserialize, Serialize};

/// `StyleFile`, `LayerTable` and `key_tables`, from the forms' list.
macro_rules! file_tables {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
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
            $(
                #[doc = concat!("`[", stringify!($name), "]`: over the base's first layer of it.")]
                pub $name: Option<<$ty as HairForm>::Table>,
            )*
            /// `[shadows]`: hair shadows.
            pub shadows: Option<ShadowsTable>,
            /// `[[layer]]`: further hair layers, each of one form, added after the base's.
            pub layer: Option<Vec<LayerTable>>,
        }

        /// `[[layer]]`: a name and one form's table (`[layer.curly]`).
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        pub struct LayerTable {
            /// Display name (default: the form's name).
            pub name: Option<String>,
            $(
                #[doc = concat!("`[layer.", stringify!($name), "]`.")]
                pub $name: Option<<$ty as HairForm>::Table>,
            )*
        }

        /// Every table's numeric keys, the scene's and each form's, by the heading of their
        /// section in docs/STYLE_FORMAT.md and the prefix their keys are written with there.
        pub fn key_tables() -> Vec<(&'static str, &'static str, &'static [Key])> {
            let mut all = keys::TABLES.to_vec();
            $(all.push((<$ty as HairForm>::HEADING, "", <<$ty as HairForm>::Table as FormTable>::KEYS));)*
            all
        }
    };
}

forms::each_form!(file_tables);
