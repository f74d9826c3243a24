//! Compute and graphics pipelines (dynamic rendering) with push descriptors.
//!
//! A pipeline built again from the same SPIR-V and description, while the first is still
//! alive, shares it: a hot reload rebuilds only what changed, and never holds two copies of
//! an unchanged pipeline at once (on lavapipe each one holds its JIT-compiled code).

use super::{shaders, Gpu};
use crate::error::{Result, VkContext};
use ash::vk;
use ash::vk::Handle;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, Weak};

/// One descriptor binding of a pipeline's single push-descriptor set.
#[derive(Debug, Clone, Copy, Hash)]
pub struct Binding {
    /// Binding index (from `glsl/common/shared.glsl`).
    pub binding: u32,
    /// Descriptor type.
    pub ty: vk::DescriptorType,
}

impl Binding {
    /// A storage buffer.
    pub const fn storage(binding: u32) -> Binding {
        Binding {
            binding,
            ty: vk::DescriptorType::STORAGE_BUFFER,
        }
    }
    /// A uniform buffer.
    pub const fn uniform(binding: u32) -> Binding {
        Binding {
            binding,
            ty: vk::DescriptorType::UNIFORM_BUFFER,
        }
    }
    /// A uniform texel buffer (`samplerBuffer`).
    pub const fn texels(binding: u32) -> Binding {
        Binding {
            binding,
            ty: vk::DescriptorType::UNIFORM_TEXEL_BUFFER,
        }
    }
    /// A combined image sampler.
    pub const fn sampler(binding: u32) -> Binding {
        Binding {
            binding,
            ty: vk::DescriptorType::COMBINED_IMAGE_SAMPLER,
        }
    }
}

impl Bound {
    /// The binding it is bound at.
    pub fn binding(&self) -> u32 {
        match *self {
            Bound::Buffer(b, _) | Bound::Image(b, _) | Bound::Texels(b, _) => b,
        }
    }
}

/// The descriptor info of one [`Bound`], in the slot of its kind (the others unused).
#[derive(Default)]
struct BoundInfo {
    buffer: [vk::DescriptorBufferInfo; 1],
    image: [vk::DescriptorImageInfo; 1],
    view: [vk::BufferView; 1],
}

impl BoundInfo {
    fn of(b: &Bound) -> BoundInfo {
        let mut info = BoundInfo::default();
        match *b {
            Bound::Buffer(_, buffer) => info.buffer = [buffer],
            Bound::Image(_, image) => info.image = [image],
            Bound::Texels(_, view) => info.view = [view],
        }
        info
    }
}

/// A resource bound by push descriptor.
pub enum Bound {
    /// A buffer at a binding.
    Buffer(u32, vk::DescriptorBufferInfo),
    /// An image at a binding.
    Image(u32, vk::DescriptorImageInfo),
    /// A texel buffer view at a binding.
    Texels(u32, vk::BufferView),
}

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

/// What a graphics pipeline is.
#[derive(Clone, Copy)]
pub struct GraphicsDesc<'a> {
    /// Vertex shader path under `glsl/`.
    pub vertex: &'a str,
    /// Fragment shader path under `glsl/`.
    pub fragment: &'a str,
    /// Descriptor bindings.
    pub bindings: &'a [Binding],
    /// Push-constant bytes.
    pub push_size: u32,
    /// Vertex buffer bindings (empty for vertex pulling).
    pub vertex_bindings: &'a [vk::VertexInputBindingDescription],
    /// Vertex attributes.
    pub vertex_attributes: &'a [vk::VertexInputAttributeDescription],
    /// Primitive topology.
    pub topology: vk::PrimitiveTopology,
    /// Colour target format.
    pub color_format: vk::Format,
    /// Depth target format.
    pub depth_format: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    /// Blending.
    pub blend: Blend,
    /// Depth writes.
    pub depth_write: bool,
    /// Back-face culling.
    pub cull_back: bool,
    /// Alpha to coverage (order-independent thin-strand coverage under MSAA).
    pub alpha_to_coverage: bool,
    /// Specialization constants of both stages: value i has `constant_id` i
    /// (`SPEC_SHADOW_MODE` and `SPEC_LIGHT_PASS` in `glsl/common/shared.glsl`).
    pub specialization: [u32; 2],
    /// Colour attachments, all of `color_format` (several for packed opacity slices, none
    /// for depth-only passes).
    pub color_count: u32,
}

/// A pipeline, its layout and its push-descriptor set layout.
pub struct Pipeline {
    /// The Vulkan objects, destroyed when the last pipeline sharing them goes.
    handles: Arc<Handles>,
    types: Vec<(u32, vk::DescriptorType)>,
    /// Compute or graphics.
    pub bind_point: vk::PipelineBindPoint,
}

