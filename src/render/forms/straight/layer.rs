//! A straight layer on the GPU: its control hairs (the only hair work done on the CPU), the
//! expansion's buffers, and its strands drawn as ribbons (tubes for Lambert/Phong, Fig. 6a).

use super::expand::StrandBuffers;
use super::StraightHair;
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::body::Body;
use crate::model::control_hairs::{self, ControlHair};
use crate::model::scalp::Scalp;
use crate::model::strands::{ExpandInputs, ExpandParams, StrandEdit};
use crate::render::forms::pipelines::ComputePasses;
use crate::render::forms::strands::strand_bytes;
use crate::render::forms::Form;
use crate::render::head_model::HeadModel;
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
        let Some(model) = straight_model(h, seed, &*head.body, scalp) else {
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
        compute.forms.straight.record(gpu, cmd, &self.buffers);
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

/// Control hairs and the packed inputs of the expansion pass for a style's straight hair.
pub struct StraightModel {
    /// The control hairs (CPU, paper §3.2).
    pub controls: Vec<ControlHair>,
    /// What the GPU expansion reads.
    pub inputs: ExpandInputs,
}

/// Computes the control hairs of a straight layer over `scalp` (the head's, limited to the
/// layer's region), the only hair work done on the CPU. Explicit control hairs stand where
/// they are given; combed ones are spread over the region.
pub fn straight_model(
    hair: &StraightHair,
    seed: u32,
    head: &dyn Body,
    scalp: &Scalp,
) -> Option<StraightModel> {
    let controls = if hair.controls.is_empty() {
        control_hairs::generate(head, scalp, &hair.comb)
    } else {
        control_hairs::explicit(scalp, &hair.controls)
    };
    let count = controls.len() as u32;
    if count == 0 {
        return None;
    }
    let spacing = controls
        .iter()
        .map(|c| {
            let s = scalp.metres_per_uv(c.root_uv);
            (c.jitter_uv * s).x / 0.75
        })
        .sum::<f32>()
        / count as f32;
    let params = ExpandParams {
        strand_count: hair.strands,
        copies: hair.strands.div_ceil(count),
        control_count: count,
        seed,
        blend_radius: 1.6 * spacing,
        length_jitter: hair.length_jitter,
        frizz: hair.frizz,
        taper_start: hair.taper_start,
        ..Default::default()
    };
    let edits: Vec<StrandEdit> = hair
        .moves
        .iter()
        .map(|m| StrandEdit {
            strand: m.strand,
            point: m.point,
            pad: [0; 2],
            offset: m.offset.extend(0.0).to_array(),
        })
        .collect();
    let inputs = ExpandInputs::new(params, &controls, &hair.deleted, &edits);
    Some(StraightModel { controls, inputs })
}
