//! Buffers with named allocations that free themselves on drop.

use super::Gpu;
use crate::error::{Error, Result, VkContext};
use ash::vk;
use gpu_allocator::vulkan::Allocation;
use gpu_allocator::MemoryLocation;

/// A buffer and its memory.
pub struct Buffer {
    gpu: Gpu,
    /// The Vulkan handle.
    pub raw: vk::Buffer,
    /// Size in bytes.
    pub size: u64,
    allocation: Option<Allocation>,
}

impl Buffer {
    /// Creates a buffer of `size` bytes (at least 16) in `location`. A storage buffer is
    /// bound whole, so one larger than the device binds (`maxStorageBufferRange`) is an
    /// input error naming it and the limit, never a binding the shaders read past.
    pub fn new(
        gpu: &Gpu,
        name: &str,
        size: u64,
        usage: vk::BufferUsageFlags,
        location: MemoryLocation,
    ) -> Result<Buffer> {
        let size = size.max(16);
        let limit = gpu.limits.max_storage_buffer_range as u64;
        if usage.contains(vk::BufferUsageFlags::STORAGE_BUFFER) && size > limit {
            return Err(Error::Input(format!(
                "{name}: {} MB, but {} binds at most {} MB of a storage buffer \
                 (maxStorageBufferRange); draw fewer strands (a larger `every`, a lower \
                 density or strand count) or fewer braids",
                size.div_ceil(1 << 20),
                gpu.info.name,
                limit >> 20
            )));
        }
        let device = &gpu.device;
        let raw = unsafe {
            device.create_buffer(
                &vk::BufferCreateInfo::default().size(size).usage(usage),
                None,
            )
        }
        .vk("creating a buffer")?;
        let requirements = unsafe { device.get_buffer_memory_requirements(raw) };
        let allocation = gpu
            .allocate(name, requirements, location, true)
            .inspect_err(|_| unsafe { device.destroy_buffer(raw, None) })?;
        unsafe { device.bind_buffer_memory(raw, allocation.memory(), allocation.offset()) }
            .vk("binding buffer memory")?;
        gpu.name(raw, name);
        Ok(Buffer {
            gpu: gpu.clone(),
            raw,
            size,
            allocation: Some(allocation),
        })
    }

    /// A host-visible buffer filled with `data`, usable on the GPU directly.
    pub fn with_data<T: bytemuck::Pod>(
        gpu: &Gpu,
        name: &str,
        data: &[T],
        usage: vk::BufferUsageFlags,
    ) -> Result<Buffer> {
        let bytes = std::mem::size_of_val(data) as u64;
        let mut b = Buffer::new(gpu, name, bytes, usage, MemoryLocation::CpuToGpu)?;
        b.write(data);
        Ok(b)
    }

    /// Copies `data` into a host-visible buffer. Only plain bytes go in or out
    /// (`bytemuck::Pod`): a type with padding, a pointer or a `bool` does not compile.
    ///
    /// ```compile_fail
    /// fn upload(b: &mut afrohair::gpu::Buffer) {
    ///     #[derive(Clone, Copy)]
    ///     #[repr(C)]
    ///     struct Padded {
    ///         a: u8,
    ///         b: u32,
    ///     }
    ///     b.write(&[Padded { a: 1, b: 2 }]);
    /// }
    /// ```
    pub fn write<T: bytemuck::Pod>(&mut self, data: &[T]) {
        let bytes: &[u8] = bytemuck::cast_slice(data);
        let slice = self
            .allocation
            .as_mut()
            .and_then(|a| a.mapped_slice_mut())
            .expect("write() needs a host-visible buffer");
        slice[..bytes.len()].copy_from_slice(bytes);
    }

    /// Reads a host-visible buffer back as `T`s (readback of GPU results).
    pub fn read<T: bytemuck::Pod>(&self) -> Vec<T> {
        let slice = self
            .allocation
            .as_ref()
            .and_then(|a| a.mapped_slice())
            .expect("read() needs a host-visible buffer");
        let n = self.size as usize / std::mem::size_of::<T>();
        let mut out = vec![T::zeroed(); n];
        let bytes: &mut [u8] = bytemuck::cast_slice_mut(&mut out);
        bytes.copy_from_slice(&slice[..bytes.len()]);
        out
    }

    /// A descriptor for the whole buffer.
    pub fn descriptor(&self) -> vk::DescriptorBufferInfo {
        vk::DescriptorBufferInfo {
            buffer: self.raw,
            offset: 0,
            range: vk::WHOLE_SIZE,
        }
    }
}

/// A buffer read in shaders as a `samplerBuffer` of RGBA32F texels. llvmpipe gathers such
/// texel fetches across lanes in one go, where it reads a storage buffer lane by lane.
pub struct TexelBuffer {
    /// The buffer.
    pub buffer: Buffer,
    /// Its RGBA32F view.
    pub view: vk::BufferView,
}

impl TexelBuffer {
    /// A host-visible texel buffer holding `data`, whose type must be a whole number of
    /// RGBA32F texels (16 bytes each). More texels than the device can address is an input
    /// error, not a validation error.
    pub fn with_data<T: bytemuck::Pod>(gpu: &Gpu, name: &str, data: &[T]) -> Result<TexelBuffer> {
        assert!(
            std::mem::size_of::<T>().is_multiple_of(16),
            "{name}: not whole RGBA32F texels"
        );
        let texels = std::mem::size_of_val(data) / 16;
        let limit = gpu.limits.max_texel_buffer_elements as usize;
        if texels > limit {
            return Err(Error::Input(format!(
                "{name}: {texels} texels, but {} reads at most {limit} through one texel buffer \
                 (maxTexelBufferElements); use a smaller model",
                gpu.info.name
            )));
        }
        let buffer =
            Buffer::with_data(gpu, name, data, vk::BufferUsageFlags::UNIFORM_TEXEL_BUFFER)?;
        TexelBuffer::viewing(gpu, name, buffer)
    }

