//! The window's swapchain: each finished frame (read back from the renderer) is copied into
//! the next swapchain image and presented; a smaller frame (the viewer's adaptive quality)
//! is uploaded to an image of its size and blitted up to the window, filtered. One frame in
//! flight; a lost or resized surface rebuilds the swapchain.

use crate::error::{Error, Result, VkContext};
use crate::gpu::{Buffer, Gpu, Image, ImageDesc, MemoryLocation};
use ash::{khr, vk};
use raw_window_handle::{HasDisplayHandle, HasWindowHandle};

/// Swapchain formats taken, best first; all are byte copies of the renderer's sRGB output.
const FORMATS: [vk::Format; 4] = [
    vk::Format::B8G8R8A8_SRGB,
    vk::Format::B8G8R8A8_UNORM,
    vk::Format::R8G8B8A8_SRGB,
    vk::Format::R8G8B8A8_UNORM,
];

/// What presenting a frame found out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presented {
    /// Shown.
    Shown,
    /// The surface changed (resize, lost surface): the swapchain was rebuilt, show again.
    Rebuilt,
}

/// A window surface and its swapchain.
pub struct Presenter {
    gpu: Gpu,
    surface_fn: khr::surface::Instance,
    swapchain_fn: khr::swapchain::Device,
    surface: vk::SurfaceKHR,
    swapchain: vk::SwapchainKHR,
    images: Vec<vk::Image>,
    format: vk::Format,
    extent: vk::Extent2D,
    vsync: bool,
    pool: vk::CommandPool,
    cmd: vk::CommandBuffer,
    fence: vk::Fence,
    acquired: vk::Semaphore,
    rendered: Vec<vk::Semaphore>,
    staging: Option<Buffer>,
    /// A frame smaller than the window, before its blit (the frame's size).
    small: Option<Image>,
    /// Whether the device blits, filtered, from `small` to the swapchain's format.
    blits: bool,
}

/// The transfer stages that write the swapchain image: copies and blits.
const TRANSFER: vk::PipelineStageFlags2 = vk::PipelineStageFlags2::ALL_TRANSFER;

