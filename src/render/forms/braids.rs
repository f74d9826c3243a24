//! Braids and twists (paper §3.3): wisps extruded on the GPU along eq. (2) or (3) as
//! generalized cylinders, over a scalp cap textured with the partings of their layout.

use super::{Form, Pass};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::scalp::Scalp;
use crate::render::braid_extrude::BraidBuffers;
use crate::render::braid_pass::CapLayout;
use crate::render::osm_pass::LightTarget;
use crate::render::pipelines::ComputePasses;
use crate::render::scene::HeadModel;
use crate::render::shell_pass::ShellMeshBuffers;
use crate::style::{BraidHair, Style};
use ash::vk;

/// A braided layer: its wisps, and the cap with partings laid out like them.
pub struct BraidLayer {
    /// The extrusion's inputs and output.
    pub buffers: BraidBuffers,
    /// The scalp cap and its partings, where the style has one.
    pub cap: Option<(ShellMeshBuffers, CapLayout)>,
}

impl BraidLayer {
    /// Spines, extrusion buffers and the cap for `b` over `scalp`.
    pub fn new(gpu: &Gpu, b: &BraidHair, head: &HeadModel, scalp: &Scalp) -> Result<BraidLayer> {
        use crate::model::braids::{Hanging, Knots, Layout};
        let spines = crate::model::braids::spines(&*head.body, scalp, &b.layout, &b.curve);
        let buffers = BraidBuffers::new(gpu, &spines, &b.curve)?;
        let layout = match (&b.layout, b.cap) {
            (Layout::Cornrows(c), true) => {
                let dv = 0.68 / c.rows as f32;
                Some(CapLayout {
                    squares: 0,
                    v0: 0.16 + 0.5 * dv,
                    dv,
                    wave: c.wave,
                    parting: 0.1,
                    ..Default::default()
                })
            }
            (Layout::Hanging(Hanging { rows, columns, .. }), true)
            | (Layout::Knots(Knots { rows, columns, .. }), true) => {
                let (du, dv) = (1.0 / *rows as f32, 1.0 / *columns as f32);
                Some(CapLayout {
                    squares: 1,
                    v0: 0.5 * dv,
                    dv,
                    u0: 0.5 * du,
                    du,
                    parting: 0.08,
                    ..Default::default()
                })
            }
            _ => None,
        };
        let cap = match layout {
            Some(layout) => {
                let grid = crate::model::curly::shell_mesh(
                    scalp,
                    &crate::model::curly::CoilType::T4c.params(),
                );
                Some((ShellMeshBuffers::scalp(gpu, "scalp cap", &grid)?, layout))
            }
            None => None,
        };
        Ok(BraidLayer { buffers, cap })
    }
}

impl Form for BraidLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("braid extrusion"), "braids")
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        compute.braid_extrude.record(gpu, cmd, &self.buffers);
    }
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        let braids = &pass.p.raster.braid_pass;
        braids.record_osm(pass.draw(), &self.buffers, target);
    }
    fn draw(&self, pass: &Pass, _style: &Style) {
        let cap = self.cap.as_ref().map(|(m, l)| (m, l));
        let braids = &pass.p.raster.braid_pass;
        braids.record(pass.draw(), &self.buffers, cap);
    }
    fn bytes_written(&self) -> u64 {
        self.buffers.bytes_written()
    }
}