    /// A host-visible texel buffer of `texels` RGBA32F texels, also usable as `usage`,
    /// written later with [`Buffer::write`] through `buffer` (the frame's uniforms).
    pub fn host(
        gpu: &Gpu,
        name: &str,
        texels: u64,
        usage: vk::BufferUsageFlags,
    ) -> Result<TexelBuffer> {
        let usage = usage | vk::BufferUsageFlags::UNIFORM_TEXEL_BUFFER;
        let buffer = Buffer::new(gpu, name, 16 * texels, usage, MemoryLocation::CpuToGpu)?;
        TexelBuffer::viewing(gpu, name, buffer)
    }

    /// `buffer` with an RGBA32F view over all of it.
    fn viewing(gpu: &Gpu, name: &str, buffer: Buffer) -> Result<TexelBuffer> {
        let view = create_view(gpu, name, &buffer, vk::Format::R32G32B32A32_SFLOAT)?;
        Ok(TexelBuffer { buffer, view })
    }
}

impl Drop for TexelBuffer {
    fn drop(&mut self) {
        unsafe { self.buffer.gpu.device.destroy_buffer_view(self.view, None) };
    }
}

/// A view of the whole of `buffer` as texels of `format`.
fn create_view(
    gpu: &Gpu,
    name: &str,
    buffer: &Buffer,
    format: vk::Format,
) -> Result<vk::BufferView> {
    let info = vk::BufferViewCreateInfo::default()
        .buffer(buffer.raw)
        .format(format)
        .offset(0)
        .range(vk::WHOLE_SIZE);
    let view =
        unsafe { gpu.device.create_buffer_view(&info, None) }.vk("creating a texel buffer view")?;
    gpu.name(view, name);
    Ok(view)
}

/// A texel view of a buffer owned elsewhere (which must outlive it): a buffer written as
/// storage or vertices and read as texels too.
pub struct BufferView {
    gpu: Gpu,
    /// The Vulkan handle.
    pub raw: vk::BufferView,
}

impl BufferView {
    /// `buffer` (made with `UNIFORM_TEXEL_BUFFER` usage) as texels of `format` (16 bytes
    /// each), or `None` where it holds more than the device can address through one view.
    pub fn of(
        gpu: &Gpu,
        name: &str,
        buffer: &Buffer,
        format: vk::Format,
    ) -> Result<Option<BufferView>> {
        if buffer.size / 16 > gpu.limits.max_texel_buffer_elements as u64 {
            return Ok(None);
        }
        let raw = create_view(gpu, name, buffer, format)?;
        Ok(Some(BufferView {
            gpu: gpu.clone(),
            raw,
        }))
    }
}

impl Drop for BufferView {
    fn drop(&mut self) {
        unsafe { self.gpu.device.destroy_buffer_view(self.raw, None) };
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        unsafe { self.gpu.device.destroy_buffer(self.raw, None) };
        if let (Some(a), Some(alloc)) = (self.allocation.take(), self.gpu.allocator().as_mut()) {
            let _ = alloc.free(a);
        }
    }
}

/// A triangle mesh in two host-written buffers, vertices and 32-bit indices, drawn whole.
pub struct IndexedMesh {
    vertices: Buffer,
    indices: Buffer,
    /// Indices drawn.
    pub index_count: u32,
}

impl IndexedMesh {
    /// Uploads `vertices` and `indices`, named `name` for debuggers.
    pub fn new<V: bytemuck::Pod>(
        gpu: &Gpu,
        name: &str,
        vertices: &[V],
        indices: &[u32],
    ) -> Result<IndexedMesh> {
        Ok(IndexedMesh {
            vertices: Buffer::with_data(
                gpu,
                &format!("{name} vertices"),
                vertices,
                vk::BufferUsageFlags::VERTEX_BUFFER,
            )?,
            indices: Buffer::with_data(
                gpu,
                &format!("{name} indices"),
                indices,
                vk::BufferUsageFlags::INDEX_BUFFER,
            )?,
            index_count: indices.len() as u32,
        })
    }

    /// Its vertex buffer.
    pub fn vertices(&self) -> &Buffer {
        &self.vertices
    }

    /// Its index buffer.
    pub fn indices(&self) -> &Buffer {
        &self.indices
    }

    /// Its index buffer, to be rewritten in place (as many indices or fewer).
    pub fn indices_mut(&mut self) -> &mut Buffer {
        &mut self.indices
    }

    /// Binds it as vertex stream 0 and draws every triangle once.
    pub fn draw(&self, gpu: &Gpu, cmd: vk::CommandBuffer) {
        let d = &gpu.device;
        unsafe {
            d.cmd_bind_vertex_buffers(cmd, 0, &[self.vertices.raw], &[0]);
            d.cmd_bind_index_buffer(cmd, self.indices.raw, 0, vk::IndexType::UINT32);
            d.cmd_draw_indexed(cmd, self.index_count, 1, 0, 0, 0);
        }
    }
}
