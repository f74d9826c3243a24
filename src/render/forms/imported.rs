//! Strands from someone else's `.hair` file, drawn as straight hair is.

use super::straight::{camera_geometry, draw_strands, light_geometry};
use super::{Form, Pass};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::render::osm_pass::LightTarget;
use crate::render::scene::HeadModel;
use crate::render::strand_pass::StrandGeometry;
use crate::style::{ImportedHair, Region, Style};
use ash::vk;
use std::any::Any;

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

impl ImportedLayer {
    fn strands(&self) -> (&Buffer, u32, f32) {
        (&self.strands, self.count, self.width)
    }
}

impl Form for ImportedLayer {
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (None, "strands")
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
    fn as_any(&self) -> &dyn Any {
        self
    }
}
