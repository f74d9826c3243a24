//! Pass: beads, cuffs and bands on the braids (`glsl/accessories/`), lit from the camera
//! under the hair's shadows. They are not drawn into the light's maps: a few millimetres
//! across, they would cast next to nothing, and in maps whose slices are centimetres deep
//! each would shadow itself and the braid through it in blotches.

use super::targets::{Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Buffer, Gpu, Pipeline};
use crate::model::accessories::AccessoryMesh;
use ash::vk;

/// The accessory pipelines.
pub struct AccessoryPass {
    camera: Pipeline,
}

/// A layer's accessories on the GPU.
pub struct AccessoryBuffers {
    vertices: Buffer,
    indices: Buffer,
    /// Indices drawn.
    pub index_count: u32,
}

impl AccessoryBuffers {
    /// Uploads `mesh`; `None` when it is empty.
    pub fn new(gpu: &Gpu, mesh: &AccessoryMesh) -> Result<Option<AccessoryBuffers>> {
        if mesh.indices.is_empty() {
            return Ok(None);
        }
        Ok(Some(AccessoryBuffers {
            vertices: Buffer::with_data(
                gpu,
                "accessory vertices",
                &mesh.vertices,
                vk::BufferUsageFlags::VERTEX_BUFFER,
            )?,
            indices: Buffer::with_data(
                gpu,
                "accessory indices",
                &mesh.indices,
                vk::BufferUsageFlags::INDEX_BUFFER,
            )?,
            index_count: mesh.indices.len() as u32,
        }))
    }
}

impl AccessoryPass {
    /// Builds the pipeline for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<AccessoryPass> {
        // Each vertex is four vec4, as AccessoryMesh packs them. Not culled: a hole's
        // inside shows past the braid.
        let desc = targets
            .desc("accessories/accessory.vert", "accessories/accessory.frag")
            .vertex_streams(&[4]);
        Ok(AccessoryPass {
            camera: Pipeline::graphics(gpu, "accessories", &desc)?,
        })
    }

    fn draw_mesh(gpu: &Gpu, cmd: vk::CommandBuffer, a: &AccessoryBuffers) {
        let d = &gpu.device;
        unsafe {
            d.cmd_bind_vertex_buffers(cmd, 0, &[a.vertices.raw], &[0]);
            d.cmd_bind_index_buffer(cmd, a.indices.raw, 0, vk::IndexType::UINT32);
            d.cmd_draw_indexed(cmd, a.index_count, 1, 0, 0, 0);
        }
    }

    /// Draws them from the camera, lit.
    pub fn record(&self, d: Draw, a: &AccessoryBuffers) {
        self.camera.bind(d.cmd, &d.frame.bound());
        Self::draw_mesh(d.gpu, d.cmd, a);
    }
}