impl Presenter {
    /// A surface for `window`, and a swapchain of `size` pixels (the window's).
    // Long: the surface, swapchain, semaphores and command buffer, created in the order
    // they depend on each other.
    pub fn new(
        gpu: &Gpu,
        window: &winit::window::Window,
        size: (u32, u32),
        vsync: bool,
    ) -> Result<Presenter> {
        if !gpu.swapchain {
            return Err(Error::NoDevice(format!(
                "{} has no VK_KHR_swapchain, so it cannot show a window; use `afrohair render`",
                gpu.info.name
            )));
        }
        let display = window
            .display_handle()
            .map_err(|e| Error::NoDevice(format!("no display handle: {e}")))?;
        let handle = window
            .window_handle()
            .map_err(|e| Error::NoDevice(format!("no window handle: {e}")))?;
        use raw_window_handle::RawDisplayHandle as D;
        let system = match display.as_raw() {
            D::Wayland(_) => "Wayland",
            D::Xlib(_) | D::Xcb(_) => "X11",
            _ => "another window system",
        };
        log::info!("a {}x{} window on {system}", size.0, size.1);
        let surface = unsafe {
            ash_window::create_surface(
                &gpu.entry,
                &gpu.instance,
                display.as_raw(),
                handle.as_raw(),
                None,
            )
        }
        .vk("creating the window surface")?;
        let surface_fn = khr::surface::Instance::new(&gpu.entry, &gpu.instance);
        let supported = unsafe {
            surface_fn.get_physical_device_surface_support(gpu.physical, gpu.queue_family, surface)
        }
        .unwrap_or(false);
        if !supported {
            unsafe { surface_fn.destroy_surface(surface, None) };
            return Err(Error::NoDevice(format!(
                "{} cannot present to this window's surface",
                gpu.info.name
            )));
        }
        let d = &gpu.device;
        let pool = unsafe {
            d.create_command_pool(
                &vk::CommandPoolCreateInfo::default()
                    .queue_family_index(gpu.queue_family)
                    .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER),
                None,
            )
        }
        .vk("creating the viewer's command pool")?;
        let cmd = unsafe {
            d.allocate_command_buffers(
                &vk::CommandBufferAllocateInfo::default()
                    .command_pool(pool)
                    .command_buffer_count(1),
            )
        }
        .vk("allocating the viewer's command buffer")?[0];
        let fence = unsafe {
            d.create_fence(
                &vk::FenceCreateInfo::default().flags(vk::FenceCreateFlags::SIGNALED),
                None,
            )
        }
        .vk("creating the viewer's fence")?;
        let acquired = unsafe { d.create_semaphore(&vk::SemaphoreCreateInfo::default(), None) }
            .vk("creating a semaphore")?;
        let mut p = Presenter {
            gpu: gpu.clone(),
            swapchain_fn: khr::swapchain::Device::new(&gpu.instance, &gpu.device),
            surface_fn,
            surface,
            swapchain: vk::SwapchainKHR::null(),
            images: Vec::new(),
            format: vk::Format::UNDEFINED,
            extent: vk::Extent2D::default(),
            vsync,
            pool,
            cmd,
            fence,
            acquired,
            rendered: Vec::new(),
            staging: None,
            small: None,
            blits: false,
        };
        p.rebuild(size)?;
        Ok(p)
    }

    /// The swapchain's size: what frames must be rendered at.
    pub fn extent(&self) -> (u32, u32) {
        (self.extent.width, self.extent.height)
    }

    /// Vsync (FIFO presentation) on or off; rebuilds the swapchain.
    pub fn set_vsync(&mut self, vsync: bool) -> Result<()> {
        self.vsync = vsync;
        self.rebuild(self.extent())
    }

    /// Whether vsync is on.
    pub fn vsync(&self) -> bool {
        self.vsync
    }

    /// (Re)creates the swapchain for a window of `size` pixels.
    pub fn rebuild(&mut self, size: (u32, u32)) -> Result<()> {
        let gpu = self.gpu.clone();
        gpu.wait_idle()?;
        let sf = &self.surface_fn;
        let caps =
            unsafe { sf.get_physical_device_surface_capabilities(gpu.physical, self.surface) }
                .vk("reading the surface's capabilities")?;
        let formats = unsafe { sf.get_physical_device_surface_formats(gpu.physical, self.surface) }
            .vk("listing surface formats")?;
        let format = FORMATS
            .iter()
            .find_map(|f| formats.iter().find(|s| s.format == *f))
            .copied()
            .ok_or_else(|| {
                Error::NoDevice("the window surface offers no 8-bit RGBA/BGRA format".into())
            })?;
        let mode = self.present_mode()?;
        let extent = extent_of(&caps, size);
        let mut count = caps.min_image_count + 1;
        if caps.max_image_count > 0 {
            count = count.min(caps.max_image_count);
        }
        let old = self.swapchain;
        let info = vk::SwapchainCreateInfoKHR::default()
            .surface(self.surface)
            .min_image_count(count)
            .image_format(format.format)
            .image_color_space(format.color_space)
            .image_extent(extent)
            .image_array_layers(1)
            .image_usage(vk::ImageUsageFlags::TRANSFER_DST)
            .image_sharing_mode(vk::SharingMode::EXCLUSIVE)
            .pre_transform(caps.current_transform)
            .composite_alpha(vk::CompositeAlphaFlagsKHR::OPAQUE)
            .present_mode(mode)
            .clipped(true)
            .old_swapchain(old);
        self.swapchain = unsafe { self.swapchain_fn.create_swapchain(&info, None) }
            .vk("creating the swapchain")?;
        unsafe {
            if old != vk::SwapchainKHR::null() {
                self.swapchain_fn.destroy_swapchain(old, None);
            }
            for s in self.rendered.drain(..) {
                gpu.device.destroy_semaphore(s, None);
            }
        }
        self.images = unsafe { self.swapchain_fn.get_swapchain_images(self.swapchain) }
            .vk("listing swapchain images")?;
        for _ in &self.images {
            self.rendered.push(
                unsafe {
                    gpu.device
                        .create_semaphore(&vk::SemaphoreCreateInfo::default(), None)
                }
                .vk("creating a semaphore")?,
            );
        }
        self.format = format.format;
        self.extent = extent;
        let features = |f| unsafe {
            gpu.instance
                .get_physical_device_format_properties(gpu.physical, f)
                .optimal_tiling_features
        };
        let src = vk::FormatFeatureFlags::BLIT_SRC
            | vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR
            | vk::FormatFeatureFlags::TRANSFER_DST;
        self.blits = features(self.small_format()).contains(src)
            && features(self.format).contains(vk::FormatFeatureFlags::BLIT_DST);
        Ok(())
    }

    /// FIFO with vsync; without, mailbox or immediate where the surface has them.
    fn present_mode(&self) -> Result<vk::PresentModeKHR> {
        let modes = unsafe {
            self.surface_fn
                .get_physical_device_surface_present_modes(self.gpu.physical, self.surface)
        }
        .vk("listing present modes")?;
        if self.vsync {
            return Ok(vk::PresentModeKHR::FIFO);
        }
        Ok([vk::PresentModeKHR::MAILBOX, vk::PresentModeKHR::IMMEDIATE]
            .into_iter()
            .find(|m| modes.contains(m))
            .unwrap_or(vk::PresentModeKHR::FIFO))
    }

    /// The format of a small frame: RGBA8 in the swapchain's encoding, so that the blit
    /// swizzles to its channel order and filters the bytes as they are.
    fn small_format(&self) -> vk::Format {
        match self.format {
            vk::Format::B8G8R8A8_SRGB | vk::Format::R8G8B8A8_SRGB => vk::Format::R8G8B8A8_SRGB,
            _ => vk::Format::R8G8B8A8_UNORM,
        }
    }

    /// Copies `frame` (RGBA8, sRGB-encoded, the swapchain's size or smaller) into the next
    /// image, scaled up to fill it, and presents it.
    pub fn present(&mut self, frame: &image::RgbaImage) -> Result<Presented> {
        let (w, h) = self.extent();
        if frame.width() > w || frame.height() > h || frame.width() == 0 || frame.height() == 0 {
            self.rebuild((w, h))?;
            return Ok(Presented::Rebuilt);
        }
        let scaled;
        let mut frame = frame;
        let small = (frame.width(), frame.height()) != (w, h);
        if small && !self.blits {
            // No filtered blit on this device: scale on the CPU.
            scaled = image::imageops::resize(frame, w, h, image::imageops::FilterType::Triangle);
            frame = &scaled;
        }
        let gpu = self.gpu.clone();
        let d = &gpu.device;
        unsafe {
            d.wait_for_fences(&[self.fence], true, u64::MAX)
                .vk("waiting for the last frame")?;
        }
        let Some(index) = self.acquire()? else {
            self.rebuild((w, h))?;
            return Ok(Presented::Rebuilt);
        };
        self.upload(frame)?;
        self.record_copy(index, (frame.width(), frame.height()))?;
        self.submit_and_present(index, (w, h))
    }

    /// The next swapchain image, or `None` where the swapchain is out of date.
    fn acquire(&mut self) -> Result<Option<u32>> {
        match unsafe {
            self.swapchain_fn.acquire_next_image(
                self.swapchain,
                u64::MAX,
                self.acquired,
                vk::Fence::null(),
            )
        } {
            Ok((i, _)) => Ok(Some(i)),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(None),
            Err(vk::Result::ERROR_SURFACE_LOST_KHR) => {
                Err(Error::NoDevice("the window's surface was lost".into()))
            }
            Err(e) => Err(Error::Vulkan {
                context: "acquiring a swapchain image",
                result: e,
            }),
        }
    }

    /// Writes `frame` into the staging buffer, in the swapchain's channel order.
    fn upload(&mut self, frame: &image::RgbaImage) -> Result<()> {
        let (w, h) = (frame.width(), frame.height());
        let gpu = self.gpu.clone();
        let bytes = (w * h * 4) as u64;
        if self.staging.as_ref().is_none_or(|s| s.size < bytes) {
            self.staging = None;
            self.staging = Some(Buffer::new(
                &gpu,
                "swapchain staging",
                bytes,
                vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::CpuToGpu,
            )?);
        }
        let blit = (w, h) != self.extent();
        if blit
            && self
                .small
                .as_ref()
                .is_none_or(|i| (i.desc.width, i.desc.height) != (w, h))
        {
            self.small = None;
            let desc = ImageDesc {
                width: w,
                height: h,
                layers: 1,
                mips: 1,
                format: self.small_format(),
                // Sampled only because every image gets a view; it is never bound.
                usage: vk::ImageUsageFlags::TRANSFER_DST
                    | vk::ImageUsageFlags::TRANSFER_SRC
                    | vk::ImageUsageFlags::SAMPLED,
                samples: vk::SampleCountFlags::TYPE_1,
            };
            self.small = Some(Image::new(&gpu, "small frame", desc)?);
        }
        let staging = self.staging.as_mut().expect("a staging buffer");
        // The blit swizzles; a copy needs the swapchain's channel order.
        let bgra = !blit
            && matches!(
                self.format,
                vk::Format::B8G8R8A8_SRGB | vk::Format::B8G8R8A8_UNORM
            );
        if bgra {
            let swapped: Vec<u8> = frame
                .as_raw()
                .chunks_exact(4)
                .flat_map(|p| [p[2], p[1], p[0], 255])
                .collect();
            staging.write(&swapped);
        } else {
            staging.write(frame.as_raw());
        }
        Ok(())
    }

    /// Records the staging buffer's copy (a frame of `w`×`h`) into swapchain image
    /// `index`, left ready to present. A frame smaller than the window goes into the small
    /// image first, and from there is blitted up to the window, filtered.
    fn record_copy(&self, index: u32, (w, h): (u32, u32)) -> Result<()> {
        let d = &self.gpu.device;
        let staging = self.staging.as_ref().expect("a staging buffer");
        let window = self.images[index as usize];
        let small = ((w, h) != self.extent()).then(|| self.small.as_ref().expect("a small image"));
        let cmd = self.cmd;
        let deps = |barriers: &[vk::ImageMemoryBarrier2]| unsafe {
            d.cmd_pipeline_barrier2(
                cmd,
                &vk::DependencyInfo::default().image_memory_barriers(barriers),
            )
        };
        unsafe {
            d.reset_command_buffer(cmd, vk::CommandBufferResetFlags::empty())
                .vk("resetting the viewer's command buffer")?;
            d.begin_command_buffer(
                cmd,
                &vk::CommandBufferBeginInfo::default()
                    .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT),
            )
            .vk("recording the present copy")?;
            let target = small.map_or(window, |i| i.raw);
            let mut first = vec![barrier(target, UNDEFINED, WRITTEN)];
            if small.is_some() {
                first.push(barrier(window, UNDEFINED, WRITTEN));
            }
            deps(&first);
            let region = vk::BufferImageCopy::default()
                .image_subresource(COLOR_LAYERS)
                .image_extent(vk::Extent3D {
                    width: w,
                    height: h,
                    depth: 1,
                });
            let dst = vk::ImageLayout::TRANSFER_DST_OPTIMAL;
            d.cmd_copy_buffer_to_image(cmd, staging.raw, target, dst, &[region]);
            if let Some(small) = small {
                deps(&[barrier(small.raw, WRITTEN, READ)]);
                self.record_blit(small.raw, (w, h), window);
            }
            deps(&[barrier(window, WRITTEN, PRESENT)]);
            d.end_command_buffer(cmd).vk("recording the present copy")?;
        }
        Ok(())
    }

    /// Records the filtered blit of the small image's `w`×`h` corner up to the whole of
    /// `window`.
    fn record_blit(&self, small: vk::Image, (w, h): (u32, u32), window: vk::Image) {
        let corner = |x: u32, y: u32| vk::Offset3D {
            x: x as i32,
            y: y as i32,
            z: 1,
        };
        let (ww, wh) = self.extent();
        let blit = vk::ImageBlit::default()
            .src_subresource(COLOR_LAYERS)
            .src_offsets([vk::Offset3D::default(), corner(w, h)])
            .dst_subresource(COLOR_LAYERS)
            .dst_offsets([vk::Offset3D::default(), corner(ww, wh)]);
        unsafe {
            self.gpu.device.cmd_blit_image(
                self.cmd,
                small,
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                window,
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[blit],
                vk::Filter::LINEAR,
            )
        };
    }

    /// Submits the copy and presents image `index`, rebuilding a swapchain that turned
    /// out of date or suboptimal.
    fn submit_and_present(&mut self, index: u32, (w, h): (u32, u32)) -> Result<Presented> {
        let gpu = self.gpu.clone();
        let d = &gpu.device;
        let cmd = self.cmd;
        let waits = [vk::SemaphoreSubmitInfo::default()
            .semaphore(self.acquired)
            .stage_mask(TRANSFER)];
        let signals = [vk::SemaphoreSubmitInfo::default()
            .semaphore(self.rendered[index as usize])
            .stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS)];
        let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
        let submit = [vk::SubmitInfo2::default()
            .wait_semaphore_infos(&waits)
            .command_buffer_infos(&cmds)
            .signal_semaphore_infos(&signals)];
        // Reset only now that the submit is certain: a fence reset before an upload or a
        // recording that failed would never signal, and the next frame would wait forever.
        unsafe { d.reset_fences(&[self.fence]) }.vk("resetting the viewer's fence")?;
        // The queue is held for the submit and the present both.
        let queue = gpu.queue();
        unsafe { d.queue_submit2(*queue, &submit, self.fence) }
            .vk("submitting the present copy")?;
        let swapchains = [self.swapchain];
        let indices = [index];
        let wait = [self.rendered[index as usize]];
        let info = vk::PresentInfoKHR::default()
            .wait_semaphores(&wait)
            .swapchains(&swapchains)
            .image_indices(&indices);
        let presented = unsafe { self.swapchain_fn.queue_present(*queue, &info) };
        drop(queue);
        match presented {
            Ok(false) => Ok(Presented::Shown),
            Ok(true) | Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => {
                self.rebuild((w, h))?;
                Ok(Presented::Shown)
            }
            Err(e) => Err(Error::Vulkan {
                context: "presenting",
                result: e,
            }),
        }
    }
}

