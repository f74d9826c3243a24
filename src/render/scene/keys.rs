//! The tables of a style file and their keys, each written once (see [`super::table`]):
//! serde reads and writes the tables (`style/file.rs` lays them over a preset,
//! `style/print.rs` fills them), and every numeric key carries its meaning and the values
//! it allows. Validation checks against those ranges, `render --help` quotes them, and
//! docs/STYLE_FORMAT.md's "meaning" and "allowed" columns are generated from them
//! (`tests/style_format.rs` fails when the document and this table disagree, and rewrites
//! it with `AFROHAIR_BLESS=1`).
//!
//! A numeric key's constant is named as the key is spelled (`keys::camera::pitch`).

use super::look::{Light, Look};
use super::region::Region;
use super::shadows::Shadows;
use super::table::tables;
pub use super::table::Key;
use crate::model::head::Head;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use serde::{Deserialize, Serialize};

pub use camera::CameraTable;
pub use color::ColorTable;
pub use head::HeadTable;
pub use illumination::IlluminationTable;
pub use lights::LightTable;
pub use region::RegionTable;
pub use shadows::ShadowsTable;

tables! {
    /// `[head]`.
    head {
        /// `[head]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        HeadTable for Head {
            scale: Option<f32> = "overall head size" 0.5..=2.0 => scale,
            /// `female`, `male` (built-in busts) or `procedural` (the mannequin).
            model: Option<String>,
            /// A head mesh (Wavefront OBJ) in place of the built-in one, relative to the file.
            obj: Option<String>,
            /// Greyscale scalp mask over the OBJ's texture coordinates.
            scalp_mask: Option<String>,
            obj_scale: Option<f32> = "metres per OBJ unit" 0.000001..=1000.0,
            obj_offset_mm: Option<[f32; 3]> = "moves the mesh after scaling" (-5000.0)..=5000.0 each,
            /// `y` or `z`: the OBJ's up axis.
            obj_up: Option<String>,
        }
    }
    /// `[camera]`.
    camera {
        /// `[camera]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        CameraTable for Camera {
            yaw: Option<f32> = "degrees about the vertical; 0 faces the face, 180 the back" (-3600.0)..=3600.0 => yaw,
            pitch: Option<f32> = "degrees above the horizontal" (-89.0)..=89.0 => pitch,
            distance: Option<f32> = "metres from the head" 0.1..=20.0 => distance,
            fov: Option<f32> = "vertical field of view, degrees" 1.0..=150.0 => fov,
            target: Option<[f32; 3]> = "the point looked at, metres (+y up, +z the face)" (-5.0)..=5.0 each => target,
        }
    }
    /// `[illumination]`.
    illumination {
        /// `[illumination]`: the combined model's parameters and the mode.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        IlluminationTable for Illumination {
            /// `hair`, `kajiya-kay`, `lambert-phong` or `unlit`.
            mode: Option<String>,
            ka: Option<f64> = "ambient coefficient" 0.0..=16.0 => ka,
            kd: Option<f64> = "diffuse coefficient" 0.0..=16.0 => kd,
            ks: Option<f64> = "specular coefficient" 0.0..=16.0 => ks,
            n: Option<f64> = "Phong exponent of the specular term" 0.0..=10000.0 => n,
            k: Option<f64> = "excess-brightness exponent of the diffuse term" 0.0..=100.0 => k,
            rho_reflect: Option<f64> = "backward scattering" 0.0..=1.0 => rho_reflect,
            rho_transmit: Option<f64> = "forward scattering" 0.0..=1.0 => rho_transmit,
            multiple: Option<f64> = "multiple scattering: the share of the light blocked by the hair in front that still arrives, diffuse (0: the paper's model)" 0.0..=1.0 => multiple,
        }
    }
    /// `[color]` (its `hair` is checked as [`HAIR_RGB`] or [`MELANIN`]).
    color {
        /// `[color]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ColorTable for Look {
            /// Hair colour.
            hair: Option<HairColor>,
            specular: Option<[f32; 3]> = "specular colour" 0.0..=16.0 each => spec_color,
            skin: Option<SkinColor> = "skin albedo: a tone (`light-brown`, `medium-brown`, `brown`, `dark-brown`, `deep`, `ebony`) or linear `[r, g, b]`" 0.0..=1.0 each,
            background: Option<[f32; 3]> = "background" 0.0..=1.0 each => background,
            scalp_tint: Option<f32> = "how much the scalp under hair takes the hair colour" 0.0..=1.0 => scalp_tint,
        }
    }
    /// `[[lights]]`.
    lights {
        /// `[[lights]]`.
        #[derive(Debug, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        LightTable for Light {
            /// `directional` (default) or `point`.
            kind: Option<String>,
            direction: [f32; 3] = "towards the light, or the point light's position in metres" (-1000.0)..=1000.0 each ("(not zero for a directional light)"),
            color: Option<[f32; 3]> = "RGB intensity" 0.0..=1000.0 each => color,
        }
    }
    /// `[shadows]`.
    shadows {
        /// `[shadows]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ShadowsTable for Shadows {
            /// `osm`, `shadow-map`, `deep-opacity` or `none`.
            mode: Option<String>,
            slices: Option<u32> = "K (`osm`)" 4..=(crate::shared::OSM_MAX_SLICES) => slices,
            resolution: Option<u32> = "the most texels per side of each opacity map (`osm`, `deep-opacity`); an image uses about one per pixel at the hair of the default view, the nearest power of two (512 for 360 rows, 1024 from 720)" 16..=4096 => resolution,
            sigma: Option<f32> = "extinction per unit of accumulated opacity" 0.0..=100.0 => sigma,
            deep_layer_mm: Option<f32> = "thickness of each deep opacity layer, mm" 0.25..=50.0 => deep_layer_mm,
            lights: Option<u32> = "how many lights cast hair shadows (each costs its own map passes, and a lookup in every shaded fragment)" 1..=(crate::shared::MAX_LIGHTS) => lights,
        }
    }
    /// A layer's `region` (its keys are written `region.u` and so on).
    region {
        /// `region = { u = [from, to], v = [from, to], feather = .. }`: where a layer grows.
        #[derive(Debug, Default, Deserialize, Serialize, Clone, Copy)]
        #[serde(deny_unknown_fields)]
        RegionTable for Region {
            u: Option<[f32; 2]> = "`[from, to]` along u" 0.0..=1.0 each ("(from < to)") => u,
            v: Option<[f32; 2]> = "`[from, to]` along v" 0.0..=1.0 each ("(from < to)") => v,
            feather: Option<f32> = "width of the soft edge, scalp units, each side of a bound inside (0, 1)" 0.0..=0.5 => feather,
        }
    }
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

