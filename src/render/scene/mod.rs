//! The scene the renderer takes: a head, layers of hair, a look, lights, shadows and a
//! camera, resolved from a style file by [`crate::style`] or built in code. Its keys (the
//! names, meanings and ranges a style file gives them) are declared in [`keys`], and
//! [`Scene::validate`] checks every value against them before any GPU work.

pub mod keys;
pub mod table;
mod validate;

use crate::model::braids::{CurveParams, Layout};
use crate::model::control_hairs::CombParams;
use crate::model::curly::CurlyParams;
use crate::model::head::Head;
use crate::model::smoothstep;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use glam::Vec3;

/// Most strands a style may ask for (a real GPU must manage 200,000).
pub const MAX_STRANDS: u32 = 2_000_000;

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

/// A point move on one strand (paper §3.2, "stray strands").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMove {
    /// Strand index.
    pub strand: u32,
    /// Control point, 1..=15.
    pub point: u32,
    /// Offset in metres.
    pub offset: Vec3,
}

/// Straightened hair grown from control hairs (paper §3.2).
#[derive(Debug, Clone, PartialEq)]
pub struct StraightHair {
    /// How the control hairs are combed.
    pub comb: CombParams,
    /// Total strands (the paper: 68 × 40 = 2720).
    pub strands: u32,
    /// Strand width in metres (one drawn strand stands for several real ones).
    pub width: f32,
    /// Relative length variation between strands.
    pub length_jitter: f32,
    /// Looseness at the tips, metres.
    pub frizz: f32,
    /// Strand parameter where the tip taper starts.
    pub taper_start: f32,
    /// Strands to delete.
    pub deleted: Vec<u32>,
    /// Control points to move.
    pub moves: Vec<PointMove>,
    /// Control hairs given by hand; when there are any they replace the combed ones.
    pub controls: Vec<crate::model::control_hairs::ExplicitControl>,
}

/// Braids or twists as generalized cylinders (paper §3.3), over a parted-hair scalp cap.
#[derive(Debug, Clone, PartialEq)]
pub struct BraidHair {
    /// Where the braids lie.
    pub layout: Layout,
    /// Their control curve and wisps.
    pub curve: CurveParams,
    /// Draw the scalp cap with partings from the layout.
    pub cap: bool,
    /// Beads, cuffs and bands worn on the braids.
    pub accessories: Vec<crate::model::accessories::Accessory>,
}

/// How hair shadows are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShadowMode {
    /// Opacity shadow maps (Kim & Neumann 2001) for the key light.
    Osm,
    /// A classic 2048² depth shadow map with 3×3 PCF, as the paper used (§4, Fig. 6c).
    ShadowMap,
    /// Deep opacity maps (Yuksel & Keyser 2008): a depth map, then opacity layers that
    /// start at each texel's nearest hair.
    DeepOpacity,
    /// No hair shadows.
    None,
}

impl ShadowMode {
    /// The mode's value in `frame.shadow.x` (`SHADOW_*` in `glsl/common/shared.glsl`).
    pub fn shader_value(self) -> u32 {
        use crate::shared::{SHADOW_DEEP, SHADOW_MAP, SHADOW_NONE, SHADOW_OSM};
        match self {
            ShadowMode::Osm => SHADOW_OSM,
            ShadowMode::ShadowMap => SHADOW_MAP,
            ShadowMode::DeepOpacity => SHADOW_DEEP,
            ShadowMode::None => SHADOW_NONE,
        }
    }
}

/// Hair shadows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shadows {
    /// Which method.
    pub mode: ShadowMode,
    /// Opacity slices K, 4..=64.
    pub slices: u32,
    /// Texels per side of each map, up to 4096.
    pub resolution: u32,
    /// Extinction σ per unit of accumulated opacity: transmittance = exp(−σ·opacity).
    pub sigma: f32,
    /// Thickness of each deep opacity layer, mm.
    pub deep_layer_mm: f32,
    /// How many lights cast hair shadows, each with its own maps: the first this many of
    /// `[[lights]]` (1 = the key light only).
    pub lights: u32,
    /// Accumulate opacity slices by layered rendering (gl_Layer from the vertex stage, one
    /// instance per RGBA layer) instead of four render targets per pass. Strands only; a
    /// measurement for `afrohair bench --osm-accumulate layered`.
    pub layered: bool,
}

