//! Command recording helpers: synchronization2 barriers, one-shot submission, readback.

use super::{Buffer, Gpu, Image};
use crate::error::{Result, VkContext};
use ash::vk;
use gpu_allocator::MemoryLocation;
use vk::{AccessFlags2 as A, PipelineStageFlags2 as S};

/// One side of a barrier: the stages and accesses before or after it.
#[derive(Debug, Clone, Copy)]
pub struct Access {
    /// Pipeline stages.
    pub stage: vk::PipelineStageFlags2,
    /// Memory accesses.
    pub access: vk::AccessFlags2,
}

impl Access {
    /// `access` by `stage`.
    pub const fn new(stage: vk::PipelineStageFlags2, access: vk::AccessFlags2) -> Access {
        Access { stage, access }
    }
    /// Nothing happened before (first use).
    pub const NONE: Access = Access::new(S::TOP_OF_PIPE, A::NONE);
    /// Compute shader writes to storage.
    pub const COMPUTE_WRITE: Access = Access::new(S::COMPUTE_SHADER, A::SHADER_STORAGE_WRITE);
    /// Compute shader reads from storage.
    pub const COMPUTE_READ: Access = Access::new(S::COMPUTE_SHADER, A::SHADER_STORAGE_READ);
    /// Colour attachment writes (and blending reads).
    pub const COLOR_ATTACHMENT: Access = Access {
        stage: S::COLOR_ATTACHMENT_OUTPUT,
        access: A::from_raw(A::COLOR_ATTACHMENT_WRITE.as_raw() | A::COLOR_ATTACHMENT_READ.as_raw()),
    };
    /// Depth attachment tests and writes.
    pub const DEPTH_ATTACHMENT: Access = Access {
        stage: S::from_raw(S::EARLY_FRAGMENT_TESTS.as_raw() | S::LATE_FRAGMENT_TESTS.as_raw()),
        access: A::from_raw(
            A::DEPTH_STENCIL_ATTACHMENT_WRITE.as_raw() | A::DEPTH_STENCIL_ATTACHMENT_READ.as_raw(),
        ),
    };
    /// Transfer reads.
    pub const TRANSFER_READ: Access = Access::new(S::COPY, A::TRANSFER_READ);
    /// Transfer writes.
    pub const TRANSFER_WRITE: Access = Access::new(S::COPY, A::TRANSFER_WRITE);
    /// Host reads after the GPU is done.
    pub const HOST_READ: Access = Access::new(S::HOST, A::HOST_READ);
}

/// A global memory barrier (buffers and everything else).
pub fn memory_barrier(gpu: &Gpu, cmd: vk::CommandBuffer, src: Access, dst: Access) {
    let b = [vk::MemoryBarrier2::default()
        .src_stage_mask(src.stage)
        .src_access_mask(src.access)
        .dst_stage_mask(dst.stage)
        .dst_access_mask(dst.access)];
    unsafe {
        gpu.device
            .cmd_pipeline_barrier2(cmd, &vk::DependencyInfo::default().memory_barriers(&b))
    };
}

/// An image's state, as a barrier hands it over: how it was (or will be) accessed, in
/// which layout.
pub type ImageState = (Access, vk::ImageLayout);

/// Before first use: nothing to wait for, contents undefined.
pub const UNUSED: ImageState = (Access::NONE, vk::ImageLayout::UNDEFINED);
/// A colour attachment being drawn into.
pub const COLOR_TARGET: ImageState = (
    Access::COLOR_ATTACHMENT,
    vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
);
/// A depth attachment being drawn into.
pub const DEPTH_TARGET: ImageState = (
    Access::DEPTH_ATTACHMENT,
    vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
);

/// An image layout transition with its memory dependency.
pub fn image_barrier(
    gpu: &Gpu,
    cmd: vk::CommandBuffer,
    image: &Image,
    src: ImageState,
    dst: ImageState,
) {
    range_barrier(gpu, cmd, image.raw, image.range(), src, dst);
}

/// [`image_barrier`] over `range` of `image` alone.
fn range_barrier(
    gpu: &Gpu,
    cmd: vk::CommandBuffer,
    image: vk::Image,
    range: vk::ImageSubresourceRange,
    (src, old): ImageState,
    (dst, new): ImageState,
) {
    let b = [vk::ImageMemoryBarrier2::default()
        .src_stage_mask(src.stage)
        .src_access_mask(src.access)
        .dst_stage_mask(dst.stage)
        .dst_access_mask(dst.access)
        .old_layout(old)
        .new_layout(new)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(image)
        .subresource_range(range)];
    let info = vk::DependencyInfo::default().image_memory_barriers(&b);
    unsafe { gpu.device.cmd_pipeline_barrier2(cmd, &info) };
}

