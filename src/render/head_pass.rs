//! Pass: the head mesh with skin shading (`glsl/head/`).

use super::detail::Detail;
use super::scene::HeadModel;
use super::targets::{Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu, Pipeline};
use crate::model::head::Mesh;
use ash::vk;

/// The head pipeline.
pub struct HeadPass {
    pipeline: Pipeline,
}

/// One mesh of the head on the GPU.
struct HeadMesh {
    vertices: Buffer,
    indices: Buffer,
    index_count: u32,
}

impl HeadMesh {
    /// Uploads `m`, with the hairline mask in each position's w.
    fn new(gpu: &Gpu, m: &Mesh, mask: &[f32]) -> Result<HeadMesh> {
        let vertices: Vec<[f32; 8]> = (0..m.positions.len())
            .map(|i| {
                let (p, n) = (m.positions[i], m.normals[i]);
                let surface = m.surface.get(i).copied().unwrap_or(0.0);
                [p.x, p.y, p.z, mask[i], n.x, n.y, n.z, surface]
            })
            .collect();
        Ok(HeadMesh {
            vertices: Buffer::with_data(
                gpu,
                "head vertices",
                &vertices,
                vk::BufferUsageFlags::VERTEX_BUFFER,
            )?,
            indices: Buffer::with_data(
                gpu,
                "head indices",
                &m.indices,
                vk::BufferUsageFlags::INDEX_BUFFER,
            )?,
            index_count: m.indices.len() as u32,
        })
    }
}

/// The head on the GPU: its mesh, and the coarse one drawn below full detail.
pub struct HeadBuffers {
    full: HeadMesh,
    coarse: HeadMesh,
}

impl HeadBuffers {
    /// Uploads both meshes. `mask` is the hair mask per vertex of the full mesh (where the
    /// scalp takes the hair colour); the coarse mesh takes its clusters' means.
    pub fn new(gpu: &Gpu, model: &HeadModel, mask: &[f32]) -> Result<HeadBuffers> {
        let coarse = &model.coarse;
        Ok(HeadBuffers {
            full: HeadMesh::new(gpu, &model.mesh, mask)?,
            coarse: HeadMesh::new(gpu, &coarse.mesh, &coarse.average(mask))?,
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
        unsafe {
            gpu.device
                .cmd_bind_vertex_buffers(cmd, 0, &[head.vertices.raw], &[0]);
            gpu.device
                .cmd_bind_index_buffer(cmd, head.indices.raw, 0, vk::IndexType::UINT32);
            gpu.device
                .cmd_draw_indexed(cmd, head.index_count, 1, 0, 0, 0);
        }
    }
}
