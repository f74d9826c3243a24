//! Curly hair drawn as explicit coiled strands (`--explicit-coils`): the same coils as the
//! shells' textures, expanded on the GPU, for comparison.

use super::straight::{draw_strands, light_geometry};
use super::{strand_bytes, Form, Pass};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::curly::CurlyParams;
use crate::model::scalp::Scalp;
use crate::render::coil_expand::CoilStrands;
use crate::render::osm_pass::LightTarget;
use crate::render::pipelines::Pipelines;
use crate::render::strand_pass::StrandGeometry;
use crate::style::Style;
use ash::vk;
use std::any::Any;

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

    fn strands(&self) -> (&crate::gpu::Buffer, u32, f32) {
        (&self.coils.strands, self.coils.count, self.width)
    }
}

impl Form for CoilLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("coil expansion"), "coiled strands")
    }
    fn generate(&self, p: &Pipelines, cmd: vk::CommandBuffer) {
        p.compute.coil_expand.record(p.gpu, cmd, &self.coils);
    }
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        draw_strands(pass, self.strands(), light_geometry(target));
    }
    fn draw(&self, pass: &Pass, _style: &Style) {
        draw_strands(pass, self.strands(), StrandGeometry::Ribbons);
    }
    fn bytes_written(&self) -> u64 {
        strand_bytes(self.coils.count)
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}
