//! Pass: the hair shadows of the shadowed lights, each with its own maps. Opacity shadow maps (Kim & Neumann 2001): K slices
//! perpendicular to the light, packed four to an RGBA16F layer, accumulated additively in
//! one geometry pass per OSM_TARGETS_PER_PASS layers (multiple render targets, "four slices
//! per RGBA target"). The light's depth map of the hair serves the classic shadow map and
//! deep opacity maps (Yuksel & Keyser 2008), whose slices start at each texel's depth.
//! Every form of hair adds its opacity; the head and cap only receive.

use super::readers;
use crate::error::{Result, VkContext};
use crate::gpu::{self, Blend, Gpu, GraphicsDesc, Image, ImageDesc};
use crate::shared::{OSM_PER_TARGET, OSM_TARGETS_PER_PASS};
use ash::vk;

/// Texel format of the opacity slices.
pub const OSM_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;

/// A pipeline description turned into its opacity-map variant: same vertices, `fragment`
/// writing opacity, OSM_TARGETS_PER_PASS additive RGBA16F targets, no depth, no MSAA.
pub fn osm_desc<'a>(d: GraphicsDesc<'a>, fragment: &'a str) -> GraphicsDesc<'a> {
    GraphicsDesc {
        fragment,
        color_format: OSM_FORMAT,
        color_count: OSM_TARGETS_PER_PASS,
        depth_format: vk::Format::UNDEFINED,
        samples: vk::SampleCountFlags::TYPE_1,
        blend: Blend::Additive,
        depth_write: false,
        specialization: light_pass(d, crate::shared::LIGHT_PASS_SLICES),
        ..d
    }
}

/// `d`'s specialization constants with SPEC_LIGHT_PASS set to `pass`.
fn light_pass(d: GraphicsDesc, pass: u32) -> crate::gpu::Specialization {
    let mut spec = d.specialization;
    spec[crate::shared::SPEC_LIGHT_PASS as usize] = pass;
    spec
}

/// The whole of a square light map `resolution` texels a side.
fn square_area(resolution: u32) -> vk::Rect2D {
    vk::Rect2D {
        offset: vk::Offset2D::default(),
        extent: vk::Extent2D {
            width: resolution,
            height: resolution,
        },
    }
}

/// Texel format of the light's depth map.
pub const SHADOW_DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;

/// A pipeline description turned into its depth-map variant: same vertices, `fragment`
/// discarding what is too faint to block the light, depth only, no MSAA.
pub fn shadow_depth_desc<'a>(d: GraphicsDesc<'a>, fragment: &'a str) -> GraphicsDesc<'a> {
    GraphicsDesc {
        fragment,
        color_format: vk::Format::UNDEFINED,
        color_count: 0,
        depth_format: SHADOW_DEPTH_FORMAT,
        samples: vk::SampleCountFlags::TYPE_1,
        blend: Blend::Opaque,
        depth_write: true,
        specialization: light_pass(d, crate::shared::LIGHT_PASS_DEPTH),
        ..d
    }
}

/// A hair pass's pipelines for the light's two maps: its camera pipeline turned into the
/// opacity-slice and the depth variants, both with the fragment shader `fragment`.
pub struct LightPipelines<P = ()> {
    slices: gpu::Pipeline<P>,
    depth: gpu::Pipeline<P>,
}

impl<P: bytemuck::Pod> LightPipelines<P> {
    /// The variants of `camera`, named after `name`.
    pub fn new(
        gpu: &Gpu,
        name: &str,
        camera: GraphicsDesc,
        fragment: &str,
    ) -> Result<LightPipelines<P>> {
        Ok(LightPipelines {
            slices: gpu::Pipeline::graphics(
                gpu,
                &format!("{name} opacity"),
                &osm_desc(camera, fragment),
            )?,
            depth: gpu::Pipeline::graphics(
                gpu,
                &format!("{name} shadow depth"),
                &shadow_depth_desc(camera, fragment),
            )?,
        })
    }

    /// The pipeline that draws into `target`.
    pub fn get(&self, target: LightTarget) -> &gpu::Pipeline<P> {
        match target {
            LightTarget::Slices => &self.slices,
            LightTarget::Depth => &self.depth,
        }
    }
}

/// Which of the light's maps a hair pass draws into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightTarget {
    /// The opacity slices (additive).
    Slices,
    /// The depth map (nearest hair).
    Depth,
}

/// The lights' depth maps of the hair, one layer per light.
pub struct ShadowDepth {
    gpu: Gpu,
    /// The maps, one array layer per light.
    pub image: Image,
    /// All layers as a 2D array, for sampling.
    array_view: vk::ImageView,
    /// One view per layer, for rendering.
    layer_views: Vec<vk::ImageView>,
    /// Texels per side.
    pub resolution: u32,
}

