//! Straightened hair (paper §3.2): strands expanded on the GPU from control hairs, drawn as
//! ribbons (tubes for Lambert/Phong, Fig. 6a).

use super::{strand_bytes, Form};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::scalp::Scalp;
use crate::render::head_model::{self, HeadModel, StraightModel};
use crate::render::pipelines::ComputePasses;
use crate::render::scene::StraightHair;
use crate::render::strand_expand::StrandBuffers;
use crate::render::strand_pass::Strands;
use ash::vk;

/// A straight layer: its control hairs, its expansion buffers and its strands' width.
pub struct StraightLayer {
    /// The control hairs and expansion inputs.
    pub model: StraightModel,
    /// The expansion's inputs and output.
    pub buffers: StrandBuffers,
    /// Strand width, metres.
    pub width: f32,
    /// The longest segment between two points of a strand, metres.
    pub segment_m: f32,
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
        let Some(model) = head_model::straight_model(h, seed, &*head.body, scalp) else {
            return Ok(None);
        };
        let buffers = StrandBuffers::new(gpu, &model.inputs, scalp)?;
        let inputs = &model.inputs;
        let longest = inputs
            .controls
            .iter()
            .map(|c| c.info[0])
            .fold(0.0, f32::max);
        let segment_m = longest * (1.0 + inputs.params.length_jitter)
            / (crate::shared::STRAND_POINTS - 1) as f32;
        Ok(Some(StraightLayer {
            model,
            buffers,
            width: h.width,
            segment_m,
        }))
    }
}

impl Form for StraightLayer {
    fn lies_on_head(&self) -> bool {
        false
    }
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("strand expansion"), "strands")
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        compute.expand.record(gpu, cmd, &self.buffers);
    }
    fn strands(&self) -> Option<Strands<'_>> {
        Some(Strands {
            buffer: &self.buffers.strands,
            count: self.buffers.count,
            width: self.width,
            smooth_segment_m: Some(self.segment_m),
            ..Strands::every_point(&self.buffers.strands, self.buffers.count, self.width)
        })
    }
    fn bytes_written(&self) -> u64 {
        strand_bytes(self.buffers.count)
    }
}
