//! What the raster passes draw into and bind: formats, the frame's targets, the inputs
//! every pass binds, and what its pipelines are built for. The passes import this, not
//! the frame, so nothing imports back.

use super::uniforms::{shadowed_of, FrameUniforms};
use crate::error::Result;
use crate::gpu::{
    self, Access, Binding, Buffer, Gpu, GraphicsDesc, Image, ImageDesc, Specialization, TexelBuffer,
};
use crate::render::scene::look::{IlluminationMode, Look};
use crate::render::scene::shadows::{ShadowMode, Shadows};
use crate::shared::MAX_LIGHTS;
use ash::vk;

/// Colour format of every target (linear shading, sRGB storage).
pub const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;
/// Depth format.
pub const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;
/// Largest image side accepted.
pub const MAX_SIDE: u32 = 8192;

/// What every raster pass binds: the frame's uniforms and the key light's opacity maps.
pub struct FrameInputs<'a> {
    /// Per-frame uniforms.
    pub frame: &'a TexelBuffer,
    /// The opacity shadow maps (a 1×1 blank array when the mode has none).
    pub osm: vk::DescriptorImageInfo,
    /// The light's depth map (a 1×1 blank when the mode has none).
    pub shadow_depth: vk::DescriptorImageInfo,
}

impl FrameInputs<'_> {
    /// The frame's bindings ([`FRAME_BINDINGS`]), for pipelines that need nothing else.
    pub fn bound(&self) -> [crate::gpu::Bound; 4] {
        [
            crate::gpu::Bound::Buffer(crate::shared::BIND_FRAME, self.frame.buffer.descriptor()),
            crate::gpu::Bound::Texels(crate::shared::BIND_FRAME_TEXELS, self.frame.view),
            crate::gpu::Bound::Image(crate::shared::BIND_OSM, self.osm),
            crate::gpu::Bound::Image(crate::shared::BIND_SHADOW_DEPTH, self.shadow_depth),
        ]
    }

    /// [`FrameInputs::bound`] and a pass's own (as [`with_frame_bindings`] declares them).
    pub fn bound_with<const N: usize>(
        &self,
        own: [crate::gpu::Bound; N],
    ) -> Vec<crate::gpu::Bound> {
        self.bound().into_iter().chain(own).collect()
    }
}

/// A raster pass being recorded: the context, its command buffer and what it binds.
#[derive(Clone, Copy)]
pub struct Draw<'a> {
    /// The context.
    pub gpu: &'a Gpu,
    /// The command buffer.
    pub cmd: vk::CommandBuffer,
    /// The frame's (or the light's) bindings.
    pub frame: &'a FrameInputs<'a>,
}

/// What a raster pass's pipelines are built for: the frame's targets and its shadow mode.
#[derive(Debug, Clone, Copy)]
pub struct RasterTargets {
    /// Colour target format.
    pub color: vk::Format,
    /// Depth target format.
    pub depth: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    /// What the shading code is specialized for: the shadow mode, the light counts and the
    /// illumination model.
    pub key: RasterKey,
}

/// What the raster pipelines are specialized for besides the view they draw: the shadow
/// mode (see `glsl/common/osm.glsl`), the lights that shade and those of them with hair
/// shadows (SPEC_LIGHTS and SPEC_SHADOWED_LIGHTS in `glsl/common/shared.glsl`), and the
/// illumination model (SPEC_ILLUMINATION).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RasterKey {
    /// The shadow mode.
    pub shadow: ShadowMode,
    /// How many lights shade (at most MAX_LIGHTS).
    pub lights: u32,
    /// How many of the first lights have hair shadows ([`shadowed_of`]).
    pub shadowed: u32,
    /// The illumination model.
    pub illumination: IlluminationMode,
}

impl RasterKey {
    /// The default look's with the default shadows: what a renderer builds first.
    pub fn default_look() -> RasterKey {
        RasterKey::with(&Shadows::default(), &Look::default())
    }

    /// For `look` under `shadows`.
    pub fn with(shadows: &Shadows, look: &Look) -> RasterKey {
        let lights = look.lights.len();
        RasterKey {
            shadow: shadows.mode,
            lights: lights.min(MAX_LIGHTS as usize) as u32,
            shadowed: shadowed_of(shadows, lights),
            illumination: look.mode,
        }
    }
}

impl RasterTargets {
    /// The pipelines' specialization constants: SPEC_SHADOW_MODE, SPEC_LIGHT_PASS for the
    /// camera's view (`osm_desc` and `shadow_depth_desc` set the light's), SPEC_DISCARDS set
    /// (`BraidPass` clears it for wisps without loose ends), the light counts and the
    /// illumination model.
    pub fn specialization(&self) -> Specialization {
        [
            self.key.shadow.shader_value(),
            crate::shared::LIGHT_PASS_NONE,
            1,
            self.key.lights,
            self.key.shadowed,
            self.key.illumination.shader_value(),
        ]
    }

    /// A camera-view pipeline drawing into these targets: opaque, depth-writing,
    /// specialized for the shadow mode and binding [`FRAME_BINDINGS`], until the pass says
    /// otherwise.
    pub fn desc<'a>(&self, vertex: &'a str, fragment: &'a str) -> GraphicsDesc<'a> {
        GraphicsDesc::new(vertex, fragment, self.color, self.samples)
            .depth(self.depth)
            .specialized(self.specialization())
            .bindings(&FRAME_BINDINGS)
    }
}

