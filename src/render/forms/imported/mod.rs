//! Strands from someone else's `.hair` file (Cem Yuksel's format), drawn as straight hair
//! is, through the same strand pass and shadows.

mod layer;
pub mod table;

pub use layer::ImportedLayer;
pub use table::keys;

use super::{Form, HairForm, Layer, Scopes};
use crate::error::Result;
use glam::Vec3;
use std::path::PathBuf;

/// Strands imported from a `.hair` file, drawn as they are (resampled to the strand pass's
/// points).
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedHair {
    /// The `.hair` file.
    pub file: PathBuf,
    /// Metres per unit of the file (Yuksel's models are in centimetres: 0.01).
    pub scale: f32,
    /// The file's up axis is +z (as in Yuksel's models), not +y.
    pub z_up: bool,
    /// Moved by this after scaling, metres.
    pub offset: Vec3,
    /// Drawn strand width, metres (per-point thickness in the file scales it).
    pub width: f32,
    /// Keep every n-th strand (1: all).
    pub every: u32,
}

impl Default for ImportedHair {
    /// No file yet; Yuksel's models' units and axes, 0.2 mm strands, every strand.
    fn default() -> ImportedHair {
        ImportedHair {
            file: PathBuf::new(),
            scale: 0.01,
            z_up: true,
            offset: Vec3::ZERO,
            width: 0.0002,
            every: 1,
        }
    }
}

impl HairForm for ImportedHair {
    const NAME: &'static str = "imported";
    const HEADING: &'static str = "### `[layer.imported]`";
    const SCOPES: Scopes = Scopes {
        generation: &[],
        camera: &["strands"],
        blended: &[],
    };
    type Table = table::ImportedTable;
    type Compute = ();
    type Raster = ();

    fn prepare(&self, l: &Layer) -> Result<Option<Box<dyn Form>>> {
        Ok(Some(Box::new(ImportedLayer::new(
            l.gpu, self, l.region, l.head,
        )?)))
    }
    fn strands_only(&self) -> bool {
        true
    }
    fn files_mut(&mut self) -> Vec<&mut PathBuf> {
        vec![&mut self.file]
    }
}
