//! The PCG hash that seeds all per-strand variation. `glsl/common/hash.glsl` is its GPU twin,
//! and the strand-expansion test holds the two to the same results.

/// One round of the PCG-RXS-M-XS hash (Jarzynski & Olano 2020).
pub fn pcg(v: u32) -> u32 {
    let state = v.wrapping_mul(747796405).wrapping_add(2891336453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277803737);
    (word >> 22) ^ word
}

/// A tiny deterministic stream of uniform numbers.
#[derive(Debug, Clone, Copy)]
pub struct Rng(pub u32);

impl Rng {
    /// The stream for item `index` under `seed`.
    pub fn new(seed: u32, index: u32) -> Rng {
        Rng(pcg(seed ^ pcg(index)))
    }

    /// Next uniform number in [0, 1).
    pub fn uniform(&mut self) -> f32 {
        self.0 = pcg(self.0);
        (self.0 >> 8) as f32 / 16777216.0
    }
}
