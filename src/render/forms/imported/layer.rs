//! An imported layer on the GPU: the file's strands placed on the head, kept to the layer's
//! region, and resampled to the strand pass's [`STRAND_POINTS`] points.

use super::ImportedHair;
use crate::error::{Error, Result};
use crate::gpu::{Buffer, Gpu};
use crate::model::control_hairs::arc_samples;
use crate::model::hair_file::HairModel;
use crate::render::forms::Form;
use crate::render::head_model::HeadModel;
use crate::render::scene::region::Region;
use crate::render::strand_pass::Strands;
use crate::shared::STRAND_POINTS;
use ash::vk;
use glam::{Vec3, Vec4};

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
        let model = HairModel::load(&h.file)?;
        fits_one_binding(gpu, h, &model)?;
        let (points, count) = gpu_strands(h, &model, region, head)?;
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

/// Bytes of one strand in the strand buffer: STRAND_POINTS points of a `vec4`.
const STRAND_BYTES: u64 = STRAND_POINTS as u64 * 16;

/// `Ok` where the strands `h` keeps of `model` fit the one storage buffer the strand pass
/// binds (`maxStorageBufferRange`); else an input error with the limit and the `every`
/// that would fit, before any of them is resampled.
fn fits_one_binding(gpu: &Gpu, h: &ImportedHair, model: &HairModel) -> Result<()> {
    let kept = model.strands.len().div_ceil(h.every as usize) as u64;
    let limit = gpu.limits.max_storage_buffer_range as u64;
    if kept * STRAND_BYTES <= limit {
        return Ok(());
    }
    let fits = (limit / STRAND_BYTES).max(1);
    let every = (model.strands.len() as u64).div_ceil(fits);
    Err(Error::Input(format!(
        "{}: {} strands kept of {} (every = {}) need {} MB of strand points, but {} binds at \
         most {} MB (maxStorageBufferRange, {fits} strands); keep fewer with every = {every}",
        h.file.display(),
        kept,
        model.strands.len(),
        h.every,
        (kept * STRAND_BYTES).div_ceil(1 << 20),
        gpu.info.name,
        limit >> 20
    )))
}

/// The strand buffer of an imported layer: STRAND_POINTS (xyz, width scale) per strand,
/// the layout the expansion pass writes, and the number of strands.
fn gpu_strands(
    h: &ImportedHair,
    model: &HairModel,
    region: &Region,
    head: &HeadModel,
) -> Result<(Vec<Vec4>, u32)> {
    let place = |p: Vec3| {
        let p = if h.z_up {
            crate::model::z_up_to_y_up(p)
        } else {
            p
        };
        p * h.scale + h.offset
    };
    let centre = head.head.scalp_center();
    let n = STRAND_POINTS as usize;
    let mut out = Vec::new();
    let mut count = 0u32;
    for (i, strand) in model.strands.iter().enumerate() {
        if i % h.every as usize != 0 || strand.len() < 2 {
            continue;
        }
        let points: Vec<Vec3> = strand.iter().map(|&p| place(p)).collect();
        if !region.is_all() {
            let inside = crate::model::scalp::coordinates(points[0] - centre)
                .is_some_and(|uv| region.weight(uv) >= 0.5);
            if !inside {
                continue;
            }
        }
        let thickness = model.thickness.get(i);
        for (j, (k, t)) in arc_samples(&points, n).into_iter().enumerate() {
            let p = points[k - 1].lerp(points[k], t);
            let w = match thickness {
                Some(th) => {
                    let v = th[k - 1] + (th[k] - th[k - 1]) * t;
                    (v * h.scale / h.width).clamp(0.0, 8.0)
                }
                // No thickness in the file: taper the tip as grown hair does.
                None => {
                    let s = j as f32 / (n - 1) as f32;
                    let x = ((s - 0.8) / 0.2).clamp(0.0, 1.0);
                    1.0 - 0.85 * x * x * (3.0 - 2.0 * x)
                }
            };
            out.push(p.extend(w));
        }
        count += 1;
    }
    if count == 0 {
        return Err(Error::Input(format!(
            "{}: no strand of the file has two points{}",
            h.file.display(),
            if region.is_all() {
                ""
            } else {
                " and a root inside the layer's region"
            }
        )));
    }
    Ok((out, count))
}
