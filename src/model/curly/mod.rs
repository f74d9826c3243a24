//! Natural curly hair (paper §3.1): the coil model (curl patterns, the parameters of a
//! style and of the pass that grows its textures), the shape of its cut, and the shell
//! mesh laid over the scalp with its fins and levels of detail. The textures themselves are
//! grown on the GPU (`glsl/curly/shell_gen/shell_gen.comp`); the CPU only sets parameters.

mod lod;
mod mesh;
mod shape;
mod vertex;

pub use lod::*;
pub use mesh::*;
pub use shape::*;
pub use vertex::*;

/// Type-4 curl patterns. Coil sizes follow Lifted Curls (Shi et al., SCA 2023: type-4 coil
/// radius ≤ 5 mm); densities follow Loussouarn 2001 (African scalps, 190 ± 40 hairs/cm²,
/// range 90–290) with trichoscopy's 148–160/cm² (PMC6219221) for the looser pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoilType {
    /// Loose S-coils, about 5 mm across.
    T4a,
    /// Tighter Z-shaped coils, about 3 mm across.
    T4b,
    /// The tightest coils, about 2 mm across, densely packed.
    T4c,
}

/// How the shells are shaded (paper Fig. 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShellShading {
    /// Flat colour (Fig. 7a).
    Unlit,
    /// Lower layers darkened, no lighting (Fig. 7b).
    SelfShadow,
    /// Illumination model and self-shadowing (Fig. 7c).
    Full,
}

impl ShellShading {
    /// The `SHELL_*` value of `glsl/common/shared.glsl`.
    pub fn shader_value(self) -> u32 {
        match self {
            ShellShading::Unlit => crate::shared::SHELL_UNLIT,
            ShellShading::SelfShadow => crate::shared::SHELL_SELF_SHADOW,
            ShellShading::Full => crate::shared::SHELL_FULL,
        }
    }
}

/// The overall shape of a curly style: an outer surface, from which each shell's height
/// over every scalp point follows (`height` is its thickness where it is fullest).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurlyShape {
    /// A short natural cut of even height (Fig. 1a; a teeny weeny afro at 2–3 cm).
    Short,
    /// A round afro: the outer surface is an ellipsoid around the cranium, `height` out
    /// from the crown, reaching down over the ears to the nape.
    Afro,
    /// A tapered afro: round and full on top, tapering to short at the sides and nape.
    Tapered,
    /// A high-top fade: a tall, flat-topped block over sides faded to the skin.
    HighTop,
    /// A fade: full on top, with a visible gradient down to the skin at the sides and nape.
    Fade,
    /// An afro puff: hair gathered into a ball on the back of the crown, `height` thick
    /// at its fullest; elsewhere the hair lies slicked back.
    Puff,
    /// Two afro puffs, one on each side of the crown.
    Puffs,
}

impl CurlyShape {
    /// Whether the shape fades to the skin somewhere, so the scalp under it must show
    /// through where its hair is short (see [`scalp_cover`]).
    pub fn fades(self) -> bool {
        matches!(self, CurlyShape::HighTop | CurlyShape::Fade)
    }

    /// How far hair low on the sides and back bends down (0: not at all): an afro's,
    /// combed out, hangs down over the ears and the nape under its own weight, so the
    /// volume rounds under beside the face instead of ending in a brim.
    pub fn droop(self) -> f32 {
        match self {
            CurlyShape::Afro => 1.6,
            _ => 0.0,
        }
    }
}

