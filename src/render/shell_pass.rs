//! Pass: curly hair as alpha-blended shells and silhouette fins (`glsl/shells/`).

use super::shell_gen::ShellTextures;
use crate::error::Result;
use crate::gpu::{Binding, Blend, Bound, Buffer, Gpu, GraphicsDesc, Pipeline, Sampler};
use crate::model::curly::{CurlyParams, ShellMesh, ShellTexcoord, ShellVertex};
use crate::shared::{BIND_FRAME, BIND_SHELL_OPACITY, BIND_SHELL_TANGENT};
use ash::vk;

/// Push constants of both pipelines (32 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct ShellDraw {
    shells: u32,
    shading: u32,
    shadow_floor: f32,
    shadow_gamma: f32,
    fins: u32,
    pad: [u32; 3],
}

/// The shell and fin meshes on the GPU.
pub struct ShellBuffers {
    vertices: Buffer,
    texcoords: Buffer,
    indices: Buffer,
    index_count: u32,
    fin_vertices: Buffer,
    fin_texcoords: Buffer,
    fin_indices: Buffer,
    fin_index_count: u32,
    draw: ShellDraw,
}

impl ShellBuffers {
    /// Uploads the meshes.
    pub fn new(gpu: &Gpu, mesh: &ShellMesh, p: &CurlyParams) -> Result<ShellBuffers> {
        let vb = vk::BufferUsageFlags::VERTEX_BUFFER;
        let ib = vk::BufferUsageFlags::INDEX_BUFFER;
        Ok(ShellBuffers {
            vertices: Buffer::with_data(gpu, "shell vertices", &mesh.vertices, vb)?,
            texcoords: Buffer::with_data(gpu, "shell texcoords", &mesh.texcoords, vb)?,
            indices: Buffer::with_data(gpu, "shell indices", &mesh.indices, ib)?,
            index_count: mesh.indices.len() as u32,
            fin_vertices: Buffer::with_data(gpu, "fin vertices", &mesh.fin_vertices, vb)?,
            fin_texcoords: Buffer::with_data(gpu, "fin texcoords", &mesh.fin_texcoords, vb)?,
            fin_indices: Buffer::with_data(gpu, "fin indices", &mesh.fin_indices, ib)?,
            fin_index_count: mesh.fin_indices.len() as u32,
            draw: ShellDraw {
                shells: p.shells,
                shading: p.shading.shader_value(),
                shadow_floor: p.shadow_floor,
                shadow_gamma: p.shadow_gamma,
                fins: p.fins as u32,
                pad: [0; 3],
            },
        })
    }
}

/// The shell and fin pipelines and their sampler.
pub struct ShellPass {
    shells: Pipeline,
    fins: Pipeline,
    sampler: Sampler,
}

impl ShellPass {
    /// Builds both pipelines for the given targets.
    pub fn new(
        gpu: &Gpu,
        color: vk::Format,
        depth: vk::Format,
        samples: vk::SampleCountFlags,
    ) -> Result<ShellPass> {
        let vb = [
            vk::VertexInputBindingDescription {
                binding: 0,
                stride: std::mem::size_of::<ShellVertex>() as u32,
                input_rate: vk::VertexInputRate::VERTEX,
            },
            vk::VertexInputBindingDescription {
                binding: 1,
                stride: std::mem::size_of::<ShellTexcoord>() as u32,
                input_rate: vk::VertexInputRate::VERTEX,
            },
        ];
        let attr = |location, binding, offset| vk::VertexInputAttributeDescription {
            location,
            binding,
            format: vk::Format::R32G32B32A32_SFLOAT,
            offset,
        };
        let va = [attr(0, 0, 0), attr(1, 0, 16), attr(2, 0, 32), attr(3, 1, 0)];
        let bindings = [
            Binding::uniform(BIND_FRAME),
            Binding::sampler(BIND_SHELL_OPACITY),
            Binding::sampler(BIND_SHELL_TANGENT),
        ];
        let make = |name: &str, vertex: &str, fragment: &str| {
            Pipeline::graphics(
                gpu,
                name,
                &GraphicsDesc {
                    vertex,
                    fragment,
                    bindings: &bindings,
                    push_size: std::mem::size_of::<ShellDraw>() as u32,
                    vertex_bindings: &vb,
                    vertex_attributes: &va,
                    topology: vk::PrimitiveTopology::TRIANGLE_LIST,
                    color_format: color,
                    depth_format: depth,
                    samples,
                    blend: Blend::PremultipliedOver,
                    depth_write: false,
                    cull_back: false,
                    alpha_to_coverage: false,
                },
            )
        };
        Ok(ShellPass {
            shells: make("shells", "shells/shells.vert", "shells/shells.frag")?,
            fins: make("fins", "shells/fins.vert", "shells/fins.frag")?,
            sampler: Sampler::new(gpu, "shell sampler", true)?,
        })
    }

    /// Draws the shells inner to outer (back to front seen from outside), then the fins.
    pub fn record(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        frame: &Buffer,
        b: &ShellBuffers,
        t: &ShellTextures,
    ) {
        let image = |img: &crate::gpu::Image, binding| {
            Bound::Image(
                binding,
                vk::DescriptorImageInfo {
                    sampler: self.sampler.raw,
                    image_view: img.view,
                    image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
                },
            )
        };
        let bound = [
            Bound::Buffer(BIND_FRAME, frame.descriptor()),
            image(&t.opacity, BIND_SHELL_OPACITY),
            image(&t.tangent, BIND_SHELL_TANGENT),
        ];
        let d = &gpu.device;
        self.shells.bind(cmd, &bound);
        self.shells.push(cmd, &b.draw);
        unsafe {
            d.cmd_bind_vertex_buffers(cmd, 0, &[b.vertices.raw, b.texcoords.raw], &[0, 0]);
            d.cmd_bind_index_buffer(cmd, b.indices.raw, 0, vk::IndexType::UINT32);
            d.cmd_draw_indexed(cmd, b.index_count, b.draw.shells, 0, 0, 0);
        }
        if b.draw.fins != 0 && b.fin_index_count > 0 {
            self.fins.bind(cmd, &bound);
            self.fins.push(cmd, &b.draw);
            unsafe {
                d.cmd_bind_vertex_buffers(
                    cmd,
                    0,
                    &[b.fin_vertices.raw, b.fin_texcoords.raw],
                    &[0, 0],
                );
                d.cmd_bind_index_buffer(cmd, b.fin_indices.raw, 0, vk::IndexType::UINT32);
                d.cmd_draw_indexed(cmd, b.fin_index_count, 1, 0, 0, 0);
            }
        }
    }
}