/// A view of `count` layers of `image` from `base`, as `ty`.
fn layer_view(
    gpu: &Gpu,
    image: &Image,
    format: vk::Format,
    (base, count): (u32, u32),
    ty: vk::ImageViewType,
) -> Result<vk::ImageView> {
    let range = vk::ImageSubresourceRange {
        base_array_layer: base,
        layer_count: count,
        ..image.range()
    };
    let info = vk::ImageViewCreateInfo::default()
        .image(image.raw)
        .view_type(ty)
        .format(format)
        .subresource_range(range);
    unsafe { gpu.device.create_image_view(&info, None) }.vk("creating a light map view")
}

/// Views of `image` as a whole 2D array and layer by layer.
fn array_views(
    gpu: &Gpu,
    image: &Image,
    format: vk::Format,
    layers: u32,
) -> Result<(vk::ImageView, Vec<vk::ImageView>)> {
    let all = layer_view(
        gpu,
        image,
        format,
        (0, layers),
        vk::ImageViewType::TYPE_2D_ARRAY,
    )?;
    let each = (0..layers)
        .map(|l| layer_view(gpu, image, format, (l, 1), vk::ImageViewType::TYPE_2D))
        .collect::<Result<_>>()?;
    Ok((all, each))
}

impl ShadowDepth {
    /// `lights` maps of `resolution`².
    pub fn new(gpu: &Gpu, resolution: u32, lights: u32) -> Result<ShadowDepth> {
        let image = Image::new(
            gpu,
            "light depth maps",
            ImageDesc {
                width: resolution,
                height: resolution,
                layers: lights,
                mips: 1,
                format: SHADOW_DEPTH_FORMAT,
                usage: vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT | vk::ImageUsageFlags::SAMPLED,
                samples: vk::SampleCountFlags::TYPE_1,
            },
        )?;
        let (array_view, layer_views) = array_views(gpu, &image, SHADOW_DEPTH_FORMAT, lights)?;
        Ok(ShadowDepth {
            gpu: gpu.clone(),
            image,
            array_view,
            layer_views,
            resolution,
        })
    }

    /// Number of lights (layers).
    pub fn lights(&self) -> u32 {
        self.layer_views.len() as u32
    }

    /// For sampling, once recorded.
    pub fn descriptor(&self, sampler: vk::Sampler) -> vk::DescriptorImageInfo {
        vk::DescriptorImageInfo {
            sampler,
            image_view: self.array_view,
            image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
        }
    }

    /// Clears every light's map to the far plane, records `draw(light)` into each (the hair
    /// with the depth pipelines), and leaves the maps ready for their readers ([`readers::LIGHT_MAPS`]).
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, mut draw: impl FnMut(u32)) {
        gpu::image_barrier(gpu, cmd, &self.image, gpu::UNUSED, gpu::DEPTH_TARGET);
        for (light, &view) in self.layer_views.iter().enumerate() {
            let depth = vk::RenderingAttachmentInfo::default()
                .image_view(view)
                .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(vk::ClearValue {
                    depth_stencil: vk::ClearDepthStencilValue {
                        depth: 1.0,
                        stencil: 0,
                    },
                });
            let info = vk::RenderingInfo::default()
                .render_area(square_area(self.resolution))
                .layer_count(1)
                .depth_attachment(&depth);
            gpu::begin_rendering(gpu, cmd, &info);
            draw(light as u32);
            unsafe { gpu.device.cmd_end_rendering(cmd) };
        }
        gpu::image_barrier(
            gpu,
            cmd,
            &self.image,
            gpu::DEPTH_TARGET,
            readers::LIGHT_MAPS_SAMPLED,
        );
    }
}

impl Drop for ShadowDepth {
    fn drop(&mut self) {
        for &v in self.layer_views.iter().chain([&self.array_view]) {
            unsafe { self.gpu.device.destroy_image_view(v, None) };
        }
    }
}

/// The slices of every shadowed light, and a view of each layer for rendering into.
pub struct OsmTargets {
    gpu: Gpu,
    /// All layers.
    pub image: Image,
    /// All layers as a 2D array, for sampling.
    array_view: vk::ImageView,
    layer_views: Vec<vk::ImageView>,
    /// Each light's layers as a 2D array, for layered rendering.
    light_views: Vec<vk::ImageView>,
    /// Slices K per light.
    pub slices: u32,
    /// Texels per side.
    pub resolution: u32,
    /// Lights with maps.
    pub lights: u32,
}

