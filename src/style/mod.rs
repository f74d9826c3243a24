//! Hairstyles: what to render, validated before any GPU work. Presets live in [`presets`].

mod diagnostics;
pub mod file;
pub mod names;
pub mod presets;
pub mod print;
pub mod tables;
pub mod values;

use crate::error::{Error, Result};
use crate::model::braids::{CurveParams, Layout};
use crate::model::control_hairs::CombParams;
use crate::model::curly::CurlyParams;
use crate::model::head::Head;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use crate::shared::{CONTROL_POINTS, MAX_LIGHTS, MAX_STRAND_EDITS};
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

fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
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

/// Everything needed to render one hairstyle.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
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

fn check_range(what: &str, value: f32, lo: f32, hi: f32) -> Result<()> {
    if !value.is_finite() {
        return Err(Error::Input(format!(
            "{what} must be a finite number, got {value}"
        )));
    }
    if value < lo || value > hi {
        return Err(Error::Input(format!(
            "{what} must be between {lo} and {hi}, got {value}"
        )));
    }
    Ok(())
}

fn check_vec(what: &str, v: Vec3, lo: f32, hi: f32) -> Result<()> {
    for (axis, c) in ["x", "y", "z"].iter().zip(v.to_array()) {
        check_range(&format!("{what}.{axis}"), c, lo, hi)?;
    }
    Ok(())
}

impl Style {
    /// Checks every value; the message names the field and what is allowed. Layer `i`'s
    /// keys are named `layer[i].<form>.<key>`.
    pub fn validate(&self) -> Result<()> {
        self.validate_with(|i, form| format!("layer[{i}].{form}"))
    }

    /// [`Style::validate`], with layer `i`'s key path (as `straight` or `layer[2].braids`)
    /// given by `path(i, form)`, so that a file's errors name the table that set it.
    pub fn validate_with(&self, path: impl Fn(usize, &str) -> String) -> Result<()> {
        check_range("head.scale", self.head.scale, 0.5, 2.0)?;
        if let Some(m) = &self.head_mesh {
            check_range("head.obj_scale", m.scale, 1e-6, 1000.0)?;
            check_vec("head.obj_offset_mm", m.offset * 1000.0, -5000.0, 5000.0)?;
        }
        let c = &self.camera;
        check_range("camera.yaw", c.yaw, -3600.0, 3600.0)?;
        check_range("camera.pitch", c.pitch, -89.0, 89.0)?;
        check_range("camera.distance", c.distance, 0.1, 20.0)?;
        check_range("camera.fov", c.fov, 1.0, 150.0)?;
        check_vec("camera.target", c.target, -5.0, 5.0)?;
        let l = &self.look;
        check_vec("color.hair", l.hair_color, 0.0, 1.0)?;
        check_vec("color.specular", l.spec_color, 0.0, 16.0)?;
        check_vec("color.skin", l.skin_color, 0.0, 1.0)?;
        check_vec("ambient", l.ambient, 0.0, 16.0)?;
        check_range("color.scalp_tint", l.scalp_tint, 0.0, 1.0)?;
        let m = &l.illumination;
        for (what, v, lo, hi) in [
            ("illumination.ka", m.ka, 0.0, 16.0),
            ("illumination.kd", m.kd, 0.0, 16.0),
            ("illumination.ks", m.ks, 0.0, 16.0),
            ("illumination.n", m.n, 0.0, 10000.0),
            ("illumination.k", m.k, 0.0, 100.0),
            ("illumination.rho_reflect", m.rho_reflect, 0.0, 1.0),
            ("illumination.rho_transmit", m.rho_transmit, 0.0, 1.0),
        ] {
            check_range(what, v as f32, lo, hi)?;
        }
        if l.lights.len() > MAX_LIGHTS as usize {
            return Err(Error::Input(format!(
                "at most {MAX_LIGHTS} lights are allowed, got {}",
                l.lights.len()
            )));
        }
        for (i, light) in l.lights.iter().enumerate() {
            check_vec(
                &format!("lights[{i}].direction"),
                light.direction,
                -1e3,
                1e3,
            )?;
            check_vec(&format!("lights[{i}].color"), light.color, 0.0, 1e3)?;
            if !light.point && light.direction.length() < 1e-6 {
                return Err(Error::Input(format!(
                    "lights[{i}].direction must not be zero"
                )));
            }
        }
        let s = &self.shadows;
        if !(4..=crate::shared::OSM_MAX_SLICES).contains(&s.slices) {
            return Err(Error::Input(format!(
                "shadows.slices must be between 4 and {}, got {}",
                crate::shared::OSM_MAX_SLICES,
                s.slices
            )));
        }
        if !(16..=4096).contains(&s.resolution) {
            return Err(Error::Input(format!(
                "shadows.resolution must be between 16 and 4096, got {}",
                s.resolution
            )));
        }
        check_range("shadows.sigma", s.sigma, 0.0, 100.0)?;
        check_range("shadows.deep_layer_mm", s.deep_layer_mm, 0.25, 50.0)?;
        if s.layered
            && self
                .layers
                .iter()
                .any(|l| !matches!(l.hair, Hair::Straight(_) | Hair::Imported(_)))
        {
            return Err(Error::Input(
                "shadows: layered accumulation draws strands only; this style has other hair"
                    .into(),
            ));
        }
        if !(1..=MAX_LIGHTS).contains(&s.lights) {
            return Err(Error::Input(format!(
                "shadows.lights must be between 1 and {MAX_LIGHTS}, got {}",
                s.lights
            )));
        }
        for (i, layer) in self.layers.iter().enumerate() {
            let p = path(i, layer.hair.form());
            validate_region(&p, &layer.region)?;
            match &layer.hair {
                Hair::Straight(h) => validate_straight(&p, h)?,
                Hair::Curly(c) => validate_curly(&p, c)?,
                Hair::Braids(b) => validate_braids(&p, b)?,
                Hair::Imported(h) => validate_imported(&p, h)?,
            }
        }
        Ok(())
    }