/// For tests of device loss: `AFROHAIR_INJECT_DEVICE_LOST=N` makes the N-th submission
/// of this process report `VK_ERROR_DEVICE_LOST` once its work is done, as a driver
/// reset would (the work itself runs normally, so what is dropped afterwards is sound).
fn injected_device_loss() -> std::result::Result<(), vk::Result> {
    use std::sync::atomic::{AtomicU64, Ordering};
    use std::sync::OnceLock;
    static AT: OnceLock<Option<u64>> = OnceLock::new();
    static SUBMITTED: AtomicU64 = AtomicU64::new(0);
    let at = *AT.get_or_init(|| {
        std::env::var("AFROHAIR_INJECT_DEVICE_LOST")
            .ok()
            .and_then(|v| v.trim().parse().ok())
    });
    let n = SUBMITTED.fetch_add(1, Ordering::Relaxed) + 1;
    match at {
        Some(at) if at == n => Err(vk::Result::ERROR_DEVICE_LOST),
        _ => Ok(()),
    }
}

/// Records with `record`, submits, and waits for the GPU to finish. The command pool is
/// held from the buffer's allocation to its release: Vulkan lets one thread at a time touch
/// a pool or the buffers recorded from it, so two threads submitting at once take turns
/// (`record` must not submit itself).
pub fn submit_once<T>(gpu: &Gpu, record: impl FnOnce(vk::CommandBuffer) -> Result<T>) -> Result<T> {
    let device = &gpu.device;
    let pool = gpu.pool();
    let cmd = {
        let info = vk::CommandBufferAllocateInfo::default()
            .command_pool(*pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(1);
        unsafe { device.allocate_command_buffers(&info) }.vk("allocating a command buffer")?[0]
    };
    let free = || unsafe { device.free_command_buffers(*pool, &[cmd]) };
    let result = (|| {
        unsafe {
            device.begin_command_buffer(
                cmd,
                &vk::CommandBufferBeginInfo::default()
                    .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT),
            )
        }
        .vk("beginning a command buffer")?;
        let value = record(cmd)?;
        unsafe { device.end_command_buffer(cmd) }.vk("ending a command buffer")?;
        let fence = unsafe { device.create_fence(&vk::FenceCreateInfo::default(), None) }
            .vk("creating a fence")?;
        let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
        let submit = [vk::SubmitInfo2::default().command_buffer_infos(&cmds)];
        let submitted = {
            let queue = gpu.queue();
            unsafe { device.queue_submit2(*queue, &submit, fence) }.vk("submitting")
        };
        let waited = submitted.and_then(|_| {
            unsafe { device.wait_for_fences(&[fence], true, u64::MAX) }
                .and_then(|_| injected_device_loss())
                .vk("running submitted work")
        });
        unsafe { device.destroy_fence(fence, None) };
        waited.map(|_| value)
    })();
    free();
    result
}

/// Copies mip 0 of every layer of a colour image (in `TRANSFER_SRC_OPTIMAL`) into a new
/// host-visible buffer, layer after layer.
pub fn copy_image_to_buffer(
    gpu: &Gpu,
    cmd: vk::CommandBuffer,
    image: &Image,
    texel_bytes: u64,
) -> Result<Buffer> {
    let (w, h, layers) = (image.desc.width, image.desc.height, image.desc.layers);
    let buffer = Buffer::new(
        gpu,
        "readback",
        w as u64 * h as u64 * layers as u64 * texel_bytes,
        vk::BufferUsageFlags::TRANSFER_DST,
        MemoryLocation::GpuToCpu,
    )?;
    let region = [vk::BufferImageCopy::default()
        .image_subresource(vk::ImageSubresourceLayers {
            aspect_mask: vk::ImageAspectFlags::COLOR,
            mip_level: 0,
            base_array_layer: 0,
            layer_count: layers,
        })
        .image_extent(vk::Extent3D {
            width: w,
            height: h,
            depth: 1,
        })];
    let src = vk::ImageLayout::TRANSFER_SRC_OPTIMAL;
    unsafe { (gpu.device).cmd_copy_image_to_buffer(cmd, image.raw, src, buffer.raw, &region) };
    memory_barrier(gpu, cmd, Access::TRANSFER_WRITE, Access::HOST_READ);
    Ok(buffer)
}