impl Shadows {
    /// Opacity slices the mode accumulates: K for OSM; for deep opacity maps one pass of
    /// layers (they follow the hair, so a few suffice); none otherwise.
    pub fn slices_used(&self) -> u32 {
        match self.mode {
            ShadowMode::Osm => self.slices,
            ShadowMode::DeepOpacity => {
                crate::shared::OSM_PER_TARGET * crate::shared::OSM_TARGETS_PER_PASS
            }
            ShadowMode::ShadowMap | ShadowMode::None => 0,
        }
    }

    /// Array layers of one light's opacity slices (four slices to an RGBA layer, in whole
    /// accumulation passes), as `glsl/common/osm.glsl` indexes them.
    pub fn layers_per_light(&self) -> u32 {
        use crate::shared::{OSM_PER_TARGET, OSM_TARGETS_PER_PASS};
        self.slices_used()
            .div_ceil(OSM_PER_TARGET * OSM_TARGETS_PER_PASS)
            * OSM_TARGETS_PER_PASS
    }
}

impl Default for Shadows {
    /// OSM with 16 slices at 1024², σ = 1.2: a strand layer of opacity 0.6 lets half the
    /// light through, so light dies out over a few layers, as in dense dark hair.
    fn default() -> Self {
        Shadows {
            mode: ShadowMode::Osm,
            slices: 16,
            resolution: 1024,
            sigma: 1.2,
            deep_layer_mm: 4.0,
            lights: 1,
            layered: false,
        }
    }
}

/// Where on the scalp a layer grows: a (u, v) rectangle with soft edges. u runs from the
/// forehead (0) to the nape (1), v from the left ear (0) to the right (1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// u from, to.
    pub u: [f32; 2],
    /// v from, to.
    pub v: [f32; 2],
    /// Width of the soft edge, in scalp units, on each side of a bound inside (0, 1).
    pub feather: f32,
}

impl Region {
    /// The whole scalp.
    pub const ALL: Region = Region {
        u: [0.0, 1.0],
        v: [0.0, 1.0],
        feather: 0.02,
    };

    /// Whether the region is the whole scalp.
    pub fn is_all(&self) -> bool {
        self.u[0] <= 0.0 && self.v[0] <= 0.0 && self.u[1] >= 1.0 && self.v[1] >= 1.0
    }

    /// How much of the layer grows at `uv`: 1 inside, 0 outside, smooth across the edge.
    /// Bounds at 0 or 1 have no edge (the scalp ends there anyway).
    pub fn weight(&self, uv: glam::Vec2) -> f32 {
        let f = self.feather.max(1e-4);
        let side = |x: f32, [lo, hi]: [f32; 2]| {
            let up = if lo <= 0.0 {
                1.0
            } else {
                smoothstep(lo - f, lo + f, x)
            };
            let down = if hi >= 1.0 {
                1.0
            } else {
                1.0 - smoothstep(hi - f, hi + f, x)
            };
            up * down
        };
        side(uv.x, self.u) * side(uv.y, self.v)
    }
}

impl Default for Region {
    fn default() -> Self {
        Region::ALL
    }
}

/// One of the paper's three forms of hair.
#[derive(Debug, Clone, PartialEq)]
pub enum Hair {
    /// Straightened hair grown from control hairs (§3.2).
    Straight(StraightHair),
    /// Natural curly hair as textured shells, or as explicit coils (§3.1).
    Curly(CurlyParams),
    /// Braids or twists as generalized cylinders over a parted-hair cap (§3.3).
    Braids(BraidHair),
    /// Explicit strands read from a `.hair` file (someone else's hair model).
    Imported(ImportedHair),
}

/// Strands imported from a `.hair` file, drawn as they are (resampled to the strand pass's
/// points), through the same strand pass and shadows as straightened hair.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedHair {
    /// The `.hair` file.
    pub file: std::path::PathBuf,
    /// Metres per unit of the file (Yuksel's models are in centimetres: 0.01).
    pub scale: f32,
    /// The file's up axis is +z (as in Yuksel's models), not +y.
    pub z_up: bool,
    /// Moved by this after scaling, metres.
    pub offset: Vec3,
    /// Drawn strand width, metres (per-point thickness in the file scales it).
    pub width: f32,
    /// Keep every n-th strand (1: all).
    pub every: u32,
}

