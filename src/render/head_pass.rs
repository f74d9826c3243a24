//! Pass: the head mesh with skin shading (`glsl/head/`).

use super::detail::Detail;
use super::scene::HeadModel;
use super::targets::{Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Gpu, IndexedMesh, Pipeline};
use crate::model::head::Mesh;

/// The head pipeline.
pub struct HeadPass {
    pipeline: Pipeline,
}

/// Uploads `m` as the head pass draws it, with the hairline mask in each position's w.
fn head_mesh(gpu: &Gpu, m: &Mesh, mask: &[f32]) -> Result<IndexedMesh> {
    let vertices: Vec<[f32; 8]> = (0..m.positions.len())
        .map(|i| {
            let (p, n) = (m.positions[i], m.normals[i]);
            let surface = m.surface.get(i).copied().unwrap_or(0.0);
            [p.x, p.y, p.z, mask[i], n.x, n.y, n.z, surface]
        })
        .collect();
    IndexedMesh::new(gpu, "head", &vertices, &m.indices)
}

/// The head on the GPU: its mesh, and the coarse one drawn below full detail.
pub struct HeadBuffers {
    full: IndexedMesh,
    coarse: IndexedMesh,
}

impl HeadBuffers {
    /// Uploads both meshes. `mask` is the hair mask per vertex of the full mesh (where the
    /// scalp takes the hair colour); the coarse mesh takes its clusters' means.
    pub fn new(gpu: &Gpu, model: &HeadModel, mask: &[f32]) -> Result<HeadBuffers> {
        let coarse = &model.coarse;
        Ok(HeadBuffers {
            full: head_mesh(gpu, &model.mesh, mask)?,
            coarse: head_mesh(gpu, &coarse.mesh, &coarse.average(mask))?,
        })
    }
}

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

    /// Draws the head: its coarse mesh from level of detail 2 on (half resolution and less,
    /// where its cells are a few pixels).
    pub fn record(&self, d: Draw, head: &HeadBuffers, detail: Detail) {
        let Draw { gpu, cmd, frame } = d;
        let head = match detail.lod {
            0 | 1 => &head.full,
            _ => &head.coarse,
        };
        self.pipeline.bind(cmd, &frame.bound());
        head.draw(gpu, cmd);
    }
}
