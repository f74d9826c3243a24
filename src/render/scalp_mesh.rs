//! The scalp grid's meshes on the GPU: the vertices and indices of a mesh over the scalp
//! (the shells, their fins, the braids' scalp cap), with the tile coordinates as a second
//! vertex stream, and the hairline mask both look up per fragment.

use crate::error::Result;
use crate::gpu::{Buffer, Gpu, IndexedMesh, TexelBuffer};
use crate::model::curly::{ShellMesh, ShellTexcoord, ShellVertex};
use ash::vk;

/// The shell mesh's vertex streams, for every pipeline that draws it (the shells, the
/// fins, the scalp cap): binding 0 is ShellVertex (four vec4), binding 1 ShellTexcoord.
pub const SHELL_MESH_STREAMS: &[u32] = &[4, 1];
const _: () = assert!(std::mem::size_of::<ShellVertex>() == 64);
const _: () = assert!(std::mem::size_of::<ShellTexcoord>() == 16);

/// A mesh over the scalp grid (shells, fins or the scalp cap) on the GPU: the vertices
/// and indices, and the tile coordinates as a second vertex stream.
pub struct ShellMeshBuffers {
    mesh: IndexedMesh,
    texcoords: Buffer,
}

impl ShellMeshBuffers {
    /// Uploads one mesh.
    pub fn new(
        gpu: &Gpu,
        name: &str,
        vertices: &[ShellVertex],
        texcoords: &[ShellTexcoord],
        indices: &[u32],
    ) -> Result<Self> {
        let vb = vk::BufferUsageFlags::VERTEX_BUFFER;
        Ok(ShellMeshBuffers {
            mesh: IndexedMesh::new(gpu, name, vertices, indices)?,
            texcoords: Buffer::with_data(gpu, &format!("{name} texcoords"), texcoords, vb)?,
        })
    }

    /// The scalp grid itself (for the cap).
    pub fn scalp(gpu: &Gpu, name: &str, mesh: &ShellMesh) -> Result<Self> {
        Self::new(gpu, name, &mesh.vertices, &mesh.texcoords, &mesh.indices)
    }

    /// Rewrites the index list in place (the fins' back-to-front order).
    pub fn write_indices(&mut self, indices: &[u32]) {
        self.mesh.indices_mut().write(indices);
    }

    /// Binds and draws `instances` copies.
    pub fn draw(&self, gpu: &Gpu, cmd: vk::CommandBuffer, instances: u32) {
        if self.mesh.index_count == 0 {
            return;
        }
        self.bind(gpu, cmd);
        unsafe {
            gpu.device
                .cmd_draw_indexed(cmd, self.mesh.index_count, instances, 0, 0, 0);
        }
    }

    /// Binds and draws `instances` copies of the index ranges `(first, count)` only, copy
    /// by copy: copy i of every range before copy i + 1 of any, as one instanced draw of
    /// the whole mesh would.
    pub fn draw_ranges(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        instances: u32,
        ranges: &[(u32, u32)],
    ) {
        self.draw_copies(gpu, cmd, instances, None, |_| ranges);
    }

    /// As [`Self::draw_ranges`], with copy i drawing `ranges(i)` of `indices` (or of the
    /// mesh's own index list).
    pub fn draw_copies<'a>(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        instances: u32,
        indices: Option<&Buffer>,
        ranges: impl Fn(u32) -> &'a [(u32, u32)],
    ) {
        if self.mesh.index_count == 0 || instances == 0 {
            return;
        }
        self.bind_with(gpu, cmd, indices.unwrap_or(self.mesh.indices()));
        for instance in 0..instances {
            for &(first, count) in ranges(instance) {
                unsafe {
                    gpu.device
                        .cmd_draw_indexed(cmd, count, 1, first, 0, instance)
                };
            }
        }
    }

    /// Binds the vertices with another index list, `count` indices of `indices`, and draws
    /// `instances` copies.
    pub fn draw_other(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        instances: u32,
        (indices, count): (&Buffer, u32),
    ) {
        if count == 0 {
            return;
        }
        self.bind_with(gpu, cmd, indices);
        unsafe { gpu.device.cmd_draw_indexed(cmd, count, instances, 0, 0, 0) };
    }

    fn bind(&self, gpu: &Gpu, cmd: vk::CommandBuffer) {
        self.bind_with(gpu, cmd, self.mesh.indices());
    }

    fn bind_with(&self, gpu: &Gpu, cmd: vk::CommandBuffer, indices: &Buffer) {
        let d = &gpu.device;
        unsafe {
            let streams = [self.mesh.vertices().raw, self.texcoords.raw];
            d.cmd_bind_vertex_buffers(cmd, 0, &streams, &[0, 0]);
            d.cmd_bind_index_buffer(cmd, indices.raw, 0, vk::IndexType::UINT32);
        }
    }
}

/// The hairline mask at every vertex of the scalp grid `mesh`, as the shells and the cap
/// look it up per fragment (`glsl/common/hairline_mask.glsl`).
pub fn hairline_masks(gpu: &Gpu, name: &str, mesh: &ShellMesh) -> Result<TexelBuffer> {
    let masks: Vec<[f32; 4]> = mesh
        .vertices
        .iter()
        .map(|v| [v.position[3], 0.0, 0.0, 0.0])
        .collect();
    TexelBuffer::with_data(gpu, name, &masks)
}