impl OsmTargets {
    /// Maps for `slices` slices at `resolution`² for each of `lights` lights, rounded up to
    /// whole accumulation passes; light i's layers follow light i − 1's.
    pub fn new(gpu: &Gpu, slices: u32, resolution: u32, lights: u32) -> Result<OsmTargets> {
        let per_pass = OSM_PER_TARGET * OSM_TARGETS_PER_PASS;
        let layers = slices.div_ceil(per_pass) * OSM_TARGETS_PER_PASS * lights;
        let image = Image::new(
            gpu,
            "opacity shadow maps",
            ImageDesc {
                width: resolution,
                height: resolution,
                layers,
                mips: 1,
                format: OSM_FORMAT,
                usage: vk::ImageUsageFlags::COLOR_ATTACHMENT
                    | vk::ImageUsageFlags::SAMPLED
                    | vk::ImageUsageFlags::TRANSFER_SRC,
                samples: vk::SampleCountFlags::TYPE_1,
            },
        )?;
        let (array_view, layer_views) = array_views(gpu, &image, OSM_FORMAT, layers)?;
        let per_light = layers / lights;
        let light_views = (0..lights)
            .map(|l| {
                let layers = (l * per_light, per_light);
                layer_view(
                    gpu,
                    &image,
                    OSM_FORMAT,
                    layers,
                    vk::ImageViewType::TYPE_2D_ARRAY,
                )
            })
            .collect::<Result<_>>()?;
        Ok(OsmTargets {
            gpu: gpu.clone(),
            image,
            array_view,
            layer_views,
            light_views,
            slices,
            resolution,
            lights,
        })
    }

    /// Array layers of one light's slices.
    pub fn layers_per_light(&self) -> u32 {
        self.layer_views.len() as u32 / self.lights
    }

    /// Accumulation passes needed, all lights together (light i's are passes
    /// i·P .. (i+1)·P for P passes per light).
    pub fn passes(&self) -> u32 {
        self.layer_views.len() as u32 / OSM_TARGETS_PER_PASS
    }

    /// For sampling, once recorded.
    pub fn descriptor(&self, sampler: vk::Sampler) -> vk::DescriptorImageInfo {
        vk::DescriptorImageInfo {
            sampler,
            image_view: self.array_view,
            image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
        }
    }

    /// Clears and records accumulation pass `pass` around `draw`, which draws every form
    /// of hair with the opacity pipelines.
    pub fn record_pass(&self, gpu: &Gpu, cmd: vk::CommandBuffer, pass: u32, draw: impl FnOnce()) {
        let n = OSM_TARGETS_PER_PASS as usize;
        let views = &self.layer_views[pass as usize * n..(pass as usize + 1) * n];
        let atts: Vec<_> = views
            .iter()
            .map(|&v| {
                vk::RenderingAttachmentInfo::default()
                    .image_view(v)
                    .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                    .load_op(vk::AttachmentLoadOp::CLEAR)
                    .store_op(vk::AttachmentStoreOp::STORE)
                    .clear_value(vk::ClearValue {
                        color: vk::ClearColorValue { float32: [0.0; 4] },
                    })
            })
            .collect();
        let info = vk::RenderingInfo::default()
            .render_area(square_area(self.resolution))
            .layer_count(1)
            .color_attachments(&atts);
        gpu::begin_rendering(gpu, cmd, &info);
        draw();
        unsafe { gpu.device.cmd_end_rendering(cmd) };
    }

    /// Clears light `light`'s layers and records `draw` into all of them at once as one
    /// layered attachment: the draw's instance i writes layer i through gl_Layer.
    pub fn record_layered(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        light: u32,
        draw: impl FnOnce(),
    ) {
        let att = [vk::RenderingAttachmentInfo::default()
            .image_view(self.light_views[light as usize])
            .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::STORE)
            .clear_value(vk::ClearValue {
                color: vk::ClearColorValue { float32: [0.0; 4] },
            })];
        let info = vk::RenderingInfo::default()
            .render_area(square_area(self.resolution))
            .layer_count(self.layers_per_light())
            .color_attachments(&att);
        gpu::begin_rendering(gpu, cmd, &info);
        draw();
        unsafe { gpu.device.cmd_end_rendering(cmd) };
    }

    /// Layout transitions before accumulation and before sampling.
    pub fn to_attachment(&self, gpu: &Gpu, cmd: vk::CommandBuffer) {
        gpu::image_barrier(gpu, cmd, &self.image, gpu::UNUSED, gpu::COLOR_TARGET);
    }

    /// After accumulation: ready for their readers ([`readers::LIGHT_MAPS`]).
    pub fn to_sampled(&self, gpu: &Gpu, cmd: vk::CommandBuffer) {
        gpu::image_barrier(
            gpu,
            cmd,
            &self.image,
            gpu::COLOR_TARGET,
            readers::LIGHT_MAPS_SAMPLED,
        );
    }
}

impl Drop for OsmTargets {
    fn drop(&mut self) {
        let views = self.layer_views.iter().chain(&self.light_views);
        for &v in views.chain([&self.array_view]) {
            unsafe { self.gpu.device.destroy_image_view(v, None) };
        }
    }
}