/// The Vulkan objects of a pipeline.
struct Handles {
    gpu: Gpu,
    raw: vk::Pipeline,
    layout: vk::PipelineLayout,
    set_layout: vk::DescriptorSetLayout,
}

impl Drop for Handles {
    fn drop(&mut self) {
        unsafe {
            self.gpu.device.destroy_pipeline(self.raw, None);
            self.gpu.device.destroy_pipeline_layout(self.layout, None);
            self.gpu
                .device
                .destroy_descriptor_set_layout(self.set_layout, None);
        }
    }
}

/// Live pipelines by a hash of the device, the name, the SPIR-V and the description.
static LIVE: Mutex<Option<HashMap<u64, Weak<Handles>>>> = Mutex::new(None);

/// Pipelines asked for and pipelines actually created, since the process started.
static ASKED: AtomicU64 = AtomicU64::new(0);
static CREATED: AtomicU64 = AtomicU64::new(0);

/// How many pipelines were asked for, and how many of them were created rather than shared
/// with a live one, since the process started.
pub fn pipeline_counts() -> (u64, u64) {
    (
        ASKED.load(Ordering::Relaxed),
        CREATED.load(Ordering::Relaxed),
    )
}

/// The live pipeline built from the same inputs as `key`, or a new one from `build`.
fn shared(
    key: u64,
    bindings: &[Binding],
    bind_point: vk::PipelineBindPoint,
    build: impl FnOnce() -> Result<Handles>,
) -> Result<Pipeline> {
    let mut live = LIVE.lock().unwrap_or_else(|e| e.into_inner());
    let live = live.get_or_insert_with(HashMap::new);
    ASKED.fetch_add(1, Ordering::Relaxed);
    let handles = match live.get(&key).and_then(Weak::upgrade) {
        Some(h) => h,
        None => {
            let h = Arc::new(build()?);
            CREATED.fetch_add(1, Ordering::Relaxed);
            live.retain(|_, w| w.strong_count() > 0);
            live.insert(key, Arc::downgrade(&h));
            h
        }
    };
    Ok(Pipeline {
        handles,
        types: types(bindings),
        bind_point,
    })
}

/// A hash of everything a pipeline is built from.
fn key(gpu: &Gpu, name: &str, words: &[&[u32]], hash_rest: impl FnOnce(&mut dyn Hasher)) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    gpu.device.handle().as_raw().hash(&mut h);
    name.hash(&mut h);
    words.hash(&mut h);
    hash_rest(&mut h);
    h.finish()
}

fn module(gpu: &Gpu, path: &str, words: &[u32]) -> Result<vk::ShaderModule> {
    let m = unsafe {
        gpu.device
            .create_shader_module(&vk::ShaderModuleCreateInfo::default().code(words), None)
    }
    .vk("creating a shader module")?;
    gpu.name(m, path);
    Ok(m)
}

fn layouts(
    gpu: &Gpu,
    name: &str,
    bindings: &[Binding],
    push_size: u32,
) -> Result<(vk::DescriptorSetLayout, vk::PipelineLayout)> {
    let b: Vec<_> = bindings
        .iter()
        .map(|b| {
            vk::DescriptorSetLayoutBinding::default()
                .binding(b.binding)
                .descriptor_type(b.ty)
                .descriptor_count(1)
                .stage_flags(vk::ShaderStageFlags::ALL)
        })
        .collect();
    let set_layout = unsafe {
        gpu.device.create_descriptor_set_layout(
            &vk::DescriptorSetLayoutCreateInfo::default()
                .flags(vk::DescriptorSetLayoutCreateFlags::PUSH_DESCRIPTOR_KHR)
                .bindings(&b),
            None,
        )
    }
    .vk("creating a descriptor set layout")?;
    let ranges = [vk::PushConstantRange {
        stage_flags: vk::ShaderStageFlags::ALL,
        offset: 0,
        size: push_size,
    }];
    let sets = [set_layout];
    let mut info = vk::PipelineLayoutCreateInfo::default().set_layouts(&sets);
    if push_size > 0 {
        info = info.push_constant_ranges(&ranges);
    }
    let layout = unsafe { gpu.device.create_pipeline_layout(&info, None) }
        .vk("creating a pipeline layout")?;
    gpu.name(layout, name);
    Ok((set_layout, layout))
}

fn types(bindings: &[Binding]) -> Vec<(u32, vk::DescriptorType)> {
    bindings.iter().map(|b| (b.binding, b.ty)).collect()
}

