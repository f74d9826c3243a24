//! Braids and twists (paper §3.3): the control curves' parameters, the layouts they lie in
//! (cornrows drawn in scalp coordinates, box braids hanging from square parts, knots, free
//! spines), and the spines they follow ([`spines`]). The GPU extrudes the wisps
//! (`glsl/braids/extrude/extrude.comp`).

mod spines;

pub use spines::*;

use crate::model::smoothstep;
use glam::{Vec2, Vec3, Vec4};

/// Which control curve the wisps follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveKind {
    /// Eq. (2): x = r cos θ, y = r sin θ, z = kθ; two wisps, phase-shifted by π.
    Twist,
    /// Eq. (3): x = r cos θ, y = (r/f) sin 2θ, z = kθ; three wisps, by 2π/3.
    Braid,
}

/// How a braid ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndStyle {
    /// Narrowing to a point.
    Tapered,
    /// Blunt and capped.
    Sealed,
    /// The wisps fan out into loose hair.
    Loose,
}

/// The control curve and the wisps around it (lengths in metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveParams {
    /// Twist or braid.
    pub kind: CurveKind,
    /// Radius r of the control curve.
    pub r: f32,
    /// Tightness k (z = kθ): smaller is tighter.
    pub k: f32,
    /// Flattening f of eq. (3).
    pub f: f32,
    /// Number of wisps (2 for a twist, 3 for a braid).
    pub wisps: u32,
    /// Radius of each wisp.
    pub wisp_radius: f32,
    /// Where along the braid a tapered end begins (0..1).
    pub taper_start: f32,
    /// The end.
    pub end: EndStyle,
}

impl CurveParams {
    /// A three-wisp braid of about `width` metres across.
    pub fn braid(width: f32) -> CurveParams {
        CurveParams {
            kind: CurveKind::Braid,
            r: 0.3 * width,
            k: 0.12 * width,
            f: 2.0,
            wisps: 3,
            wisp_radius: 0.24 * width,
            taper_start: 0.9,
            end: EndStyle::Tapered,
        }
    }

    /// A two-wisp twist of about `width` metres across.
    pub fn twist(width: f32) -> CurveParams {
        CurveParams {
            kind: CurveKind::Twist,
            r: 0.25 * width,
            k: 0.16 * width,
            f: 1.0,
            wisps: 2,
            wisp_radius: 0.27 * width,
            taper_start: 0.92,
            end: EndStyle::Sealed,
        }
    }

    /// A wisp centre at curve angle θ about a straight spine along z: eq. (2) or (3), as
    /// the extrusion (`curve_at` in glsl/braids/extrude/extrude.comp) lays it out.
    pub fn centre_at(&self, theta: f32) -> glam::Vec3 {
        let (s, c) = theta.sin_cos();
        let y = match self.kind {
            CurveKind::Twist => self.r * s,
            CurveKind::Braid => self.r / self.f * (2.0 * theta).sin(),
        };
        glam::Vec3::new(self.r * c, y, self.k * theta)
    }

    /// Distance along the braid for one full period of θ.
    pub fn period(&self) -> f32 {
        std::f32::consts::TAU * self.k
    }
}

/// Where the braids lie.
#[derive(Debug, Clone, PartialEq)]
pub enum Layout {
    /// Cornrows from the front hairline to the nape, on the scalp.
    Cornrows(Cornrows),
    /// Box braids or twists rooted in square parts, hanging under gravity.
    Hanging(Hanging),
    /// Bantu knots: a twist from each square part wound into a conical spiral on the scalp.
    Knots(Knots),
    /// Spines given point by point.
    Free(Vec<Vec<Vec3>>),
}

/// Bantu knots: each square part's twist coils round and up into a cone that sits on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knots {
    /// Parts along u.
    pub rows: u32,
    /// Parts along v.
    pub columns: u32,
    /// Radius of a knot's base on the scalp, metres.
    pub radius: f32,
    /// Turns of the spiral from the base to the top.
    pub turns: f32,
}

impl Default for Knots {
    fn default() -> Self {
        Knots {
            rows: 3,
            columns: 4,
            radius: 0.016,
            turns: 2.5,
        }
    }
}

/// Cornrows from the front hairline to the nape, on the scalp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cornrows {
    /// Number of rows.
    pub rows: u32,
    /// Sideways wave of the rows, in v (0: straight back).
    pub wave: f32,
    /// Width grows from this fraction at the hairline to 1 (feed-in).
    pub feed_in: f32,
    /// Hanging tail after each row's end, metres (0: none).
    pub tail: f32,
    /// How the rows run.
    pub pattern: RowPattern,
}

