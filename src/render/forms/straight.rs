//! Straightened hair (paper §3.2): strands expanded on the GPU from control hairs, drawn as
//! ribbons (tubes for Lambert/Phong, Fig. 6a).

use super::{strand_bytes, Form};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::model::scalp::Scalp;
use crate::render::pipelines::ComputePasses;
use crate::render::scene::{self, HeadModel, StraightModel};
use crate::render::strand_expand::StrandBuffers;
use crate::style::StraightHair;
use ash::vk;

/// A straight layer: its control hairs, its expansion buffers and its strands' width.
pub struct StraightLayer {
    /// The control hairs and expansion inputs.
    pub model: StraightModel,
    /// The expansion's inputs and output.
    pub buffers: StrandBuffers,
    /// Strand width, metres.
    pub width: f32,
}

impl StraightLayer {
    /// The layer of `h` over `scalp`, or `None` where no strand grows there.
    pub fn new(
        gpu: &Gpu,
        h: &StraightHair,
        seed: u32,
        head: &HeadModel,
        scalp: &Scalp,
    ) -> Result<Option<StraightLayer>> {
        let Some(model) = scene::straight_model(h, seed, &*head.body, scalp) else {
            return Ok(None);
        };
        let buffers = StrandBuffers::new(gpu, &model.inputs, scalp)?;
        Ok(Some(StraightLayer {
            model,
            buffers,
            width: h.width,
        }))
    }
}

impl Form for StraightLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("strand expansion"), "strands")
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        compute.expand.record(gpu, cmd, &self.buffers);
    }
    fn strands(&self) -> Option<(&Buffer, u32, f32)> {
        Some((&self.buffers.strands, self.buffers.count, self.width))
    }
    fn bytes_written(&self) -> u64 {
        strand_bytes(self.buffers.count)
    }
}
