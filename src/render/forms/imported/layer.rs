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
        let (points, count) = gpu_strands(h, region, head)?;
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

/// The strand buffer of an imported layer: STRAND_POINTS (xyz, width scale) per strand,
/// the layout the expansion pass writes, and the number of strands.
fn gpu_strands(h: &ImportedHair, region: &Region, head: &HeadModel) -> Result<(Vec<Vec4>, u32)> {
    let model = HairModel::load(&h.file)?;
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
