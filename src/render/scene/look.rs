//! How a scene looks: the hair's, skin's and background's colours, the illumination model
//! and its parameters, and the lights.

use crate::shading::Illumination;
use glam::Vec3;

/// Which illumination model shades the hair (the paper's comparison figures).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IlluminationMode {
    /// The paper's combined model (§4), the default.
    Hair,
    /// The original Kajiya-Kay model, eq. (1).
    KajiyaKay,
    /// Lambert/Phong on tubes (Fig. 6a).
    LambertPhong,
    /// Flat colour, no lighting.
    Unlit,
}

impl IlluminationMode {
    /// The `ILLUM_*` value of `glsl/common/shared.glsl`.
    pub fn shader_value(self) -> u32 {
        use crate::shared::*;
        match self {
            IlluminationMode::Hair => ILLUM_HAIR,
            IlluminationMode::KajiyaKay => ILLUM_KAJIYA_KAY,
            IlluminationMode::LambertPhong => ILLUM_LAMBERT_PHONG,
            IlluminationMode::Unlit => ILLUM_UNLIT,
        }
    }
}

/// A directional or point light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Direction towards the light, or its position for a point light.
    pub direction: Vec3,
    /// Point light rather than directional.
    pub point: bool,
    /// RGB intensity.
    pub color: Vec3,
}

/// Colours, materials and lights.
#[derive(Debug, Clone, PartialEq)]
pub struct Look {
    /// Linear RGB hair colour (multiplies the diffuse term).
    pub hair_color: Vec3,
    /// Linear RGB specular colour.
    pub spec_color: Vec3,
    /// Linear RGB skin albedo.
    pub skin_color: Vec3,
    /// Linear RGB background.
    pub background: Vec3,
    /// Parameters of the combined model.
    pub illumination: Illumination,
    /// Which model shades the hair.
    pub mode: IlluminationMode,
    /// Up to `MAX_LIGHTS` lights.
    pub lights: Vec<Light>,
    /// Ambient light La.
    pub ambient: Vec3,
    /// How strongly the scalp under hair takes the hair colour, 0..1.
    pub scalp_tint: f32,
}

impl Default for Look {
    /// Black hair, white highlights, deep brown skin, three lights.
    fn default() -> Look {
        Look {
            hair_color: Vec3::new(0.020, 0.013, 0.010),
            spec_color: Vec3::new(1.0, 1.0, 1.0),
            skin_color: Vec3::new(0.12, 0.062, 0.036),
            background: Vec3::new(0.50, 0.52, 0.56),
            illumination: Illumination::default(),
            mode: IlluminationMode::Hair,
            lights: vec![
                Light {
                    direction: Vec3::new(0.55, 0.75, 0.65),
                    point: false,
                    color: Vec3::splat(2.4),
                },
                Light {
                    direction: Vec3::new(-0.7, 0.25, 0.4),
                    point: false,
                    color: Vec3::new(0.45, 0.5, 0.6),
                },
                Light {
                    direction: Vec3::new(-0.2, 0.5, -1.0),
                    point: false,
                    color: Vec3::splat(0.5),
                },
            ],
            ambient: Vec3::splat(0.35),
            scalp_tint: 1.0,
        }
    }
}

crate::model::names::named! {
    IlluminationMode {
        "hair" => Hair: "the paper's combined model (§4), the default";
        "kajiya-kay" => KajiyaKay: "the original Kajiya-Kay model, eq. (1)";
        "lambert-phong" => LambertPhong: "Lambert/Phong on tubes (Fig. 6a)";
        "unlit" => Unlit: "flat colour, no lighting";
    }
}