/// Parameters of curly hair, in millimetres where they are lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurlyParams {
    /// Coil radius.
    pub coil_radius: f32,
    /// Coil pitch (height per turn).
    pub pitch: f32,
    /// Strand diameter.
    pub thickness: f32,
    /// Strands per cm² of scalp.
    pub density: f32,
    /// Side of one texture tile.
    pub tile: f32,
    /// Hair height at the tallest.
    pub height: f32,
    /// Variation of radius, pitch and lean, 0..1.
    pub randomness: f32,
    /// Looser coil over this many mm near the scalp.
    pub spongy: f32,
    /// Phase locking into clumps, 0..1.
    pub clumping: f32,
    /// Strands per clump.
    pub clump_size: f32,
    /// Probability that a strand skips half a period (frizz).
    pub skip: f32,
    /// Probability that a strand's curl reverses (switchback).
    pub switchback: f32,
    /// Number of shells.
    pub shells: u32,
    /// Shape of the style.
    pub shape: CurlyShape,
    /// Fig. 7 shading mode.
    pub shading: ShellShading,
    /// Brightness of the innermost shell relative to the outermost (self-shadowing, §4.1).
    pub shadow_floor: f32,
    /// Exponent of the ramp from the floor to 1 across the shells.
    pub shadow_gamma: f32,
    /// Silhouette fins on (Lengyel 2001).
    pub fins: bool,
    /// Stray coils per cm² of scalp standing out past the outer shell: the frizz halo
    /// ([`super::frizz`]). 0: none, as in the paper.
    pub frizz: f32,
    /// Laid edges: baby hairs smoothed flat in swirls along the front hairline
    /// ([`super::frizz::edges`]).
    pub edges: bool,
    /// A crisp line-up: the hair ends sharply at the hairline at full height, as a barber
    /// cuts a fade's edge, instead of thinning out over the last few millimetres.
    pub line_up: bool,
    /// Draw as explicit coiled strands instead of shells (for comparison).
    pub explicit: bool,
}

impl CoilType {
    /// Measured coil geometry and density for the pattern.
    pub fn params(self) -> CurlyParams {
        let (coil_radius, pitch, density) = match self {
            CoilType::T4a => (2.5, 6.0, 160.0),
            CoilType::T4b => (1.5, 4.0, 190.0),
            CoilType::T4c => (1.0, 2.5, 230.0),
        };
        CurlyParams {
            coil_radius,
            pitch,
            thickness: 0.09,
            density,
            tile: 8.0,
            height: 12.0,
            randomness: 0.5,
            spongy: 2.0,
            clumping: 0.6,
            clump_size: 6.0,
            skip: 0.15,
            switchback: 0.1,
            shells: 16,
            shape: CurlyShape::Short,
            shading: ShellShading::Full,
            shadow_floor: 0.25,
            shadow_gamma: 1.0,
            fins: true,
            line_up: false,
            edges: false,
            frizz: 0.0,
            explicit: false,
        }
    }
}

/// Push constants of the shell generation pass (64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ShellGenParams {
    /// Tile side, mm.
    pub tile: f32,
    /// Hair height, mm.
    pub height: f32,
    /// Coil radius, mm.
    pub coil_radius: f32,
    /// Pitch, mm.
    pub pitch: f32,
    /// Strand diameter, mm.
    pub thickness: f32,
    /// Variation 0..1.
    pub randomness: f32,
    /// Spongy region, mm.
    pub spongy: f32,
    /// Phase locking 0..1.
    pub clumping: f32,
    /// Half-period skip probability.
    pub skip: f32,
    /// Switchback probability.
    pub switchback: f32,
    /// Strands in the tile.
    pub strands: u32,
    /// Clumps in the tile.
    pub clumps: u32,
    /// Shells.
    pub shells: u32,
    /// Seed.
    pub seed: u32,
    /// Padding.
    pub pad: [u32; 2],
}

impl CurlyParams {
    /// Strands in one tile: half of the density's, because the shell shader overlays the
    /// tile with a rotated copy of itself to hide repetition.
    pub fn strands_per_tile(&self) -> u32 {
        (0.5 * self.density * (self.tile / 10.0).powi(2))
            .round()
            .max(1.0) as u32
    }

    /// The generation pass's push constants.
    pub fn gen_params(&self, seed: u32) -> ShellGenParams {
        let strands = self.strands_per_tile();
        ShellGenParams {
            tile: self.tile,
            height: self.height,
            coil_radius: self.coil_radius,
            pitch: self.pitch,
            thickness: self.thickness,
            randomness: self.randomness,
            spongy: self.spongy,
            clumping: self.clumping,
            skip: self.skip,
            switchback: self.switchback,
            strands,
            clumps: ((strands as f32 / self.clump_size.max(1.0)).ceil() as u32).max(1),
            shells: self.shells,
            seed,
            pad: [0; 2],
        }
    }
}