    /// The first straight layer's hair, if any.
    pub fn straight(&self) -> Option<&StraightHair> {
        self.layers.iter().find_map(|l| match &l.hair {
            Hair::Straight(h) => Some(h),
            _ => None,
        })
    }

    /// The first straight layer's hair, to edit.
    pub fn straight_mut(&mut self) -> Option<&mut StraightHair> {
        self.layers.iter_mut().find_map(|l| match &mut l.hair {
            Hair::Straight(h) => Some(h),
            _ => None,
        })
    }

    /// The first curly layer's parameters, if any.
    pub fn curly(&self) -> Option<&CurlyParams> {
        self.layers.iter().find_map(|l| match &l.hair {
            Hair::Curly(c) => Some(c),
            _ => None,
        })
    }

    /// The first curly layer's parameters, to edit.
    pub fn curly_mut(&mut self) -> Option<&mut CurlyParams> {
        self.layers.iter_mut().find_map(|l| match &mut l.hair {
            Hair::Curly(c) => Some(c),
            _ => None,
        })
    }

    /// The first braided layer, if any.
    pub fn braids(&self) -> Option<&BraidHair> {
        self.layers.iter().find_map(|l| match &l.hair {
            Hair::Braids(b) => Some(b),
            _ => None,
        })
    }

