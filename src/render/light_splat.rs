//! The light maps' splat target: opacity that a form adds into a light's slices by compute
//! ([`Form::splat_light`](crate::render::forms::Form::splat_light), braids' ribbons in shadow mode `osm`), in place
//! of rasterizing it, and the full-screen pass (`glsl/light_splat/`) that sums the slices
//! in front and adds them to the maps, inside the light's own pass, where the other forms
//! of hair add theirs.

use crate::error::Result;
use crate::gpu::{Access, Binding, Blend, Bound, Buffer, BufferView, Gpu, GraphicsDesc};
use crate::gpu::{MemoryLocation, Pipeline, TexelBuffer};
use crate::render::readers;
use crate::shared::*;
use ash::vk;

/// The largest light maps splatted into (texels a side): the splat's slices take 64 bytes
/// a texel, 64 MiB at 1024²; finer maps rasterize their ribbons.
pub const SPLAT_MAX_RESOLUTION: u32 = 1024;

/// A light map's slices as the splat accumulates them: per target of a pass, per texel,
/// four slices of fixed-point opacity (SPLAT_SCALE), only the first slice each texel of
/// hair reaches.
pub struct SplatTarget {
    pub(crate) opacity: Buffer,
    texels: BufferView,
    pub(crate) resolution: u32,
}

impl SplatTarget {
    /// Slices for maps of `resolution`², or `None` past [`SPLAT_MAX_RESOLUTION`] or what
    /// the device can bind.
    pub fn new(gpu: &Gpu, resolution: u32) -> Result<Option<SplatTarget>> {
        let bytes = Self::bytes(resolution);
        if resolution > SPLAT_MAX_RESOLUTION || bytes > gpu.limits.max_storage_buffer_range as u64 {
            return Ok(None);
        }
        let usage = vk::BufferUsageFlags::STORAGE_BUFFER
            | vk::BufferUsageFlags::UNIFORM_TEXEL_BUFFER
            | vk::BufferUsageFlags::TRANSFER_DST;
        let opacity = Buffer::new(
            gpu,
            "splatted slices",
            bytes,
            usage,
            MemoryLocation::GpuOnly,
        )?;
        let format = vk::Format::R32G32B32A32_UINT;
        let Some(texels) = BufferView::of(gpu, "splatted slices (texels)", &opacity, format)?
        else {
            return Ok(None);
        };
        Ok(Some(SplatTarget {
            opacity,
            texels,
            resolution,
        }))
    }

    /// Bytes of the slices of one accumulation pass at `resolution`².
    fn bytes(resolution: u32) -> u64 {
        let slices = (OSM_TARGETS_PER_PASS * OSM_PER_TARGET) as u64;
        slices * 4 * resolution as u64 * resolution as u64
    }
}

/// One light pass's splat: what a braided layer needs to record its ribbons into it.
pub struct Splat<'a> {
    /// The device.
    pub gpu: &'a Gpu,
    /// The command buffer.
    pub cmd: vk::CommandBuffer,
    /// The light pass's uniforms (its view, slice count and first slice).
    pub frame: &'a TexelBuffer,
    /// The slices splatted into.
    pub target: &'a SplatTarget,
    /// What a cell of the maps (two texels) spans, m.
    pub texel_m: f32,
}

#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
struct ResolveParams {
    resolution: u32,
}

/// The full-screen pass that adds a [`SplatTarget`]'s slices to a light pass's maps.
pub struct LightSplat {
    resolve: Pipeline<ResolveParams>,
}

impl LightSplat {
    /// Builds its pipeline.
    pub fn new(gpu: &Gpu) -> Result<LightSplat> {
        let resolve_bindings = [Binding::texels(BIND_SPLAT_TEXELS)];
        // One triangle over the whole map (the blended-quad floor's vertex shader).
        let desc = GraphicsDesc {
            color_count: OSM_TARGETS_PER_PASS,
            blend: Blend::Additive,
            depth_write: false,
            ..GraphicsDesc::new(
                "common/fullscreen.vert",
                "light_splat/resolve.frag",
                crate::render::osm_pass::OSM_FORMAT,
                vk::SampleCountFlags::TYPE_1,
            )
        }
        .bindings(&resolve_bindings);
        let resolve = Pipeline::graphics(gpu, "braid splat resolve", &desc)?;
        Ok(LightSplat { resolve })
    }

    /// Clears `target` for a light pass, once its last reader is done with it.
    pub fn clear(&self, gpu: &Gpu, cmd: vk::CommandBuffer, target: &SplatTarget) {
        // A transfer, whichever transfer stage it counts as.
        let fill = Access::new(
            vk::PipelineStageFlags2::ALL_TRANSFER,
            vk::AccessFlags2::TRANSFER_WRITE,
        );
        crate::gpu::memory_barrier(gpu, cmd, readers::SPLAT, fill);
        let raw = target.opacity.raw;
        unsafe { gpu.device.cmd_fill_buffer(cmd, raw, 0, vk::WHOLE_SIZE, 0) };
        crate::gpu::memory_barrier(gpu, cmd, fill, readers::SPLAT);
    }

    /// Adds `target`'s slices to the light pass's maps: recorded inside its rendering.
    pub fn resolve(&self, gpu: &Gpu, cmd: vk::CommandBuffer, target: &SplatTarget) {
        self.resolve
            .bind(cmd, &[Bound::Texels(BIND_SPLAT_TEXELS, target.texels.raw)]);
        self.resolve.push(
            cmd,
            &ResolveParams {
                resolution: target.resolution,
            },
        );
        unsafe { gpu.device.cmd_draw(cmd, 3, 1, 0, 0) };
    }
}
