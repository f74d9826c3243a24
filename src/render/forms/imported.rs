//! Strands from someone else's `.hair` file, drawn as straight hair is.

use super::Form;
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::render::scene::HeadModel;
use crate::render::strand_pass::Strands;
use crate::style::{ImportedHair, Region};
use ash::vk;

/// An imported layer: its strands, their count and width.
pub struct ImportedLayer {
    strands: Buffer,
    count: u32,
    width: f32,
}

impl ImportedLayer {
    /// Reads `h`'s file and places its strands on `head` within `region`.
    pub fn new(
        gpu: &Gpu,
        h: &ImportedHair,
        region: &Region,
        head: &HeadModel,
    ) -> Result<ImportedLayer> {
        let (points, count) = crate::interchange::import::gpu_strands(h, region, head)?;
        let strands = Buffer::with_data(
            gpu,
            "imported strands",
            &points,
            vk::BufferUsageFlags::STORAGE_BUFFER,
        )?;
        Ok(ImportedLayer {
            strands,
            count,
            width: h.width,
        })
    }
}

impl Form for ImportedLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (None, "strands")
    }
    fn strands(&self) -> Option<Strands<'_>> {
        Some(Strands::every_point(&self.strands, self.count, self.width))
    }
}
