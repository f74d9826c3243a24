//! Pass: strands as lit ribbons, or as tubes for Lambert/Phong (`glsl/strands/`).

use super::osm_pass::{osm_desc, LightPipelines, LightTarget};
use super::targets::{with_frame_bindings, Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, GraphicsDesc, Pipeline};
use crate::shared::{
    BIND_FRAME, BIND_OSM, BIND_SHADOW_DEPTH, BIND_STRANDS, STRAND_POINTS, TUBE_SIDES,
};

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

/// The strand pipelines.
pub struct StrandPass {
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
                .push::<f32>()
        };
        let ribbons = desc("strands/ribbons.vert");
        Ok(StrandPass {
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

    /// Draws `count` strands pulled from `strands` (STRAND_POINTS vec4 each): per segment
    /// one ribbon quad or TUBE_SIDES tube quads.
    pub fn record(
        &self,
        d: Draw,
        (strands, count, width): (&Buffer, u32, f32),
        geometry: StrandGeometry,
    ) {
        let Draw { gpu, cmd, frame } = d;
        let (pipeline, quads, instances) = match geometry {
            StrandGeometry::Ribbons => (&self.ribbons, 1, 1),
            StrandGeometry::Tubes => (&self.tubes, TUBE_SIDES, 1),
            StrandGeometry::Opacity => (self.light.get(LightTarget::Slices), 1, 1),
            StrandGeometry::ShadowDepth => (self.light.get(LightTarget::Depth), 1, 1),
            StrandGeometry::OpacityLayers(n) => match &self.osm_layered {
                Some(p) => (p, 1, n),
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
        pipeline.push(cmd, &width);
        let vertices = count * (STRAND_POINTS - 1) * quads * 6;
        unsafe { gpu.device.cmd_draw(cmd, vertices, instances, 0, 0) };
    }
}