impl Drop for Presenter {
    fn drop(&mut self) {
        let d = &self.gpu.device;
        let _ = self.gpu.wait_idle();
        unsafe {
            self.staging = None;
            self.small = None;
            for &s in &self.rendered {
                d.destroy_semaphore(s, None);
            }
            d.destroy_semaphore(self.acquired, None);
            d.destroy_fence(self.fence, None);
            d.destroy_command_pool(self.pool, None);
            self.swapchain_fn.destroy_swapchain(self.swapchain, None);
            self.surface_fn.destroy_surface(self.surface, None);
        }
    }
}

/// The swapchain's size for a window of `size`: the surface's own, or `size` within its
/// limits where it leaves the size to the swapchain.
fn extent_of(caps: &vk::SurfaceCapabilitiesKHR, size: (u32, u32)) -> vk::Extent2D {
    if caps.current_extent.width != u32::MAX {
        return caps.current_extent;
    }
    let (lo, hi) = (caps.min_image_extent, caps.max_image_extent);
    vk::Extent2D {
        width: size.0.clamp(lo.width, hi.width),
        height: size.1.clamp(lo.height, hi.height),
    }
}

/// A colour image's one mip and layer.
const COLOR_RANGE: vk::ImageSubresourceRange = vk::ImageSubresourceRange {
    aspect_mask: vk::ImageAspectFlags::COLOR,
    base_mip_level: 0,
    level_count: 1,
    base_array_layer: 0,
    layer_count: 1,
};

