//! Hair shadows: which method, and its maps' slices, resolution and extinction.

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

crate::model::names::named! {
    ShadowMode {
        "osm" => Osm: "opacity shadow maps (Kim & Neumann 2001)";
        "shadow-map" => ShadowMap: "a classic 2048² depth shadow map with 3×3 PCF, as the paper used";
        "deep-opacity" => DeepOpacity: "deep opacity maps (Yuksel & Keyser 2008)";
        "none" => None: "no hair shadows";
    }
}
