//! Pass: beads, cuffs and bands on the braids (`glsl/braids/accessories/`), lit from the camera
//! under the hair's shadows. They are not drawn into the light's maps: a few millimetres
//! across, they would cast next to nothing, and in maps whose slices are centimetres deep
//! each would shadow itself and the braid through it in blotches.

use crate::error::Result;
use crate::gpu::{Gpu, IndexedMesh, Pipeline};
use crate::model::accessories::AccessoryMesh;
use crate::render::targets::{Draw, RasterTargets};

/// The accessory pipelines.
pub struct AccessoryPass {
    camera: Pipeline,
}

/// A layer's accessories on the GPU.
pub struct AccessoryBuffers(IndexedMesh);

impl AccessoryBuffers {
    /// Uploads `mesh`; `None` when it is empty.
    pub fn new(gpu: &Gpu, mesh: &AccessoryMesh) -> Result<Option<AccessoryBuffers>> {
        if mesh.indices.is_empty() {
            return Ok(None);
        }
        let m = IndexedMesh::new(gpu, "accessory", &mesh.vertices, &mesh.indices)?;
        Ok(Some(AccessoryBuffers(m)))
    }
}

impl AccessoryPass {
    /// Builds the pipeline for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<AccessoryPass> {
        // Each vertex is four vec4, as AccessoryMesh packs them. Not culled: a hole's
        // inside shows past the braid.
        let desc = targets
            .desc(
                "braids/accessories/accessory.vert",
                "braids/accessories/accessory.frag",
            )
            .vertex_streams(&[4]);
        Ok(AccessoryPass {
            camera: Pipeline::graphics(gpu, "accessories", &desc)?,
        })
    }

    /// Draws them from the camera, lit.
    pub fn record(&self, d: Draw, a: &AccessoryBuffers) {
        self.camera.bind(d.cmd, &d.frame.bound());
        a.0.draw(d.gpu, d.cmd);
    }
}
