//! Natural curly hair (paper §3.1): textured shells over the scalp whose maps a compute pass
//! grows from random coils, with fins at the silhouette ([`ShellLayer`]), or the same coils
//! as explicit strands for comparison ([`CoilLayer`], `--explicit-coils`). Its parameters are
//! the model's [`CurlyParams`].

pub mod coil_expand;
pub mod coils;
pub mod shell_gen;
pub mod shell_pass;
pub mod shells;
pub mod table;

pub use coils::CoilLayer;
pub use shells::ShellLayer;
pub use table::keys;

use super::pipelines::{ComputeSet, RasterSet};
use super::{Form, HairForm, Layer, Scopes};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::curly::CurlyParams;
use crate::model::scalp::Scalp;
use crate::render::targets::RasterTargets;

/// Curly hair's generation pipelines.
pub struct CurlyCompute {
    /// Shell opacity and tangent maps.
    pub shell_gen: shell_gen::ShellGenPass,
    /// Explicit coiled strands.
    pub coil_expand: coil_expand::CoilExpandPass,
}

impl ComputeSet for CurlyCompute {
    fn new(gpu: &Gpu) -> Result<CurlyCompute> {
        Ok(CurlyCompute {
            shell_gen: shell_gen::ShellGenPass::new(gpu)?,
            coil_expand: coil_expand::CoilExpandPass::new(gpu)?,
        })
    }
}

impl RasterSet for shell_pass::ShellPass {
    fn new(gpu: &Gpu, targets: RasterTargets) -> Result<Self> {
        shell_pass::ShellPass::new(gpu, targets)
    }
}

impl HairForm for CurlyParams {
    const NAME: &'static str = "curly";
    const HEADING: &'static str = "## `[curly]`";
    const SCOPES: Scopes = Scopes {
        generation: &["shell generation", "coil expansion"],
        camera: &["strands", "coiled strands"],
        blended: &["shells"],
    };
    type Table = table::CurlyTable;
    type Compute = CurlyCompute;
    type Raster = shell_pass::ShellPass;

    fn prepare(&self, l: &Layer) -> Result<Option<Box<dyn Form>>> {
        Ok(Some(match self.explicit {
            true => Box::new(CoilLayer::new(l.gpu, l.scalp, self, l.seed)?),
            false => Box::new(ShellLayer::new(l.gpu, l.scalp, self, l.seed)?),
        }))
    }
    fn scalp_cover(&self, scalp: &Scalp, uv: glam::Vec2) -> Option<f32> {
        // A fade's scalp shows through where its hair is short.
        self.shape
            .fades()
            .then(|| crate::model::curly::scalp_cover(self, scalp, uv))
    }
}
