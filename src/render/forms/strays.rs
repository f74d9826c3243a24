//! Stray hairs made on the CPU (curly hair's frizz, locs' fuzz), drawn as strands.

use super::strands::LIGHT_STRAY_STRIDE;
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::render::strand_pass::{skip_error_m, Strands};
use crate::shared::STRAND_POINTS;
use ash::vk;
use glam::Vec4;

/// A layer's stray hairs on the GPU.
pub struct Strays {
    /// STRAND_POINTS points per stray (w = width factor).
    pub buffer: Buffer,
    /// How many strays.
    pub count: u32,
    /// Their width, m.
    pub width: f32,
    /// How far a stray drawn over every second point strays from its points, at most, m.
    pub skip_error_m: f32,
}

impl Strays {
    /// Uploads `points` (STRAND_POINTS per stray) as `name`; `None` where there are none.
    pub fn new(gpu: &Gpu, name: &str, points: &[Vec4], width: f32) -> Result<Option<Strays>> {
        if points.is_empty() {
            return Ok(None);
        }
        Ok(Some(Strays {
            buffer: Buffer::with_data(
                gpu,
                name,
                points,
                // Read back by export.
                vk::BufferUsageFlags::STORAGE_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC,
            )?,
            count: (points.len() / STRAND_POINTS as usize) as u32,
            width,
            skip_error_m: skip_error_m(points),
        }))
    }

    /// The strays as strands to draw: curled, so over every second point only where that
    /// moves them by a fraction of a pixel.
    pub fn strands(&self) -> Strands<'_> {
        Strands {
            skip_error_m: Some(self.skip_error_m),
            light_stride: LIGHT_STRAY_STRIDE,
            ..Strands::every_point(&self.buffer, self.count, self.width)
        }
    }
}
