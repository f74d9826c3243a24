//! Straightened hair (paper §3.2): strands expanded on the GPU from control hairs, drawn as
//! ribbons (tubes for Lambert/Phong, Fig. 6a).

use super::{strand_bytes, Form, Pass};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::model::scalp::Scalp;
use crate::render::osm_pass::LightTarget;
use crate::render::pipelines::Pipelines;
use crate::render::scene::{self, HeadModel, StraightModel};
use crate::render::strand_expand::StrandBuffers;
use crate::render::strand_pass::StrandGeometry;
use crate::style::{IlluminationMode, StraightHair, Style};
use ash::vk;
use std::any::Any;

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
        let Some(model) = scene::straight_model(h, seed, &head.head, scalp) else {
            return Ok(None);
        };
        let buffers = StrandBuffers::new(gpu, &model.inputs, scalp)?;
        Ok(Some(StraightLayer {
            model,
            buffers,
            width: h.width,
        }))
    }

    fn strands(&self) -> (&Buffer, u32, f32) {
        (&self.buffers.strands, self.buffers.count, self.width)
    }
}

/// How strands are drawn from the camera in `style`.
pub(super) fn camera_geometry(style: &Style) -> StrandGeometry {
    if style.look.mode == IlluminationMode::LambertPhong {
        StrandGeometry::Tubes
    } else {
        StrandGeometry::Ribbons
    }
}

/// The strand geometry of a light's map.
pub(super) fn light_geometry(target: LightTarget) -> StrandGeometry {
    match target {
        LightTarget::Slices => StrandGeometry::Opacity,
        LightTarget::Depth => StrandGeometry::ShadowDepth,
    }
}

/// Draws `strands` (buffer, count, width) as `geometry` in `pass`.
pub(super) fn draw_strands(pass: &Pass, strands: (&Buffer, u32, f32), geometry: StrandGeometry) {
    let Pass { p, cmd, inputs } = *pass;
    p.raster
        .strands
        .record(p.gpu, cmd, inputs, strands, geometry);
}

impl Form for StraightLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("strand expansion"), "strands")
    }
    fn generate(&self, p: &Pipelines, cmd: vk::CommandBuffer) {
        p.compute.expand.record(p.gpu, cmd, &self.buffers);
    }
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        draw_strands(pass, self.strands(), light_geometry(target));
    }
    fn draw_light_layers(&self, pass: &Pass, layers: u32) {
        draw_strands(pass, self.strands(), StrandGeometry::OpacityLayers(layers));
    }
    fn draw(&self, pass: &Pass, style: &Style) {
        draw_strands(pass, self.strands(), camera_geometry(style));
    }
    fn bytes_written(&self) -> u64 {
        strand_bytes(self.buffers.count)
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}