/// What every raster pipeline binds ([`FrameInputs::bound`]).
pub const FRAME_BINDINGS: [Binding; 4] = [
    Binding::storage(crate::shared::BIND_FRAME),
    Binding::texels(crate::shared::BIND_FRAME_TEXELS),
    Binding::sampler(crate::shared::BIND_OSM),
    Binding::sampler(crate::shared::BIND_SHADOW_DEPTH),
];

/// [`FRAME_BINDINGS`] and a pass's own.
pub fn with_frame_bindings<const N: usize>(own: [Binding; N]) -> Vec<Binding> {
    FRAME_BINDINGS.into_iter().chain(own).collect()
}

impl RasterTargets {}

/// The render targets of one frame size and its uniform buffer, kept across frames.
pub(super) struct FrameTargets {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) color: Image,
    pub(super) depth: Image,
    pub(super) resolved: Image,
    pub(super) frame: TexelBuffer,
}

impl FrameTargets {
    pub(super) fn new(
        gpu: &Gpu,
        w: u32,
        h: u32,
        samples: vk::SampleCountFlags,
    ) -> Result<FrameTargets> {
        let attach = |usage| ImageDesc {
            width: w,
            height: h,
            layers: 1,
            mips: 1,
            format: COLOR_FORMAT,
            usage,
            samples,
        };
        let color_usage = if samples == vk::SampleCountFlags::TYPE_1 {
            vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC
        } else {
            vk::ImageUsageFlags::COLOR_ATTACHMENT
        };
        Ok(FrameTargets {
            width: w,
            height: h,
            color: Image::new(gpu, "msaa colour", attach(color_usage))?,
            depth: Image::new(
                gpu,
                "depth",
                ImageDesc {
                    format: DEPTH_FORMAT,
                    ..attach(vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT)
                },
            )?,
            resolved: Image::new(
                gpu,
                "resolved colour",
                ImageDesc {
                    samples: vk::SampleCountFlags::TYPE_1,
                    ..attach(
                        vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC,
                    )
                },
            )?,
            frame: TexelBuffer::host(
                gpu,
                "frame uniforms",
                FrameUniforms::TEXELS,
                vk::BufferUsageFlags::STORAGE_BUFFER,
            )?,
        })
    }
}

impl FrameTargets {
    /// Whether the colour target is multisampled and resolved into `resolved`.
    fn resolves(&self) -> bool {
        self.color.desc.samples != vk::SampleCountFlags::TYPE_1
    }

    /// Moves every target from whatever it held into its attachment layout, for a frame
    /// that clears them.
    pub(super) fn to_attachments(&self, gpu: &Gpu, cmd: vk::CommandBuffer) {
        for (img, state) in [
            (&self.color, gpu::COLOR_TARGET),
            (&self.depth, gpu::DEPTH_TARGET),
            (&self.resolved, gpu::COLOR_TARGET),
        ] {
            gpu::image_barrier(gpu, cmd, img, gpu::UNUSED, state);
        }
    }

    /// Begins rendering into the colour and depth targets: cleared to `background` (and
    /// far) with `CLEAR`, kept with `LOAD`; `resolve` also resolves the colour into
    /// `resolved` where it is multisampled.
    pub(super) fn begin(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        load: vk::AttachmentLoadOp,
        resolve: bool,
        background: glam::Vec3,
    ) {
        let bg = background;
        let attachment = |image: &Image, layout, clear| {
            vk::RenderingAttachmentInfo::default()
                .image_view(image.view)
                .image_layout(layout)
                .load_op(load)
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(clear)
        };
        let mut c = attachment(
            &self.color,
            ATTACHMENT,
            vk::ClearValue {
                color: vk::ClearColorValue {
                    float32: [bg.x, bg.y, bg.z, 1.0],
                },
            },
        );
        if resolve && self.resolves() {
            c = c
                .resolve_mode(vk::ResolveModeFlags::AVERAGE)
                .resolve_image_view(self.resolved.view)
                .resolve_image_layout(ATTACHMENT);
        }
        let d = attachment(
            &self.depth,
            vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
            vk::ClearValue {
                depth_stencil: vk::ClearDepthStencilValue {
                    depth: 1.0,
                    stencil: 0,
                },
            },
        );
        let cs = [c];
        let extent = vk::Extent2D {
            width: self.width,
            height: self.height,
        };
        let info = vk::RenderingInfo::default()
            .render_area(extent.into())
            .layer_count(1)
            .color_attachments(&cs)
            .depth_attachment(&d);
        gpu::begin_rendering(gpu, cmd, &info);
    }

    /// Copies the final colour into a host buffer.
    pub(super) fn read_back(&self, gpu: &Gpu, cmd: vk::CommandBuffer) -> Result<Buffer> {
        let src = if self.resolves() {
            &self.resolved
        } else {
            &self.color
        };
        gpu::image_barrier(
            gpu,
            cmd,
            src,
            gpu::COLOR_TARGET,
            (Access::TRANSFER_READ, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
        );
        gpu::copy_image_to_buffer(gpu, cmd, src, 4)
    }
}

const ATTACHMENT: vk::ImageLayout = vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL;