impl Hair {
    /// The form's name, as the style file's table is called.
    pub fn form(&self) -> &'static str {
        match self {
            Hair::Straight(_) => "straight",
            Hair::Curly(_) => "curly",
            Hair::Braids(_) => "braids",
            Hair::Imported(_) => "imported",
        }
    }
}

/// A layer of hair: one form, grown over one region of the scalp. A style has any number,
/// of any form; they draw over each other in order within each form's pass.
#[derive(Debug, Clone, PartialEq)]
pub struct HairLayer {
    /// Shown in the viewer and in messages.
    pub name: String,
    /// Where on the scalp it grows.
    pub region: Region,
    /// What grows there.
    pub hair: Hair,
}

impl HairLayer {
    /// A layer over the whole scalp, named for its form.
    pub fn new(hair: Hair) -> HairLayer {
        HairLayer {
            name: hair.form().to_string(),
            region: Region::ALL,
            hair,
        }
    }
}

/// Everything needed to render one hairstyle: what a style file resolves into.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Preset or file name, for messages.
    pub name: String,
    /// The head.
    pub head: Head,
    /// A head mesh from an OBJ file in place of the built-in head's, if any.
    pub head_mesh: Option<crate::model::obj_head::HeadMesh>,
    /// The default camera.
    pub camera: Camera,
    /// Colours and lights.
    pub look: Look,
    /// The hair, layer by layer (none for a bald head).
    pub layers: Vec<HairLayer>,
    /// Hair shadows.
    pub shadows: Shadows,
    /// Seed of all random variation.
    pub seed: u32,
}

/// `$get` and `$get_mut` on `Hair` (the hair, if it is of that form) and on `Scene` (the
/// first layer of that form's hair).
macro_rules! of_form {
    ($($form:ident($ty:ty): $get:ident, $get_mut:ident;)*) => {
        impl Hair {
            $(
                #[doc = concat!("The hair, if it is `", stringify!($form), "`.")]
                pub fn $get(&self) -> Option<&$ty> {
                    match self {
                        Hair::$form(h) => Some(h),
                        _ => None,
                    }
                }

                #[doc = concat!("The hair, if it is `", stringify!($form), "`, to edit.")]
                pub fn $get_mut(&mut self) -> Option<&mut $ty> {
                    match self {
                        Hair::$form(h) => Some(h),
                        _ => None,
                    }
                }
            )*
        }

        impl Scene {
            $(
                #[doc = concat!("The first `", stringify!($form), "` layer's hair, if any.")]
                pub fn $get(&self) -> Option<&$ty> {
                    self.layers.iter().find_map(|l| l.hair.$get())
                }

                #[doc = concat!("The first `", stringify!($form), "` layer's hair, to edit.")]
                pub fn $get_mut(&mut self) -> Option<&mut $ty> {
                    self.layers.iter_mut().find_map(|l| l.hair.$get_mut())
                }
            )*
        }
    };
}

of_form! {
    Straight(StraightHair): straight, straight_mut;
    Curly(CurlyParams): curly, curly_mut;
    Braids(BraidHair): braids, braids_mut;
}

impl Scene {
    /// Draws the style on a built-in head (the procedural one, or a bust), in place of its
    /// own.
    pub fn set_head(&mut self, choice: crate::model::heads::HeadChoice) {
        self.head_mesh = crate::model::obj_head::HeadMesh::builtin(choice);
    }

    /// Removes every layer of `form` (`straight`, `curly` or `braids`).
    pub fn remove_form(&mut self, form: &str) {
        self.layers.retain(|l| l.hair.form() != form);
    }

    /// Adds a layer of `hair` over the whole scalp.
    pub fn add(&mut self, hair: Hair) {
        self.layers.push(HairLayer::new(hair));
    }
}

crate::model::names::named! {
    IlluminationMode {
        "hair" => Hair: "the paper's combined model (§4), the default";
        "kajiya-kay" => KajiyaKay: "the original Kajiya-Kay model, eq. (1)";
        "lambert-phong" => LambertPhong: "Lambert/Phong on tubes (Fig. 6a)";
        "unlit" => Unlit: "flat colour, no lighting";
    }
    ShadowMode {
        "osm" => Osm: "opacity shadow maps (Kim & Neumann 2001)";
        "shadow-map" => ShadowMap: "a classic 2048² depth shadow map with 3×3 PCF, as the paper used";
        "deep-opacity" => DeepOpacity: "deep opacity maps (Yuksel & Keyser 2008)";
        "none" => None: "no hair shadows";
    }
}
