//! Strands from someone else's `.hair` file, drawn as straight hair is.

use super::straight::{camera_geometry, light_geometry};
use super::Form;
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::render::osm_pass::LightTarget;
use crate::render::pipelines::Pipelines;
use crate::render::scene::HeadModel;
use crate::render::strand_pass::StrandGeometry;
use crate::render::targets::FrameInputs;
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

impl Form for ImportedLayer {
    fn camera(&self) -> &'static str {
        "strands"
    }
    fn draw_light(
        &self,
        p: &Pipelines,
        cmd: vk::CommandBuffer,
        inputs: &FrameInputs,
        target: LightTarget,
    ) {
        let strands = (&self.strands, self.count, self.width);
        p.raster
            .strands
            .record(p.gpu, cmd, inputs, strands, light_geometry(target));
    }
    fn draw_light_layers(
        &self,
        p: &Pipelines,
        cmd: vk::CommandBuffer,
        inputs: &FrameInputs,
        layers: u32,
    ) {
        let strands = (&self.strands, self.count, self.width);
        p.raster.strands.record(
            p.gpu,
            cmd,
            inputs,
            strands,
            StrandGeometry::OpacityLayers(layers),
        );
    }
    fn draw(&self, p: &Pipelines, cmd: vk::CommandBuffer, inputs: &FrameInputs, style: &Style) {
        let strands = (&self.strands, self.count, self.width);
        p.raster
            .strands
            .record(p.gpu, cmd, inputs, strands, camera_geometry(style));
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}
