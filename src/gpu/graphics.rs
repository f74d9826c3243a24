//! Graphics pipeline descriptions and the one builder every raster pass uses.
//!
//! A description starts from [`GraphicsDesc::new`] (opaque, depth-writing triangles, no
//! vertex input, no push constants, one colour target) and each pass names only what it
//! changes, so the passes carry no copies of the defaults.

use super::pipeline::{key, layouts, module, shared, Constants, Handles, HashAdapter, Pipeline};
use super::{shaders, Binding, Gpu};
use crate::error::{Result, VkContext};
use ash::vk;
use std::hash::{Hash, Hasher};

/// Colour blending of a graphics pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Hash)]
pub enum Blend {
    /// Overwrite.
    Opaque,
    /// Premultiplied-alpha "over".
    PremultipliedOver,
    /// Sum (accumulating opacity).
    Additive,
}

/// A graphics pipeline's specialization constants, value i for `constant_id` i.
pub type Specialization = [u32; 6];

/// What a graphics pipeline is.
#[derive(Clone, Copy)]
pub struct GraphicsDesc<'a> {
    /// Vertex shader path under `glsl/`.
    pub vertex: &'a str,
    /// Fragment shader path under `glsl/`.
    pub fragment: &'a str,
    /// Descriptor bindings.
    pub bindings: &'a [Binding],
    /// Vertex buffers, one entry a binding: how many `vec4` attributes each vertex of it
    /// holds, packed and in location order across bindings (empty for vertex pulling).
    pub vertex_streams: &'a [u32],
    /// Bytes from one vertex of the first stream to the next, where its vertices overlap
    /// (0: as packed, 16 bytes a `vec4`): a vertex may read its neighbours' attributes.
    pub vertex_stride: u32,
    /// Colour target format (`UNDEFINED` with `color_count` 0 for depth-only passes).
    pub color_format: vk::Format,
    /// Depth target format (`UNDEFINED` for none).
    pub depth_format: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    /// Blending.
    pub blend: Blend,
    /// Depth writes.
    pub depth_write: bool,
    /// Back-face culling.
    pub cull_back: bool,
    /// Specialization constants of both stages: value i has `constant_id` i
    /// (`SPEC_SHADOW_MODE`, `SPEC_LIGHT_PASS`, `SPEC_DISCARDS`, `SPEC_LIGHTS`,
    /// `SPEC_SHADOWED_LIGHTS` and `SPEC_ILLUMINATION` in `glsl/common/shared.glsl`).
    pub specialization: Specialization,
    /// Colour attachments, all of `color_format` (several for packed opacity slices, none
    /// for depth-only passes).
    pub color_count: u32,
}