/// A skin colour: a named tone or linear RGB.
#[derive(Debug, Deserialize, Serialize)]
#[serde(untagged)]
pub enum SkinColor {
    /// One of [`SKIN_TONES`].
    Named(String),
    /// Linear RGB albedo.
    Rgb([f32; 3]),
}

/// The named skin tones, lightest to darkest: linear RGB albedo of light brown to very
/// dark skin under afrohair's default three-light rig; `brown` is the presets' default.
pub const SKIN_TONES: &[(&str, [f32; 3])] = &[
    ("light-brown", [0.22, 0.11, 0.06]),
    ("medium-brown", [0.16, 0.08, 0.045]),
    ("brown", [0.12, 0.062, 0.036]),
    ("dark-brown", [0.075, 0.036, 0.021]),
    ("deep", [0.045, 0.022, 0.013]),
    ("ebony", [0.025, 0.013, 0.008]),
];

/// The top level's `ambient`.
pub const AMBIENT: Key = Key {
    name: "ambient",
    meaning: "ambient light La",
    lo: 0.0,
    hi: 16.0,
    each: true,
    note: "",
};

/// `[color]`'s `hair` as linear RGB (its row in the document lists the other ways to give it).
pub const HAIR_RGB: Key = Key {
    name: "hair",
    meaning: "hair colour",
    lo: 0.0,
    hi: 1.0,
    each: true,
    note: "",
};
/// `[color]`'s `hair` as `{ eumelanin, pheomelanin }`: each concentration.
pub const MELANIN: Key = Key {
    meaning: "melanin concentration",
    hi: 50.0,
    each: false,
    ..HAIR_RGB
};

/// The scene's own tables' keys (the forms' tables have their own, `HairForm::KEYS`) by the
/// heading of their section in docs/STYLE_FORMAT.md, and the prefix their keys are written
/// with there.
pub const TABLES: &[(&str, &str, &[Key])] = &[
    ("## Top level", "", &[AMBIENT]),
    ("## `[head]`", "", head::TABLE),
    ("## `[camera]`", "", camera::TABLE),
    ("## `[illumination]`", "", illumination::TABLE),
    ("## `[color]`", "", color::TABLE),
    ("## `[[lights]]`", "", lights::TABLE),
    ("## Layers and regions", "region.", region::TABLE),
    ("## `[shadows]`", "", shadows::TABLE),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::table::BoundTable;

    #[test]
    fn ranges_read_as_in_the_documents() {
        assert_eq!(camera::target.allowed(), "each −5 – 5");
        assert_eq!(shadows::slices.allowed(), "4 – 64");
    }

    #[test]
    fn a_check_names_the_path_and_the_range() {
        let e = camera::fov.check("camera.fov", 200.0f32);
        assert_eq!(
            e.unwrap_err().to_string(),
            "camera.fov must be between 1 and 150, got 200"
        );
        assert!(camera::fov.check("x", f32::NAN).is_err());
        assert!(camera::fov.check("x", 150.0f32).is_ok());
    }

    #[test]
    fn a_bound_key_is_read_written_and_checked_in_its_units() {
        let mut camera = Camera::default();
        let t = camera::CameraTable {
            pitch: Some(12.5),
            target: Some([0.0, 0.1, 0.2]),
            ..Default::default()
        };
        t.lay_over(&mut camera);
        assert_eq!((camera.pitch, camera.target.y), (12.5, 0.1));
        let mut back = camera::CameraTable::default();
        back.fill(&camera);
        assert_eq!(back.pitch, Some(12.5));
        camera.pitch = 95.0;
        let e = camera::CameraTable::check(&camera, "camera").unwrap_err();
        assert_eq!(
            e.to_string(),
            "camera.pitch must be between -89 and 89, got 95"
        );
    }
}
