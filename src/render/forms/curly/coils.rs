//! Curly hair drawn as explicit coiled strands (`--explicit-coils`): the same coils as the
//! shells' textures, expanded on the GPU, for comparison.

use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::curly::CurlyParams;
use crate::model::scalp::Scalp;
use crate::render::forms::curly::coil_expand::CoilStrands;
use crate::render::forms::pipelines::ComputePasses;
use crate::render::forms::strands::strand_bytes;
use crate::render::forms::{Form, Pass};
use crate::render::strand_pass::{StrandGeometry, Strands};
use ash::vk;

/// A curly layer as coiled strands, and their width.
pub struct CoilLayer {
    /// The coil expansion's inputs and output.
    pub coils: CoilStrands,
    width: f32,
}

impl CoilLayer {
    /// The coils of `c` over `scalp`.
    pub fn new(gpu: &Gpu, scalp: &Scalp, c: &CurlyParams, seed: u32) -> Result<CoilLayer> {
        Ok(CoilLayer {
            coils: CoilStrands::new(gpu, scalp, c, seed)?,
            width: c.thickness / 1000.0,
        })
    }
}

impl Form for CoilLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("coil expansion"), "coiled strands")
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        compute
            .forms
            .curly
            .coil_expand
            .record(gpu, cmd, &self.coils);
    }
    fn strands(&self) -> Option<Strands<'_>> {
        let c = &self.coils;
        Some(Strands::every_point(&c.strands, c.count, self.width))
    }
    fn draw(&self, pass: &Pass) {
        // Coils are always ribbons: too fine for tubes.
        crate::render::forms::draw_strands(pass, self.strands(), StrandGeometry::Ribbons);
    }
    fn bytes_written(&self) -> u64 {
        strand_bytes(self.coils.count)
    }
}