impl<'a> GraphicsDesc<'a> {
    /// Opaque, depth-tested triangles from `glsl/<vertex>` and `glsl/<fragment>` into one
    /// `color` target of `samples`, with no depth target, bindings, vertex input or push
    /// constants until the methods below add them.
    pub fn new(
        vertex: &'a str,
        fragment: &'a str,
        color: vk::Format,
        samples: vk::SampleCountFlags,
    ) -> GraphicsDesc<'a> {
        GraphicsDesc {
            vertex,
            fragment,
            bindings: &[],
            vertex_streams: &[],
            vertex_stride: 0,
            color_format: color,
            depth_format: vk::Format::UNDEFINED,
            samples,
            blend: Blend::Opaque,
            depth_write: true,
            cull_back: false,
            specialization: [0, 0, 1, 3, 1, 0],
            color_count: 1,
        }
    }

    /// With these descriptor bindings.
    pub fn bindings(self, bindings: &'a [Binding]) -> Self {
        GraphicsDesc { bindings, ..self }
    }

    /// With vertex buffers of `vec4` attributes (see [`GraphicsDesc::vertex_streams`]).
    pub fn vertex_streams(self, vertex_streams: &'a [u32]) -> Self {
        GraphicsDesc {
            vertex_streams,
            ..self
        }
    }

    /// With the first stream's vertices `stride` bytes apart (see
    /// [`GraphicsDesc::vertex_stride`]).
    pub fn vertex_stride(self, stride: u32) -> Self {
        GraphicsDesc {
            vertex_stride: stride,
            ..self
        }
    }

    /// With a depth target of `format`.
    pub fn depth(self, format: vk::Format) -> Self {
        GraphicsDesc {
            depth_format: format,
            ..self
        }
    }

    /// Blended `blend`, writing depth or not.
    pub fn blend(self, blend: Blend, depth_write: bool) -> Self {
        GraphicsDesc {
            blend,
            depth_write,
            ..self
        }
    }

    /// Culling back faces.
    pub fn cull_back(self) -> Self {
        GraphicsDesc {
            cull_back: true,
            ..self
        }
    }

    /// With these specialization constants.
    pub fn specialized(self, specialization: Specialization) -> Self {
        GraphicsDesc {
            specialization,
            ..self
        }
    }

    /// The Vulkan vertex bindings and attributes of `vertex_streams`.
    fn vertex_input(
        &self,
    ) -> (
        Vec<vk::VertexInputBindingDescription>,
        Vec<vk::VertexInputAttributeDescription>,
    ) {
        let mut attributes = Vec::new();
        let bindings = (0u32..)
            .zip(self.vertex_streams)
            .map(|(binding, &vec4s)| {
                for i in 0..vec4s {
                    attributes.push(vk::VertexInputAttributeDescription {
                        location: attributes.len() as u32,
                        binding,
                        format: vk::Format::R32G32B32A32_SFLOAT,
                        offset: 16 * i,
                    });
                }
                vk::VertexInputBindingDescription {
                    binding,
                    stride: match (binding, self.vertex_stride) {
                        (0, s) if s > 0 => s,
                        _ => 16 * vec4s,
                    },
                    input_rate: vk::VertexInputRate::VERTEX,
                }
            })
            .collect();
        (bindings, attributes)
    }

    /// Hashes every field but the shader paths (their SPIR-V is hashed instead).
    pub(super) fn hash(&self, h: &mut dyn Hasher) {
        let mut h = HashAdapter(h);
        (self.bindings, self.vertex_streams).hash(&mut h);
        self.vertex_stride.hash(&mut h);
        (self.color_format, self.depth_format, self.samples).hash(&mut h);
        (self.blend, self.depth_write, self.cull_back).hash(&mut h);
        (self.specialization, self.color_count).hash(&mut h);
    }
}

impl Pipeline {
    /// A graphics pipeline for dynamic rendering, with dynamic viewport and scissor.
    /// Its push constants are of type `P` (`()` for none).
    pub fn graphics<P: bytemuck::Pod>(
        gpu: &Gpu,
        name: &str,
        d: &GraphicsDesc,
    ) -> Result<Pipeline<P>> {
        let (vs_words, fs_words) = (shaders::spirv(d.vertex)?, shaders::spirv(d.fragment)?);
        let push_size = std::mem::size_of::<P>() as u32;
        let key = key(gpu, name, &[&vs_words, &fs_words], |h| {
            d.hash(h);
            h.write_u32(push_size);
        });
        shared(key, d.bindings, vk::PipelineBindPoint::GRAPHICS, || {
            build(gpu, name, d, (&vs_words, &fs_words), push_size)
        })
    }
}

/// The colour blend state of one attachment.
fn attachment(blend: Blend) -> vk::PipelineColorBlendAttachmentState {
    let write = vk::PipelineColorBlendAttachmentState::default()
        .color_write_mask(vk::ColorComponentFlags::RGBA);
    let dst = match blend {
        Blend::Opaque => return write,
        Blend::PremultipliedOver => vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
        Blend::Additive => vk::BlendFactor::ONE,
    };
    write
        .blend_enable(true)
        .src_color_blend_factor(vk::BlendFactor::ONE)
        .dst_color_blend_factor(dst)
        .color_blend_op(vk::BlendOp::ADD)
        .src_alpha_blend_factor(vk::BlendFactor::ONE)
        .dst_alpha_blend_factor(dst)
        .alpha_blend_op(vk::BlendOp::ADD)
}

