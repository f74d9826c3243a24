//! Braids and twists (paper §3.3): wisps extruded on the GPU along eq. (2) or (3) as
//! generalized cylinders, over a scalp cap textured with the partings of their layout;
//! cornrows, box braids, twists, locs, knots and gathered styles are its layouts.

pub mod accessory_pass;
pub mod braid_pass;
pub mod extrude;
mod layer;
pub mod rings;
pub mod splat;
pub mod table;

pub use layer::BraidLayer;
pub use table::keys;

use super::pipelines::{ComputeSet, RasterSet};
use super::{Form, HairForm, Layer, Scopes};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::accessories::Accessory;
use crate::model::braids::{CurveParams, Layout};
use crate::render::targets::RasterTargets;

/// Braids or twists as generalized cylinders (paper §3.3), over a parted-hair scalp cap.
#[derive(Debug, Clone, PartialEq)]
pub struct BraidHair {
    /// Where the braids lie.
    pub layout: Layout,
    /// Their control curve and wisps.
    pub curve: CurveParams,
    /// Draw the scalp cap with partings from the layout.
    pub cap: bool,
    /// Beads, cuffs and bands worn on the braids.
    pub accessories: Vec<Accessory>,
}

/// Braids' generation pipelines.
pub struct BraidCompute {
    /// The wisps' extrusion.
    pub extrude: extrude::BraidExtrudePass,
    /// Their ribbons splatted into the lights' maps.
    pub splat: splat::BraidSplatPass,
}

impl ComputeSet for BraidCompute {
    fn new(gpu: &Gpu) -> Result<BraidCompute> {
        Ok(BraidCompute {
            extrude: extrude::BraidExtrudePass::new(gpu)?,
            splat: splat::BraidSplatPass::new(gpu)?,
        })
    }
}

/// Braids' raster pipelines.
pub struct BraidRaster {
    /// The wisps and the scalp cap.
    pub wisps: braid_pass::BraidPass,
    /// Beads, cuffs and bands.
    pub accessories: accessory_pass::AccessoryPass,
}

impl RasterSet for BraidRaster {
    fn new(gpu: &Gpu, targets: RasterTargets) -> Result<BraidRaster> {
        Ok(BraidRaster {
            wisps: braid_pass::BraidPass::new(gpu, targets)?,
            accessories: accessory_pass::AccessoryPass::new(gpu, targets)?,
        })
    }
}

impl HairForm for BraidHair {
    const NAME: &'static str = "braids";
    const HEADING: &'static str = "## `[braids]`";
    const SCOPES: Scopes = Scopes {
        generation: &["braid extrusion"],
        camera: &["strands", "braids"],
        blended: &[],
    };
    type Table = table::BraidsTable;
    type Compute = BraidCompute;
    type Raster = BraidRaster;

    fn prepare(&self, l: &Layer) -> Result<Option<Box<dyn Form>>> {
        Ok(Some(Box::new(BraidLayer::new(
            l.gpu, self, l.head, l.scalp,
        )?)))
    }
}
