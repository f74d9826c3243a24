//! Pass: strands as lit ribbons (`glsl/strands/`).

use super::strand_expand::StrandBuffers;
use crate::error::Result;
use crate::gpu::{Binding, Blend, Bound, Buffer, Gpu, GraphicsDesc, Pipeline};
use crate::shared::{BIND_FRAME, BIND_STRANDS, STRAND_POINTS};
use ash::vk;

/// The strand pipeline.
pub struct StrandPass {
    pipeline: Pipeline,
}

impl StrandPass {
    /// Builds the pipeline for the given targets.
    pub fn new(
        gpu: &Gpu,
        color: vk::Format,
        depth: vk::Format,
        samples: vk::SampleCountFlags,
    ) -> Result<StrandPass> {
        let pipeline = Pipeline::graphics(
            gpu,
            "strands",
            &GraphicsDesc {
                vertex: "strands/strands.vert",
                fragment: "strands/strands.frag",
                bindings: &[Binding::uniform(BIND_FRAME), Binding::storage(BIND_STRANDS)],
                push_size: 0,
                vertex_bindings: &[],
                vertex_attributes: &[],
                topology: vk::PrimitiveTopology::TRIANGLE_LIST,
                color_format: color,
                depth_format: depth,
                samples,
                blend: Blend::Opaque,
                depth_write: true,
                cull_back: false,
                alpha_to_coverage: false,
            },
        )?;
        Ok(StrandPass { pipeline })
    }

    /// Draws every strand: (STRAND_POINTS − 1) quads each, pulled from the strand buffer.
    pub fn record(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        frame: &Buffer,
        strands: &StrandBuffers,
    ) {
        self.pipeline.bind(
            cmd,
            &[
                Bound::Buffer(BIND_FRAME, frame.descriptor()),
                Bound::Buffer(BIND_STRANDS, strands.strands.descriptor()),
            ],
        );
        let vertices = strands.count * (STRAND_POINTS - 1) * 6;
        unsafe { gpu.device.cmd_draw(cmd, vertices, 1, 0, 0) };
    }
}
