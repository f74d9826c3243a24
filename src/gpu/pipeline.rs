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

/// A pipeline, its layout and its push-descriptor set layout, whose push constants are of
/// type `P` (`()` for none): [`Pipeline::push`] takes a `P` and nothing else, so what is
/// pushed is always the size the layout declares.
pub struct Pipeline<P = ()> {
    /// The Vulkan objects, destroyed when the last pipeline sharing them goes.
    handles: Arc<Handles>,
    types: Vec<(u32, vk::DescriptorType)>,
    /// Compute or graphics.
    pub bind_point: vk::PipelineBindPoint,
    push: std::marker::PhantomData<fn(&P)>,
}

/// The Vulkan objects of a pipeline.
pub(super) struct Handles {
    pub(super) gpu: Gpu,
    pub(super) raw: vk::Pipeline,
    pub(super) layout: vk::PipelineLayout,
    pub(super) set_layout: vk::DescriptorSetLayout,
}

impl Handles {
    /// Owns a new pipeline and its layouts, naming the pipeline `name`.
    pub(super) fn named(
        gpu: &Gpu,
        name: &str,
        raw: vk::Pipeline,
        (set_layout, layout): (vk::DescriptorSetLayout, vk::PipelineLayout),
    ) -> Handles {
        gpu.name(raw, name);
        Handles {
            gpu: gpu.clone(),
            raw,
            layout,
            set_layout,
        }
    }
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
pub(super) fn shared<P>(
    key: u64,
    bindings: &[Binding],
    bind_point: vk::PipelineBindPoint,
    build: impl FnOnce() -> Result<Handles>,
) -> Result<Pipeline<P>> {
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
        push: std::marker::PhantomData,
    })
}

/// A hash of everything a pipeline is built from.
pub(super) fn key(
    gpu: &Gpu,
    name: &str,
    words: &[&[u32]],
    hash_rest: impl FnOnce(&mut dyn Hasher),
) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    gpu.device.handle().as_raw().hash(&mut h);
    name.hash(&mut h);
    words.hash(&mut h);
    hash_rest(&mut h);
    h.finish()
}

/// Specialization constants, value i for `constant_id` i, laid out for Vulkan.
pub(super) struct Constants {
    entries: Vec<vk::SpecializationMapEntry>,
    data: Vec<u8>,
}

impl Constants {
    pub(super) fn new(values: &[u32]) -> Constants {
        Constants {
            entries: (0..values.len() as u32)
                .map(|i| vk::SpecializationMapEntry {
                    constant_id: i,
                    offset: 4 * i,
                    size: 4,
                })
                .collect(),
            data: values.iter().flat_map(|v| v.to_ne_bytes()).collect(),
        }
    }

    /// What a shader stage points at.
    pub(super) fn info(&self) -> vk::SpecializationInfo<'_> {
        vk::SpecializationInfo::default()
            .map_entries(&self.entries)
            .data(&self.data)
    }
}

pub(super) fn module(gpu: &Gpu, path: &str, words: &[u32]) -> Result<vk::ShaderModule> {
    let m = unsafe {
        gpu.device
            .create_shader_module(&vk::ShaderModuleCreateInfo::default().code(words), None)
    }
    .vk("creating a shader module")?;
    gpu.name(m, path);
    Ok(m)
}

pub(super) fn layouts(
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
    /// A compute pipeline from `glsl/<shader>` with push constants of type `P` (`()` for
    /// none).
    pub fn compute<P: bytemuck::Pod>(
        gpu: &Gpu,
        name: &str,
        shader: &str,
        bindings: &[Binding],
    ) -> Result<Pipeline<P>> {
        Self::compute_specialized::<P>(gpu, name, shader, bindings, &[])
    }

    /// The same with specialization constants: value i for `constant_id` i.
    pub fn compute_specialized<P: bytemuck::Pod>(
        gpu: &Gpu,
        name: &str,
        shader: &str,
        bindings: &[Binding],
        specialization: &[u32],
    ) -> Result<Pipeline<P>> {
        let push_size = std::mem::size_of::<P>() as u32;
        let words = shaders::spirv(shader)?;
        let key = key(gpu, name, &[&words], |h| {
            bindings.hash(&mut HashAdapter(h));
            h.write_u32(push_size);
            specialization.hash(&mut HashAdapter(h));
        });
        shared(key, bindings, vk::PipelineBindPoint::COMPUTE, || {
            let (set_layout, layout) = layouts(gpu, name, bindings, push_size)?;
            let raw = Self::build_compute(gpu, shader, &words, layout, specialization);
            let raw = raw.inspect_err(|_| unsafe {
                gpu.device.destroy_pipeline_layout(layout, None);
                gpu.device.destroy_descriptor_set_layout(set_layout, None);
            })?;
            Ok(Handles::named(gpu, name, raw, (set_layout, layout)))
        })
    }

    fn build_compute(
        gpu: &Gpu,
        shader: &str,
        words: &[u32],
        layout: vk::PipelineLayout,
        specialization: &[u32],
    ) -> Result<vk::Pipeline> {
        let m = module(gpu, shader, words)?;
        let constants = Constants::new(specialization);
        let spec = constants.info();
        let stage = vk::PipelineShaderStageCreateInfo::default()
            .stage(vk::ShaderStageFlags::COMPUTE)
            .module(m)
            .name(c"main")
            .specialization_info(&spec);
        let info = [vk::ComputePipelineCreateInfo::default()
            .stage(stage)
            .layout(layout)];
        let raw = unsafe {
            gpu.device
                .create_compute_pipelines(vk::PipelineCache::null(), &info, None)
        };
        unsafe { gpu.device.destroy_shader_module(m, None) };
        Ok(raw.map_err(|(_, e)| e).vk("creating a compute pipeline")?[0])
    }
}

impl<P: bytemuck::Pod> Pipeline<P> {
    /// Records one dispatch of this compute pipeline over `invocations` (in workgroups of
    /// `local_size` along x) with `bound` and `push`, and the barrier that hands what it
    /// wrote to `readers`.
    pub fn dispatch(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        bound: &[Bound],
        push: &P,
        (invocations, local_size): (u32, u32),
        readers: super::Access,
    ) {
        self.bind(cmd, bound);
        self.push(cmd, push);
        let groups = invocations.div_ceil(local_size);
        unsafe { gpu.device.cmd_dispatch(cmd, groups, 1, 1) };
        super::memory_barrier(gpu, cmd, super::Access::COMPUTE_WRITE, readers);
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

    /// Pushes constants (all stages): a `P`, the type the pipeline's layout was made for.
    ///
    /// ```compile_fail
    /// fn push(p: &afrohair::gpu::Pipeline<[f32; 4]>, cmd: ash::vk::CommandBuffer) {
    ///     p.push(cmd, &[0u32; 2]);
    /// }
    /// ```
    pub fn push(&self, cmd: vk::CommandBuffer, value: &P) {
        let bytes: &[u8] = bytemuck::bytes_of(value);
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
pub(super) struct HashAdapter<'a>(pub(super) &'a mut dyn Hasher);

impl Hasher for HashAdapter<'_> {
    fn finish(&self) -> u64 {
        self.0.finish()
    }
    fn write(&mut self, bytes: &[u8]) {
        self.0.write(bytes)
    }
}
