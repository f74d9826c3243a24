//! Pass: strands as lit ribbons, or as tubes for Lambert/Phong (`glsl/strands/`).

use crate::error::Result;
use crate::gpu::{Binding, Blend, Bound, Buffer, Gpu, GraphicsDesc, Pipeline};
use crate::shared::{BIND_FRAME, BIND_STRANDS, STRAND_POINTS, TUBE_SIDES};
use ash::vk;

/// How strands are turned into triangles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrandGeometry {
    /// Camera-facing ribbons: the paper's line primitives (Fig. 6b).
    Ribbons,
    /// Cylinders with real normals (Fig. 6a).
    Tubes,
}

/// The strand pipelines.
pub struct StrandPass {
    ribbons: Pipeline,
    tubes: Pipeline,
}

impl StrandPass {
    /// Builds the pipelines for the given targets.
    pub fn new(
        gpu: &Gpu,
        color: vk::Format,
        depth: vk::Format,
        samples: vk::SampleCountFlags,
    ) -> Result<StrandPass> {
        let make = |name: &str, vertex: &str| {
            Pipeline::graphics(
                gpu,
                name,
                &GraphicsDesc {
                    vertex,
                    fragment: "strands/strands.frag",
                    bindings: &[Binding::uniform(BIND_FRAME), Binding::storage(BIND_STRANDS)],
                    push_size: 4,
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
            )
        };
        Ok(StrandPass {
            ribbons: make("strand ribbons", "strands/ribbons.vert")?,
            tubes: make("strand tubes", "strands/tubes.vert")?,
        })
    }

    /// Draws `count` strands pulled from `strands` (STRAND_POINTS vec4 each): per segment
    /// one ribbon quad or TUBE_SIDES tube quads.
    pub fn record(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        frame: &Buffer,
        (strands, count, width): (&Buffer, u32, f32),
        geometry: StrandGeometry,
    ) {
        let (pipeline, quads) = match geometry {
            StrandGeometry::Ribbons => (&self.ribbons, 1),
            StrandGeometry::Tubes => (&self.tubes, TUBE_SIDES),
        };
        pipeline.bind(
            cmd,
            &[
                Bound::Buffer(BIND_FRAME, frame.descriptor()),
                Bound::Buffer(BIND_STRANDS, strands.descriptor()),
            ],
        );
        pipeline.push(cmd, &width);
        let vertices = count * (STRAND_POINTS - 1) * quads * 6;
        unsafe { gpu.device.cmd_draw(cmd, vertices, 1, 0, 0) };
    }
}