    /// The first braided layer, to edit.
    pub fn braids_mut(&mut self) -> Option<&mut BraidHair> {
        self.layers.iter_mut().find_map(|l| match &mut l.hair {
            Hair::Braids(b) => Some(b),
            _ => None,
        })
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

fn validate_region(p: &str, r: &Region) -> Result<()> {
    for (what, [lo, hi]) in [("u", r.u), ("v", r.v)] {
        check_range(&format!("{p}.region.{what}"), lo, 0.0, 1.0)?;
        check_range(&format!("{p}.region.{what}"), hi, 0.0, 1.0)?;
        if hi <= lo {
            return Err(Error::Input(format!(
                "{p}.region.{what}: give [from, to] with from < to, got [{lo}, {hi}]"
            )));
        }
    }
    check_range(&format!("{p}.region.feather"), r.feather, 0.0, 0.5)
}

fn validate_imported(p: &str, h: &ImportedHair) -> Result<()> {
    check_range(&format!("{p}.scale"), h.scale, 1e-6, 1000.0)?;
    check_vec(
        &format!("{p}.offset_mm"),
        h.offset * 1000.0,
        -5000.0,
        5000.0,
    )?;
    check_range(&format!("{p}.width_mm"), h.width * 1000.0, 0.001, 10.0)?;
    if h.every == 0 || h.every > 1_000_000 {
        return Err(Error::Input(format!(
            "{p}.every must be between 1 and 1000000, got {}",
            h.every
        )));
    }
    if h.file.as_os_str().is_empty() {
        return Err(Error::Input(format!(
            "{p}.file: give the path of a .hair file"
        )));
    }
    Ok(())
}

fn validate_braids(p: &str, b: &BraidHair) -> Result<()> {
    let c = &b.curve;
    for (what, v, lo, hi) in [
        ("r_mm", c.r * 1000.0, 0.2, 50.0),
        ("k_mm", c.k * 1000.0, 0.1, 100.0),
        ("f", c.f, 0.2, 10.0),
        ("wisp_radius_mm", c.wisp_radius * 1000.0, 0.2, 50.0),
        ("taper_start", c.taper_start, 0.0, 0.99),
    ] {
        check_range(&format!("{p}.{what}"), v, lo, hi)?;
    }
    if !(2..=8).contains(&c.wisps) {
        return Err(Error::Input(format!(
            "{p}.wisps must be between 2 and 8, got {}",
            c.wisps
        )));
    }
    match &b.layout {
        Layout::Cornrows {
            rows,
            wave,
            feed_in,
            tail,
        } => {
            if *rows == 0 || *rows > 60 {
                return Err(Error::Input(format!(
                    "{p}.rows must be between 1 and 60, got {rows}"
                )));
            }
            check_range(&format!("{p}.wave"), *wave, -0.2, 0.2)?;
            check_range(&format!("{p}.feed_in"), *feed_in, 0.1, 1.0)?;
            check_range(&format!("{p}.tail_cm"), *tail * 100.0, 0.0, 150.0)?;
        }
        Layout::Hanging {
            rows,
            columns,
            length,
        } => {
            if *rows == 0 || *columns == 0 || rows * columns > 2000 {
                return Err(Error::Input(format!(
                    "{p}.rows × {p}.columns must be between 1 and 2000, got {rows} × {columns}"
                )));
            }
            check_range(&format!("{p}.length_cm"), *length * 100.0, 1.0, 150.0)?;
        }
        Layout::Free(spines) => {
            for (i, s) in spines.iter().enumerate() {
                if s.len() < 2 || s.len() > 1000 {
                    return Err(Error::Input(format!(
                        "{p}.spines[{i}] needs 2 to 1000 points, got {}",
                        s.len()
                    )));
                }
                for p in s {
                    check_vec(&format!("{p}.spines[{i}]"), *p, -2.0, 2.0)?;
                }
            }
        }
    }
    Ok(())
}

fn validate_curly(p: &str, c: &CurlyParams) -> Result<()> {
    for (what, v, lo, hi) in [
        ("coil_radius_mm", c.coil_radius, 0.05, 10.0),
        ("pitch_mm", c.pitch, 0.2, 50.0),
        ("thickness_mm", c.thickness, 0.01, 0.5),
        ("density", c.density, 1.0, 1000.0),
        ("tile_mm", c.tile, 2.0, 40.0),
        ("height_mm", c.height, 1.0, 150.0),
        ("randomness", c.randomness, 0.0, 1.0),
        ("spongy_mm", c.spongy, 0.0, 50.0),
        ("clumping", c.clumping, 0.0, 1.0),
        ("clump_size", c.clump_size, 1.0, 100.0),
        ("skip", c.skip, 0.0, 1.0),
        ("switchback", c.switchback, 0.0, 1.0),
        ("shadow_floor", c.shadow_floor, 0.0, 1.0),
        ("shadow_gamma", c.shadow_gamma, 0.05, 10.0),
    ] {
        check_range(&format!("{p}.{what}"), v, lo, hi)?;
    }
    if c.shells == 0 || c.shells > crate::shared::MAX_SHELLS {
        return Err(Error::Input(format!(
            "{p}.shells must be between 1 and {}, got {}",
            crate::shared::MAX_SHELLS,
            c.shells
        )));
    }
    let strands = c.strands_per_tile();
    if strands > 20_000 {
        return Err(Error::Input(format!(
                "{p}.density {} over a {} mm tile gives {strands} strands per tile; at most 20000 are allowed (lower the density or the tile)",
                c.density, c.tile
            )));
    }
    Ok(())
}

fn validate_straight(p: &str, h: &StraightHair) -> Result<()> {
    if h.comb.count == 0 || h.comb.count > 10_000 {
        return Err(Error::Input(format!(
            "{p}.control_hairs must be between 1 and 10000, got {}",
            h.comb.count
        )));
    }
    if h.strands == 0 || h.strands > MAX_STRANDS {
        return Err(Error::Input(format!(
            "{p}.strands must be between 1 and {MAX_STRANDS}, got {}",
            h.strands
        )));
    }
    check_range(&format!("{p}.length_cm"), h.comb.length * 100.0, 0.5, 150.0)?;
    check_range(&format!("{p}.part"), h.comb.part, 0.0, 1.0)?;
    check_range(&format!("{p}.lift"), h.comb.lift, 0.0, 1.0)?;
    check_range(&format!("{p}.gravity"), h.comb.gravity, 0.0, 1.0)?;
    check_range(&format!("{p}.width_mm"), h.width * 1000.0, 0.001, 10.0)?;
    check_range(&format!("{p}.length_jitter"), h.length_jitter, 0.0, 0.5)?;
    check_range(&format!("{p}.frizz_mm"), h.frizz * 1000.0, 0.0, 50.0)?;
    check_range(&format!("{p}.taper_start"), h.taper_start, 0.0, 0.99)?;
    for &s in &h.deleted {
        if s >= h.strands {
            return Err(Error::Input(format!(
                "{p}.delete: cannot delete strand {s}: strand indices run from 0 to {}",
                h.strands - 1
            )));
        }
    }
    if h.controls.len() > 10_000 {
        return Err(Error::Input(format!(
            "{p}.control: at most 10000 control hairs, got {}",
            h.controls.len()
        )));
    }
    for (i, c) in h.controls.iter().enumerate() {
        for v in [c.root_uv.x, c.root_uv.y] {
            check_range(&format!("{p}.control[{i}].root"), v, 0.0, 1.0)?;
        }
        if c.offsets.is_empty() || c.offsets.len() > 64 {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: give 1 to 64 points after the root, got {}",
                c.offsets.len()
            )));
        }
        for o in &c.offsets {
            check_vec(
                &format!("{p}.control[{i}].points_mm"),
                *o * 1000.0,
                -2000.0,
                2000.0,
            )?;
        }
        if c.offsets.iter().all(|o| o.length() < 1e-4) {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: the hair has no length"
            )));
        }
    }
    if h.moves.len() > MAX_STRAND_EDITS as usize {
        return Err(Error::Input(format!(
            "{p}.move: at most {MAX_STRAND_EDITS} point moves are allowed, got {}",
            h.moves.len()
        )));
    }
    for (i, mv) in h.moves.iter().enumerate() {
        if mv.strand >= h.strands {
            return Err(Error::Input(format!(
                    "{p}.move[{i}].strand: cannot move a point of strand {}: strand indices run from 0 to {}",
                    mv.strand,
                    h.strands - 1
                )));
        }
        if mv.point == 0 || mv.point >= CONTROL_POINTS {
            return Err(Error::Input(format!(
                    "{p}.move[{i}].point: cannot move point {} of strand {}: points run from 1 to {} (the root, 0, stays on the scalp)",
                    mv.point,
                    mv.strand,
                    CONTROL_POINTS - 1
                )));
        }
        check_vec(
            &format!("{p}.move[{i}].offset_mm"),
            mv.offset * 1000.0,
            -500.0,
            500.0,
        )?;
    }
    Ok(())
}
