//! Pass: the head mesh with skin shading (`glsl/head/`).

use super::detail::Detail;
use super::head_model::HeadModel;
use super::targets::{Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu, Pipeline};
use crate::model::head_lod::{coarsest_within, without_hidden};
use ash::vk;

/// The head pipeline.
pub struct HeadPass {
    pipeline: Pipeline,
}

/// The head on the GPU: its vertices (each position with its hair mask in w, then its
/// normal with its surface code in w) and one index buffer per level of detail.
pub struct HeadBuffers {
    vertices: Buffer,
    /// Per level, finest first: its indices, their count and the level's error (m).
    levels: Vec<(Buffer, u32, f32)>,
    /// The most error any level may have at full detail (m): hair touches the head.
    max_error_m: f32,
}

impl HeadBuffers {
    /// Uploads the mesh and its levels. `mask` is the hair mask per vertex (where the scalp
    /// takes the hair colour). With `hair` the levels keep the scalp inside the hairline,
    /// where strands run close to it from their roots; `contact` says that hair lies along
    /// the head ([`Form::lies_on_head`](super::forms::Form::lies_on_head)), so no level
    /// drawn may stray more than [`HAIR_CONTACT_ERROR_M`] anywhere. Triangles whose three
    /// vertices are `hidden` (under an opaque cap, [`CAP_HIDES_MASK`]) are left out.
    pub fn new(
        gpu: &Gpu,
        model: &HeadModel,
        mask: &[f32],
        hidden: &[bool],
        hair: bool,
        contact: bool,
    ) -> Result<HeadBuffers> {
        let m = &model.mesh;
        let vertices: Vec<[f32; 8]> = (0..m.positions.len())
            .map(|i| {
                let (p, n) = (m.positions[i], m.normals[i]);
                let surface = m.surface.get(i).copied().unwrap_or(0.0);
                [p.x, p.y, p.z, mask[i], n.x, n.y, n.z, surface]
            })
            .collect();
        let index = vk::BufferUsageFlags::INDEX_BUFFER;
        let levels = model
            .lods(hair)
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let name = format!("head indices, level {i}");
                let indices = without_hidden(&l.indices, hidden);
                log::debug!(
                    "head level {i}: {} triangles, error {:.3} mm",
                    indices.len() / 3,
                    l.error_m * 1e3
                );
                let b = Buffer::with_data(gpu, &name, &indices, index)?;
                Ok((b, indices.len() as u32, l.error_m))
            })
            .collect::<Result<_>>()?;
        Ok(HeadBuffers {
            vertices: Buffer::with_data(
                gpu,
                "head vertices",
                &vertices,
                vk::BufferUsageFlags::VERTEX_BUFFER,
            )?,
            levels,
            max_error_m: if contact {
                HAIR_CONTACT_ERROR_M
            } else {
                f32::INFINITY
            },
        })
    }

    /// The level drawn for pixels of `pixel_m` metres at detail `detail`: the coarsest
    /// whose error is at most [`HEAD_ERROR_PIXELS`] pixels, and at most
    /// [`HAIR_CONTACT_ERROR_M`] where hair lies along the head; twice that per coarser
    /// viewer level.
    pub fn level(&self, detail: Detail, pixel_m: f32) -> usize {
        let coarser = (1u32 << detail.lod.min(Detail::MAX_LOD)) as f32;
        let allowed = (HEAD_ERROR_PIXELS * pixel_m).min(self.max_error_m) * coarser;
        coarsest_within(self.levels.iter().map(|l| l.2), allowed)
    }
}

/// How far a head level's surface may stray from the full mesh's, in pixels: at 0.6 px the
/// default view at 640×360 draws a third of the bust's triangles and looks the same (FLIP
/// mean 0.003–0.005 against the full mesh at three yaws).
pub const HEAD_ERROR_PIXELS: f32 = 0.6;

/// How far (m) a head level may stray from the full mesh when hair lies along it: braids
/// rest on the shoulders and shells on the scalp, and a surface moved by a millimetre hides
/// or bares what touches it even where that is under a pixel (the braid goldens at 320×240
/// showed it). A quarter millimetre is a few percent of a braid's radius.
pub const HAIR_CONTACT_ERROR_M: f32 = 0.00026;

/// The braids' scalp mask above which the head lies hidden under their cap: the cap is
/// opaque down to a mask of [`CAP_MASK_EDGE`](crate::shared::CAP_MASK_EDGE) (`glsl/braids/cap/cap.frag` discards below), and a triangle
/// is left out only where all its corners are further in, so the cap's per-fragment mask,
/// over another grid, covers it whole.
pub const CAP_HIDES_MASK: f32 = 0.6;

impl HeadPass {
    /// Builds the pipeline for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<HeadPass> {
        // Each vertex is a position and a normal (two vec4, as HeadBuffers packs them).
        let desc = targets
            .desc("head/head.vert", "head/head.frag")
            .vertex_streams(&[2])
            .cull_back();
        let pipeline = Pipeline::graphics(gpu, "head", &desc)?;
        Ok(HeadPass { pipeline })
    }

    /// Draws the head at the level [`HeadBuffers::level`] picks for pixels of `pixel_m`
    /// metres at the head.
    pub fn record(&self, d: Draw, head: &HeadBuffers, detail: Detail, pixel_m: f32) {
        let Draw { gpu, cmd, frame } = d;
        let (indices, count, _) = &head.levels[head.level(detail, pixel_m)];
        self.pipeline.bind(cmd, &frame.bound());
        let dev = &gpu.device;
        unsafe {
            dev.cmd_bind_vertex_buffers(cmd, 0, &[head.vertices.raw], &[0]);
            dev.cmd_bind_index_buffer(cmd, indices.raw, 0, vk::IndexType::UINT32);
            dev.cmd_draw_indexed(cmd, *count, 1, 0, 0, 0);
        }
    }
}