/// Copies a device buffer into a new host-visible buffer.
pub fn copy_buffer_to_host(gpu: &Gpu, cmd: vk::CommandBuffer, src: &Buffer) -> Result<Buffer> {
    let dst = Buffer::new(
        gpu,
        "readback",
        src.size,
        vk::BufferUsageFlags::TRANSFER_DST,
        MemoryLocation::GpuToCpu,
    )?;
    let region = [vk::BufferCopy {
        src_offset: 0,
        dst_offset: 0,
        size: src.size,
    }];
    unsafe { gpu.device.cmd_copy_buffer(cmd, src.raw, dst.raw, &region) };
    memory_barrier(gpu, cmd, Access::TRANSFER_WRITE, Access::HOST_READ);
    Ok(dst)
}

/// Fills mips 1.. of `image` by repeated linear blits from mip 0, which must be in
/// `GENERAL` after `src`; leaves every mip in `SHADER_READ_ONLY_OPTIMAL` for `dst`.
// Long: one loop of barrier and blit per mip level over the same image and regions.
pub fn generate_mips(gpu: &Gpu, cmd: vk::CommandBuffer, image: &Image, src: Access, dst: Access) {
    let d = &image.desc;
    let level = |mip: u32| vk::ImageSubresourceRange {
        aspect_mask: vk::ImageAspectFlags::COLOR,
        base_mip_level: mip,
        level_count: 1,
        base_array_layer: 0,
        layer_count: d.layers,
    };
    let barrier = |mip: u32, src: ImageState, dst: ImageState| {
        range_barrier(gpu, cmd, image.raw, level(mip), src, dst)
    };
    let blit = Access {
        stage: S::BLIT,
        access: A::TRANSFER_READ,
    };
    let blit_write = Access {
        stage: S::BLIT,
        access: A::TRANSFER_WRITE,
    };
    barrier(
        0,
        (src, vk::ImageLayout::GENERAL),
        (blit, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
    );
    let size = |mip: u32| vk::Offset3D {
        x: (d.width >> mip).max(1) as i32,
        y: (d.height >> mip).max(1) as i32,
        z: 1,
    };
    for mip in 1..d.mips {
        barrier(
            mip,
            UNUSED,
            (blit_write, vk::ImageLayout::TRANSFER_DST_OPTIMAL),
        );
        let layers = |m: u32| vk::ImageSubresourceLayers {
            aspect_mask: vk::ImageAspectFlags::COLOR,
            mip_level: m,
            base_array_layer: 0,
            layer_count: d.layers,
        };
        let region = [vk::ImageBlit::default()
            .src_subresource(layers(mip - 1))
            .src_offsets([vk::Offset3D::default(), size(mip - 1)])
            .dst_subresource(layers(mip))
            .dst_offsets([vk::Offset3D::default(), size(mip)])];
        unsafe {
            gpu.device.cmd_blit_image(
                cmd,
                image.raw,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                image.raw,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &region,
                vk::Filter::LINEAR,
            )
        };
        barrier(
            mip,
            (blit_write, vk::ImageLayout::TRANSFER_DST_OPTIMAL),
            (blit, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
        );
    }
    let all = vk::ImageSubresourceRange {
        level_count: d.mips,
        ..level(0)
    };
    let b = [vk::ImageMemoryBarrier2::default()
        .src_stage_mask(blit.stage)
        .src_access_mask(blit.access)
        .dst_stage_mask(dst.stage)
        .dst_access_mask(dst.access)
        .old_layout(vk::ImageLayout::TRANSFER_SRC_OPTIMAL)
        .new_layout(vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL)
        .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
        .image(image.raw)
        .subresource_range(all)];
    unsafe {
        gpu.device.cmd_pipeline_barrier2(
            cmd,
            &vk::DependencyInfo::default().image_memory_barriers(&b),
        )
    };
}

/// Begins dynamic rendering and sets the viewport and scissor to the whole render area
/// (every pipeline here keeps both dynamic).
pub fn begin_rendering(gpu: &Gpu, cmd: vk::CommandBuffer, info: &vk::RenderingInfo) {
    let area = info.render_area;
    let vp = vk::Viewport {
        x: area.offset.x as f32,
        y: area.offset.y as f32,
        width: area.extent.width as f32,
        height: area.extent.height as f32,
        min_depth: 0.0,
        max_depth: 1.0,
    };
    unsafe {
        gpu.device.cmd_begin_rendering(cmd, info);
        gpu.device.cmd_set_viewport(cmd, 0, &[vp]);
        gpu.device.cmd_set_scissor(cmd, 0, &[area]);
    }
}
