//! 2D images (render targets, textures) with views, freed on drop.

use super::Gpu;
use crate::error::{Result, VkContext};
use ash::vk;
use gpu_allocator::vulkan::Allocation;
use gpu_allocator::MemoryLocation;

/// What an image is for.
#[derive(Debug, Clone, Copy)]
pub struct ImageDesc {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Array layers.
    pub layers: u32,
    /// Mip levels.
    pub mips: u32,
    /// Texel format.
    pub format: vk::Format,
    /// Usage flags.
    pub usage: vk::ImageUsageFlags,
    /// MSAA sample count.
    pub samples: vk::SampleCountFlags,
}

/// An image, its memory and a view of all its layers.
pub struct Image {
    gpu: Gpu,
    /// The Vulkan handle.
    pub raw: vk::Image,
    /// A view of every layer and mip (2D, or 2D array for layered or storage images).
    pub view: vk::ImageView,
    /// A view of mip 0 only, all layers: what storage-image descriptors need.
    pub base_view: vk::ImageView,
    /// How it was made.
    pub desc: ImageDesc,
    allocation: Option<Allocation>,
}

/// The aspect that matters for a format.
pub fn aspect_of(format: vk::Format) -> vk::ImageAspectFlags {
    match format {
        vk::Format::D32_SFLOAT | vk::Format::D16_UNORM => vk::ImageAspectFlags::DEPTH,
        vk::Format::D24_UNORM_S8_UINT | vk::Format::D32_SFLOAT_S8_UINT => {
            vk::ImageAspectFlags::DEPTH | vk::ImageAspectFlags::STENCIL
        }
        _ => vk::ImageAspectFlags::COLOR,
    }
}

impl Image {
    /// Creates a device-local image.
    pub fn new(gpu: &Gpu, name: &str, desc: ImageDesc) -> Result<Image> {
        let device = &gpu.device;
        let info = vk::ImageCreateInfo::default()
            .image_type(vk::ImageType::TYPE_2D)
            .format(desc.format)
            .extent(vk::Extent3D {
                width: desc.width,
                height: desc.height,
                depth: 1,
            })
            .mip_levels(desc.mips)
            .array_layers(desc.layers)
            .samples(desc.samples)
            .tiling(vk::ImageTiling::OPTIMAL)
            .usage(desc.usage)
            .initial_layout(vk::ImageLayout::UNDEFINED);
        let raw = unsafe { device.create_image(&info, None) }.vk("creating an image")?;
        let requirements = unsafe { device.get_image_memory_requirements(raw) };
        let allocation = gpu
            .allocate(name, requirements, MemoryLocation::GpuOnly, false)
            .inspect_err(|_| unsafe { device.destroy_image(raw, None) })?;
        unsafe { device.bind_image_memory(raw, allocation.memory(), allocation.offset()) }
            .vk("binding image memory")?;
        let view_type = if desc.layers > 1 || desc.usage.contains(vk::ImageUsageFlags::STORAGE) {
            vk::ImageViewType::TYPE_2D_ARRAY
        } else {
            vk::ImageViewType::TYPE_2D
        };
        let view = unsafe {
            device.create_image_view(
                &vk::ImageViewCreateInfo::default()
                    .image(raw)
                    .view_type(view_type)
                    .format(desc.format)
                    .subresource_range(Self::range_of(&desc)),
                None,
            )
        }
        .vk("creating an image view")?;
        let base_view = if desc.mips > 1 {
            let range = vk::ImageSubresourceRange {
                level_count: 1,
                ..Self::range_of(&desc)
            };
            let info = vk::ImageViewCreateInfo::default()
                .image(raw)
                .view_type(view_type)
                .format(desc.format)
                .subresource_range(range);
            unsafe { device.create_image_view(&info, None) }.vk("creating an image view")?
        } else {
            view
        };
        gpu.name(raw, name);
        gpu.name(view, name);
        Ok(Image {
            gpu: gpu.clone(),
            raw,
            view,
            base_view,
            desc,
            allocation: Some(allocation),
        })
    }

    fn range_of(desc: &ImageDesc) -> vk::ImageSubresourceRange {
        vk::ImageSubresourceRange {
            aspect_mask: aspect_of(desc.format),
            base_mip_level: 0,
            level_count: desc.mips,
            base_array_layer: 0,
            layer_count: desc.layers,
        }
    }

    /// The whole image as a subresource range.
    pub fn range(&self) -> vk::ImageSubresourceRange {
        Self::range_of(&self.desc)
    }

    /// The image's extent.
    pub fn extent(&self) -> vk::Extent2D {
        vk::Extent2D {
            width: self.desc.width,
            height: self.desc.height,
        }
    }
}

impl Drop for Image {
    fn drop(&mut self) {
        unsafe {
            if self.base_view != self.view {
                self.gpu.device.destroy_image_view(self.base_view, None);
            }
            self.gpu.device.destroy_image_view(self.view, None);
            self.gpu.device.destroy_image(self.raw, None);
        }
        if let (Some(a), Some(alloc)) = (self.allocation.take(), self.gpu.allocator().as_mut()) {
            let _ = alloc.free(a);
        }
    }
}

/// A sampler; freed on drop.
pub struct Sampler {
    gpu: Gpu,
    /// The Vulkan handle.
    pub raw: vk::Sampler,
}

impl Sampler {
    /// Nearest texel, clamped: for depth maps compared by hand.
    pub fn nearest(gpu: &Gpu, name: &str) -> Result<Sampler> {
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(vk::Filter::NEAREST)
            .min_filter(vk::Filter::NEAREST)
            .mipmap_mode(vk::SamplerMipmapMode::NEAREST)
            .address_mode_u(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .address_mode_v(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .address_mode_w(vk::SamplerAddressMode::CLAMP_TO_EDGE);
        let raw = unsafe { gpu.device.create_sampler(&info, None) }.vk("creating a sampler")?;
        gpu.name(raw, name);
        Ok(Sampler {
            gpu: gpu.clone(),
            raw,
        })
    }

    /// Trilinear filtering; `repeat` wraps (tiling textures), otherwise clamps.
    pub fn new(gpu: &Gpu, name: &str, repeat: bool) -> Result<Sampler> {
        let mode = if repeat {
            vk::SamplerAddressMode::REPEAT
        } else {
            vk::SamplerAddressMode::CLAMP_TO_EDGE
        };
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(vk::Filter::LINEAR)
            .min_filter(vk::Filter::LINEAR)
            .mipmap_mode(vk::SamplerMipmapMode::LINEAR)
            .address_mode_u(mode)
            .address_mode_v(mode)
            .address_mode_w(vk::SamplerAddressMode::CLAMP_TO_EDGE)
            .max_lod(vk::LOD_CLAMP_NONE);
        let raw = unsafe { gpu.device.create_sampler(&info, None) }.vk("creating a sampler")?;
        gpu.name(raw, name);
        Ok(Sampler {
            gpu: gpu.clone(),
            raw,
        })
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        unsafe { self.gpu.device.destroy_sampler(self.raw, None) };
    }
}
