//! Straightened hair (paper §3.2): strands expanded on the GPU from control hairs, drawn as
//! ribbons (tubes for Lambert/Phong, Fig. 6a).

pub mod expand;
mod layer;
pub mod table;

pub use layer::{straight_model, StraightLayer, StraightModel};
pub use table::keys;

use super::{Form, HairForm, Layer, Scopes};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::control_hairs::{CombParams, ExplicitControl};
use glam::Vec3;

/// Most strands a style may ask for (a real GPU must manage 200,000).
pub const MAX_STRANDS: u32 = 2_000_000;

/// A point move on one strand (paper §3.2, "stray strands").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMove {
    /// Strand index.
    pub strand: u32,
    /// Control point, 1..=15.
    pub point: u32,
    /// Offset in metres.
    pub offset: Vec3,
}

/// Straightened hair grown from control hairs (paper §3.2).
#[derive(Debug, Clone, PartialEq)]
pub struct StraightHair {
    /// How the control hairs are combed.
    pub comb: CombParams,
    /// Total strands (the paper: 68 × 40 = 2720).
    pub strands: u32,
    /// Strand width in metres (one drawn strand stands for several real ones).
    pub width: f32,
    /// Relative length variation between strands.
    pub length_jitter: f32,
    /// Looseness at the tips, metres.
    pub frizz: f32,
    /// Strand parameter where the tip taper starts.
    pub taper_start: f32,
    /// Strands to delete.
    pub deleted: Vec<u32>,
    /// Control points to move.
    pub moves: Vec<PointMove>,
    /// Control hairs given by hand; when there are any they replace the combed ones.
    pub controls: Vec<ExplicitControl>,
}

impl Default for StraightHair {
    /// The paper's straightened style: 68 control hairs × 40 strands.
    fn default() -> StraightHair {
        StraightHair {
            comb: CombParams::default(),
            strands: 68 * 40,
            width: 0.0006,
            length_jitter: 0.08,
            frizz: 0.004,
            taper_start: 0.7,
            deleted: Vec::new(),
            moves: Vec::new(),
            controls: Vec::new(),
        }
    }
}

impl HairForm for StraightHair {
    const NAME: &'static str = "straight";
    const HEADING: &'static str = "## `[straight]`";
    const SCOPES: Scopes = Scopes {
        generation: &["strand expansion"],
        camera: &["strands"],
        blended: &[],
    };
    type Table = table::StraightTable;
    type Compute = expand::StrandExpandPass;
    type Raster = ();

    fn prepare(&self, l: &Layer) -> Result<Option<Box<dyn Form>>> {
        let layer = StraightLayer::new(l.gpu, self, l.seed, l.head, l.scalp)?;
        Ok(layer.map(|l| Box::new(l) as Box<dyn Form>))
    }
    fn strands_only(&self) -> bool {
        true
    }
}

impl super::pipelines::ComputeSet for expand::StrandExpandPass {
    fn new(gpu: &Gpu) -> Result<Self> {
        expand::StrandExpandPass::new(gpu)
    }
}