impl Default for Cornrows {
    fn default() -> Self {
        Cornrows {
            rows: 10,
            wave: 0.0,
            feed_in: 0.45,
            tail: 0.0,
            pattern: RowPattern::Back,
        }
    }
}

/// How cornrows run over the head.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowPattern {
    /// Every row from the front hairline back to the nape.
    Back,
    /// Fulani: one row down the middle, front to nape, and `rows` rows on each side running
    /// from it down the side of the head and forward, each hanging on from the hairline.
    Fulani,
}

/// Half the width, in scalp v, of a Fulani style's centre row.
pub const FULANI_CENTRE: f32 = 0.05;
/// How far forward (in u) a Fulani side row runs on its way from the centre to the side.
pub const FULANI_SLANT: f32 = 0.12;
/// How far, in scalp v from the middle, a Fulani side row runs before it hangs: above the
/// ear, so the rows do not all meet at the scalp's pole there.
pub const FULANI_REACH: f32 = 0.36;
/// The span of u the Fulani side rows start over.
pub const FULANI_U: [f32; 2] = [0.04, 0.96];

/// Box braids or twists rooted in square parts, hanging under gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hanging {
    /// Parts along u.
    pub rows: u32,
    /// Parts along v.
    pub columns: u32,
    /// Length, metres.
    pub length: f32,
    /// Width at the root as a fraction of the full width, reached over [`FEED_IN_M`]: 1 is a
    /// box braid's knot, full width at the part; knotless braids start thin and are fed in.
    pub feed_in: f32,
    /// How far each braid's thickness strays from its width along it, as a fraction
    /// (locs swell and thin; braids and twists keep 0).
    pub swell: f32,
    /// Radius (m) of the helix each braid's spine winds along, a spring (finger coils);
    /// 0 hangs straight.
    pub spring: f32,
    /// Stray hairs per centimetre of braid standing out of its surface (locs' fuzz,
    /// thicker near the roots); 0 for none.
    pub fuzz: f32,
    /// Where the braids gather, if they do (a ponytail or a bun).
    pub gather: Gather,
}

/// What gathered braids make.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GatherKind {
    /// They hang free from their parts.
    None,
    /// They run over the scalp to a band, then on out of it together and hang.
    Ponytail,
    /// They run over the scalp to a ring and wind round and up it into a bun.
    Bun,
}

/// Braids gathered from their parts to one place on the head.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gather {
    /// What they make.
    pub kind: GatherKind,
    /// Where, in scalp coordinates.
    pub at: Vec2,
    /// Radius of the bun, or of the ponytail at its band, metres.
    pub radius: f32,
}

impl Default for Gather {
    fn default() -> Self {
        Gather {
            kind: GatherKind::None,
            at: Vec2::new(0.45, 0.5),
            radius: 0.02,
        }
    }
}

/// Height above the scalp of a ponytail's band, metres.
const BAND_HEIGHT: f32 = 0.012;

impl Default for Hanging {
    fn default() -> Self {
        Hanging {
            rows: 11,
            columns: 14,
            length: 0.3,
            feed_in: 1.0,
            swell: 0.0,
            spring: 0.0,
            fuzz: 0.0,
            gather: Gather::default(),
        }
    }
}

/// Length (m) over which a hanging braid's feed-in widens from the root to full width.
pub const FEED_IN_M: f32 = 0.04;

/// A hanging braid's width scale `arc` metres from its root: its feed-in, then its swell,
/// two slow waves with phases drawn for braid `id`.
pub fn hanging_width(h: &Hanging, id: u32, arc: f32) -> f32 {
    let feed = h.feed_in + (1.0 - h.feed_in) * smoothstep(0.0, FEED_IN_M, arc);
    let mut r = super::random::Rng::new(0x5e11, id);
    let (p1, p2) = (r.uniform(), r.uniform());
    let tau = std::f32::consts::TAU;
    let wave = 0.6 * (tau * (arc / 0.07 + p1)).sin() + 0.4 * (tau * (arc / 0.023 + p2)).sin();
    feed * (1.0 + h.swell * wave)
}

/// A braid's spine, as the GPU reads it.
#[derive(Debug, Clone, Default)]
pub struct Spine {
    /// Points: xyz, w = width scale.
    pub points: Vec<Vec4>,
    /// The first frame normal points along this (the scalp normal for cornrows).
    pub hint: Vec3,
}