/// Creates the pipeline `d` describes from compiled vertex and fragment SPIR-V.
// Long: create-info structs that borrow each other down to the one create call.
pub(super) fn build(
    gpu: &Gpu,
    name: &str,
    d: &GraphicsDesc,
    (vs_words, fs_words): (&[u32], &[u32]),
    push_size: u32,
) -> Result<Handles> {
    let (set_layout, layout) = layouts(gpu, name, d.bindings, push_size)?;
    let vs = module(gpu, d.vertex, vs_words)?;
    let fs = module(gpu, d.fragment, fs_words)?;
    let constants = Constants::new(&d.specialization);
    let spec = constants.info();
    let stage = |stage, module| {
        vk::PipelineShaderStageCreateInfo::default()
            .stage(stage)
            .module(module)
            .name(c"main")
            .specialization_info(&spec)
    };
    let stages = [
        stage(vk::ShaderStageFlags::VERTEX, vs),
        stage(vk::ShaderStageFlags::FRAGMENT, fs),
    ];
    let (vertex_bindings, vertex_attributes) = d.vertex_input();
    let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
        .vertex_binding_descriptions(&vertex_bindings)
        .vertex_attribute_descriptions(&vertex_attributes);
    let assembly = vk::PipelineInputAssemblyStateCreateInfo::default()
        .topology(vk::PrimitiveTopology::TRIANGLE_LIST);
    let viewport = vk::PipelineViewportStateCreateInfo::default()
        .viewport_count(1)
        .scissor_count(1);
    let raster = vk::PipelineRasterizationStateCreateInfo::default()
        .polygon_mode(vk::PolygonMode::FILL)
        .cull_mode(match d.cull_back {
            true => vk::CullModeFlags::BACK,
            false => vk::CullModeFlags::NONE,
        })
        .front_face(vk::FrontFace::COUNTER_CLOCKWISE)
        .line_width(1.0);
    let multisample =
        vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(d.samples);
    let depth = vk::PipelineDepthStencilStateCreateInfo::default()
        .depth_test_enable(true)
        .depth_write_enable(d.depth_write)
        .depth_compare_op(vk::CompareOp::LESS_OR_EQUAL);
    let attachments = vec![attachment(d.blend); d.color_count as usize];
    let blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&attachments);
    let dynamic_states = [vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
    let dynamic = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic_states);
    let color_formats = vec![d.color_format; d.color_count as usize];
    let mut rendering = vk::PipelineRenderingCreateInfo::default()
        .color_attachment_formats(&color_formats)
        .depth_attachment_format(d.depth_format);
    let info = [vk::GraphicsPipelineCreateInfo::default()
        .stages(&stages)
        .vertex_input_state(&vertex_input)
        .input_assembly_state(&assembly)
        .viewport_state(&viewport)
        .rasterization_state(&raster)
        .multisample_state(&multisample)
        .depth_stencil_state(&depth)
        .color_blend_state(&blend)
        .dynamic_state(&dynamic)
        .layout(layout)
        .push_next(&mut rendering)];
    let raw = unsafe {
        gpu.device
            .create_graphics_pipelines(vk::PipelineCache::null(), &info, None)
    };
    unsafe {
        gpu.device.destroy_shader_module(vs, None);
        gpu.device.destroy_shader_module(fs, None);
    }
    let raw = raw.map_err(|(_, e)| e).vk("creating a graphics pipeline")?[0];
    Ok(Handles::named(gpu, name, raw, (set_layout, layout)))
}