impl Pipeline {
    /// A compute pipeline from `glsl/<shader>`.
    pub fn compute(
        gpu: &Gpu,
        name: &str,
        shader: &str,
        bindings: &[Binding],
        push_size: u32,
    ) -> Result<Pipeline> {
        let words = shaders::spirv(shader)?;
        let key = key(gpu, name, &[&words], |h| {
            bindings.hash(&mut HashAdapter(h));
            h.write_u32(push_size);
        });
        shared(key, bindings, vk::PipelineBindPoint::COMPUTE, || {
            Self::build_compute(gpu, name, shader, &words, bindings, push_size)
        })
    }

    fn build_compute(
        gpu: &Gpu,
        name: &str,
        shader: &str,
        words: &[u32],
        bindings: &[Binding],
        push_size: u32,
    ) -> Result<Handles> {
        let (set_layout, layout) = layouts(gpu, name, bindings, push_size)?;
        let m = module(gpu, shader, words)?;
        let stage = vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::COMPUTE)
            .module(m)
            .name(c"main");
        let info = [vk::ComputePipelineCreateInfo::default()
            .stage(stage)
            .layout(layout)];
        let raw = unsafe {
            gpu.device
                .create_compute_pipelines(vk::PipelineCache::null(), &info, None)
        };
        unsafe { gpu.device.destroy_shader_module(m, None) };
        let raw = raw.map_err(|(_, e)| e).vk("creating a compute pipeline")?[0];
        gpu.name(raw, name);
        Ok(Handles {
            gpu: gpu.clone(),
            raw,
            layout,
            set_layout,
        })
    }

    /// A graphics pipeline for dynamic rendering, with dynamic viewport and scissor.
    pub fn graphics(gpu: &Gpu, name: &str, d: &GraphicsDesc) -> Result<Pipeline> {
        let (vs_words, fs_words) = (shaders::spirv(d.vertex)?, shaders::spirv(d.fragment)?);
        let key = key(gpu, name, &[&vs_words, &fs_words], |h| d.hash(h));
        shared(key, d.bindings, vk::PipelineBindPoint::GRAPHICS, || {
            Self::build_graphics(gpu, name, d, &vs_words, &fs_words)
        })
    }

    fn build_graphics(
        gpu: &Gpu,
        name: &str,
        d: &GraphicsDesc,
        vs_words: &[u32],
        fs_words: &[u32],
    ) -> Result<Handles> {
        let (set_layout, layout) = layouts(gpu, name, d.bindings, d.push_size)?;
        let vs = module(gpu, d.vertex, vs_words)?;
        let fs = module(gpu, d.fragment, fs_words)?;
        let entries: Vec<_> = (0..d.specialization.len() as u32)
            .map(|i| vk::SpecializationMapEntry {
                constant_id: i,
                offset: 4 * i,
                size: 4,
            })
            .collect();
        let data: Vec<u8> = d
            .specialization
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let spec = vk::SpecializationInfo::default()
            .map_entries(&entries)
            .data(&data);
        let stages = [
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::VERTEX)
                .module(vs)
                .name(c"main")
                .specialization_info(&spec),
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::FRAGMENT)
                .module(fs)
                .name(c"main")
                .specialization_info(&spec),
        ];
        let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
            .vertex_binding_descriptions(d.vertex_bindings)
            .vertex_attribute_descriptions(d.vertex_attributes);
        let assembly = vk::PipelineInputAssemblyStateCreateInfo::default().topology(d.topology);
        let viewport = vk::PipelineViewportStateCreateInfo::default()
            .viewport_count(1)
            .scissor_count(1);
        let raster = vk::PipelineRasterizationStateCreateInfo::default()
            .polygon_mode(vk::PolygonMode::FILL)
            .cull_mode(if d.cull_back {
                vk::CullModeFlags::BACK
            } else {
                vk::CullModeFlags::NONE
            })
            .front_face(vk::FrontFace::COUNTER_CLOCKWISE)
            .line_width(1.0);
        let multisample = vk::PipelineMultisampleStateCreateInfo::default()
            .rasterization_samples(d.samples)
            .alpha_to_coverage_enable(d.alpha_to_coverage);
        let depth = vk::PipelineDepthStencilStateCreateInfo::default()
            .depth_test_enable(true)
            .depth_write_enable(d.depth_write)
            .depth_compare_op(vk::CompareOp::LESS_OR_EQUAL);
        let attachment = match d.blend {
            Blend::Opaque | Blend::Additive => vk::PipelineColorBlendAttachmentState::default()
                .color_write_mask(vk::ColorComponentFlags::RGBA),
            Blend::PremultipliedOver => vk::PipelineColorBlendAttachmentState::default()
                .blend_enable(true)
                .src_color_blend_factor(vk::BlendFactor::ONE)
                .dst_color_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .color_blend_op(vk::BlendOp::ADD)
                .src_alpha_blend_factor(vk::BlendFactor::ONE)
                .dst_alpha_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .alpha_blend_op(vk::BlendOp::ADD)
                .color_write_mask(vk::ColorComponentFlags::RGBA),
        };
        let attachment = if d.blend == Blend::Additive {
            vk::PipelineColorBlendAttachmentState::default()
                .blend_enable(true)
                .src_color_blend_factor(vk::BlendFactor::ONE)
                .dst_color_blend_factor(vk::BlendFactor::ONE)
                .color_blend_op(vk::BlendOp::ADD)
                .src_alpha_blend_factor(vk::BlendFactor::ONE)
                .dst_alpha_blend_factor(vk::BlendFactor::ONE)
                .alpha_blend_op(vk::BlendOp::ADD)
                .color_write_mask(vk::ColorComponentFlags::RGBA)
        } else {
            attachment
        };
        let attachments = vec![attachment; d.color_count as usize];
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
        gpu.name(raw, name);
        Ok(Handles {
            gpu: gpu.clone(),
            raw,
            layout,
            set_layout,
        })
    }

    /// Binds the pipeline and pushes its descriptors.
    pub fn bind(&self, cmd: vk::CommandBuffer, bound: &[Bound]) {
        // Each write borrows its info from here; one slot per binding, of its own kind.
        let infos: Vec<BoundInfo> = bound.iter().map(BoundInfo::of).collect();
        let writes: Vec<vk::WriteDescriptorSet> = bound
            .iter()
            .zip(&infos)
            .map(|(b, info)| {
                let write = vk::WriteDescriptorSet::default()
                    .dst_binding(b.binding())
                    .descriptor_type(self.binding_type(b.binding()));
                match b {
                    Bound::Buffer(..) => write.buffer_info(&info.buffer),
                    Bound::Image(..) => write.image_info(&info.image),
                    Bound::Texels(..) => write.texel_buffer_view(&info.view),
                }
            })
            .collect();
        unsafe {
            self.handles
                .gpu
                .device
                .cmd_bind_pipeline(cmd, self.bind_point, self.handles.raw);
            if !writes.is_empty() {
                self.handles.gpu.push_descriptor.cmd_push_descriptor_set(
                    cmd,
                    self.bind_point,
                    self.handles.layout,
                    0,
                    &writes,
                );
            }
        }
    }

    fn binding_type(&self, binding: u32) -> vk::DescriptorType {
        self.types
            .iter()
            .find(|(b, _)| *b == binding)
            .map_or(vk::DescriptorType::STORAGE_BUFFER, |(_, t)| *t)
    }

    /// Pushes constants (all stages).
    pub fn push<T: Copy>(&self, cmd: vk::CommandBuffer, value: &T) {
        let bytes = unsafe {
            std::slice::from_raw_parts(value as *const T as *const u8, std::mem::size_of::<T>())
        };
        unsafe {
            self.handles.gpu.device.cmd_push_constants(
                cmd,
                self.handles.layout,
                vk::ShaderStageFlags::ALL,
                0,
                bytes,
            )
        };
    }
}

/// Lets `#[derive(Hash)]` types hash into a `dyn Hasher`.
struct HashAdapter<'a>(&'a mut dyn Hasher);

impl Hasher for HashAdapter<'_> {
    fn finish(&self) -> u64 {
        self.0.finish()
    }
    fn write(&mut self, bytes: &[u8]) {
        self.0.write(bytes)
    }
}

impl GraphicsDesc<'_> {
    /// Hashes every field but the shader paths (their SPIR-V is hashed instead).
    fn hash(&self, h: &mut dyn Hasher) {
        let mut h = HashAdapter(h);
        self.bindings.hash(&mut h);
        self.push_size.hash(&mut h);
        for b in self.vertex_bindings {
            (b.binding, b.stride, b.input_rate).hash(&mut h);
        }
        for a in self.vertex_attributes {
            (a.location, a.binding, a.format, a.offset).hash(&mut h);
        }
        (
            self.topology,
            self.color_format,
            self.depth_format,
            self.samples,
        )
            .hash(&mut h);
        (
            self.blend,
            self.depth_write,
            self.cull_back,
            self.alpha_to_coverage,
        )
            .hash(&mut h);
        (self.specialization, self.color_count).hash(&mut h);
    }
}
