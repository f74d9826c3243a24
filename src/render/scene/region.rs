//! Where on the scalp a layer of hair grows.

use crate::model::smoothstep;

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
