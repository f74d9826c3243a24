//! Pass: strands as lit ribbons, or as tubes for Lambert/Phong (`glsl/strands/`).

use super::osm_pass::{osm_desc, LightPipelines, LightTarget};
use super::targets::{with_frame_bindings, Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, GraphicsDesc, Pipeline};
use crate::shared::{
    BIND_FRAME, BIND_OSM, BIND_SHADOW_DEPTH, BIND_STRANDS, STRAND_POINTS, TUBE_SIDES,
};
use ash::vk;

/// How strands are turned into triangles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrandGeometry {
    /// Camera-facing ribbons: the paper's line primitives (Fig. 6b).
    Ribbons,
    /// Cylinders with real normals (Fig. 6a).
    Tubes,
    /// Ribbons into the opacity shadow maps.
    Opacity,
    /// Ribbons into the light's depth map.
    ShadowDepth,
    /// Ribbons into this many array layers of the opacity maps at once, one instance per
    /// layer writing gl_Layer (the layered alternative to four render targets).
    OpacityLayers(u32),
}

/// Push constants of a strand draw (`StrandDraw` in `glsl/strands/strand_common.glsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
struct StrandDraw {
    /// Strand width, m.
    width: f32,
    /// One strand in this many is drawn, as wide as the ones it stands for.
    stride: u32,
}

/// The strand pipelines.
pub struct StrandPass {
    /// One strand's ribbon: the indices of its triangles over two vertices per point.
    ribbon_indices: Buffer,
    ribbons: Pipeline,
    tubes: Pipeline,
    light: LightPipelines,
    /// Only where the device lets vertex shaders write gl_Layer.
    osm_layered: Option<Pipeline>,
}

impl StrandPass {
    /// Builds the pipelines for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<StrandPass> {
        let bindings = with_frame_bindings([Binding::storage(BIND_STRANDS)]);
        let desc = |vertex| {
            targets
                .desc(vertex, "strands/strands.frag")
                .bindings(&bindings)
                .push::<StrandDraw>()
        };
        let ribbons = desc("strands/ribbons.vert");
        // Quad `seg` joins points seg and seg + 1, two vertices (the ribbon's sides) each,
        // in the corner order of CORNERS in strand_common.glsl.
        let ribbon: Vec<u32> = (0..STRAND_POINTS - 1)
            .flat_map(|seg| {
                let v = |end: u32, side: u32| 2 * (seg + end) + side;
                [v(0, 0), v(0, 1), v(1, 0), v(1, 0), v(0, 1), v(1, 1)]
            })
            .collect();
        Ok(StrandPass {
            ribbon_indices: Buffer::with_data(
                gpu,
                "ribbon indices",
                &ribbon,
                vk::BufferUsageFlags::INDEX_BUFFER,
            )?,
            ribbons: Pipeline::graphics(gpu, "strand ribbons", &ribbons)?,
            tubes: Pipeline::graphics(gpu, "strand tubes", &desc("strands/tubes.vert"))?,
            light: LightPipelines::new(gpu, "strand", ribbons, "strands/strands_osm.frag")?,
            osm_layered: match gpu.output_layer {
                true => Some(Pipeline::graphics(
                    gpu,
                    "strand opacity (layered)",
                    &GraphicsDesc {
                        color_count: 1,
                        ..osm_desc(
                            desc("strands/ribbons_layered.vert"),
                            "strands/strands_osm_layered.frag",
                        )
                    },
                )?),
                false => None,
            },
        })
    }

    /// Draws one in `stride` of the `count` strands pulled from `strands` (STRAND_POINTS
    /// vec4 each): per segment one ribbon quad or TUBE_SIDES tube quads.
    pub fn record(
        &self,
        d: Draw,
        (strands, count, width): (&Buffer, u32, f32),
        geometry: StrandGeometry,
        stride: u32,
    ) {
        let Draw { gpu, cmd, frame } = d;
        // Ribbons are indexed and instanced (ribbon_vertex_indexed); tubes and layered
        // ribbons are plain draws of six vertices per quad.
        let (pipeline, quads, instances, indexed) = match geometry {
            StrandGeometry::Ribbons => (&self.ribbons, 1, 1, true),
            StrandGeometry::Tubes => (&self.tubes, TUBE_SIDES, 1, false),
            StrandGeometry::Opacity => (self.light.get(LightTarget::Slices), 1, 1, true),
            StrandGeometry::ShadowDepth => (self.light.get(LightTarget::Depth), 1, 1, true),
            StrandGeometry::OpacityLayers(n) => match &self.osm_layered {
                Some(p) => (p, 1, n, false),
                None => return,
            },
        };
        pipeline.bind(
            cmd,
            &[
                Bound::Buffer(BIND_FRAME, frame.frame.descriptor()),
                Bound::Image(BIND_OSM, frame.osm),
                Bound::Image(BIND_SHADOW_DEPTH, frame.shadow_depth),
                Bound::Buffer(BIND_STRANDS, strands.descriptor()),
            ],
        );
        let stride = stride.max(1);
        pipeline.push(cmd, &StrandDraw { width, stride });
        let drawn = count.div_ceil(stride);
        let per_strand = (STRAND_POINTS - 1) * quads * 6;
        let d = &gpu.device;
        unsafe {
            if indexed {
                let indices = self.ribbon_indices.raw;
                d.cmd_bind_index_buffer(cmd, indices, 0, vk::IndexType::UINT32);
                d.cmd_draw_indexed(cmd, per_strand, drawn, 0, 0, 0);
            } else {
                d.cmd_draw(cmd, drawn * per_strand, instances, 0, 0);
            }
        }
    }
}