/// The same, as a copy or blit addresses it.
const COLOR_LAYERS: vk::ImageSubresourceLayers = vk::ImageSubresourceLayers {
    aspect_mask: vk::ImageAspectFlags::COLOR,
    mip_level: 0,
    base_array_layer: 0,
    layer_count: 1,
};

/// An image's state between the present copy's commands: the stage and access that last
/// touched it, and its layout.
type State = (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout);

const UNDEFINED: State = (TRANSFER, vk::AccessFlags2::NONE, vk::ImageLayout::UNDEFINED);
const WRITTEN: State = (
    TRANSFER,
    vk::AccessFlags2::TRANSFER_WRITE,
    vk::ImageLayout::TRANSFER_DST_OPTIMAL,
);
const READ: State = (
    TRANSFER,
    vk::AccessFlags2::TRANSFER_READ,
    vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
);
const PRESENT: State = (
    vk::PipelineStageFlags2::NONE,
    vk::AccessFlags2::NONE,
    vk::ImageLayout::PRESENT_SRC_KHR,
);

/// The barrier that takes `image` from `src` to `dst`.
fn barrier(image: vk::Image, src: State, dst: State) -> vk::ImageMemoryBarrier2<'static> {
    vk::ImageMemoryBarrier2::default()
        .src_stage_mask(src.0)
        .src_access_mask(src.1)
        .old_layout(src.2)
        .dst_stage_mask(dst.0)
        .dst_access_mask(dst.1)
        .new_layout(dst.2)
        .image(image)
        .subresource_range(COLOR_RANGE)
}
