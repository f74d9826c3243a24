//! Pass: braid ribbons splatted into the light's opacity slices by compute
//! (`glsl/braid_splat/`), in place of rasterizing them, in shadow mode `osm`.
//!
//! Where a light's maps draw a braided layer's wisps as ribbons facing the light (a couple
//! of map cells across, [`RIBBON_CELLS`](crate::render::braid_extrude::RIBBON_CELLS)), box
//! braids hand the rasterizer about 270,000 small triangles, and llvmpipe sets each up on
//! one thread: 80–90 ms of light maps at 640×360 whatever the shaders do. The splat covers
//! the same triangles' texels on every core instead, adding each texel's opacity into the
//! first slice it reaches in fixed point; a full-screen pass in the slices' own pass then
//! sums the slices in front and adds them to the maps, where the other forms of hair add
//! theirs.

use super::readers;
use crate::error::Result;
use crate::gpu::{Access, Binding, Blend, Bound, Buffer, BufferView, Gpu, GraphicsDesc};
use crate::gpu::{MemoryLocation, Pipeline, TexelBuffer};
use crate::render::braid_extrude::{BraidBuffers, Ribbons};
use crate::render::detail::Detail;
use crate::shared::*;
use ash::vk;

/// The largest light maps splatted into (texels a side): the splat's slices take 64 bytes
/// a texel, 64 MiB at 1024²; finer maps rasterize their ribbons.
pub const SPLAT_MAX_RESOLUTION: u32 = 1024;

/// The splat's pipelines: the compute splat and the full-screen pass that adds its slices
/// to the light's maps.
pub struct BraidSplatPass {
    splat: Pipeline,
    resolve: Pipeline,
}

/// A light map's slices as the splat accumulates them: per target of a pass, per texel,
/// four slices of fixed-point opacity (SPLAT_SCALE), only the first slice each texel of
/// hair reaches.
pub struct SplatTarget {
    opacity: Buffer,
    texels: BufferView,
    resolution: u32,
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
    /// The pipelines.
    pub pass: &'a BraidSplatPass,
    /// The command buffer.
    pub cmd: vk::CommandBuffer,
    /// The light pass's uniforms (its view, slice count and first slice).
    pub frame: &'a TexelBuffer,
    /// The slices splatted into.
    pub target: &'a SplatTarget,
    /// What a cell of the maps (two texels) spans, m.
    pub texel_m: f32,
}

#[derive(Clone, Copy)]
#[repr(C)]
struct SplatParams {
    run_count: u32,
    resolution: u32,
}

#[derive(Clone, Copy)]
#[repr(C)]
struct ResolveParams {
    resolution: u32,
}

/// Map texels a ribbon segment may stand for at most, for the splat to pay: its fill and
/// its resolve cost every texel of the map (about 6 ms at 512² on lavapipe), and it saves
/// about 0.5 µs a segment against rasterizing (0.7 µs a segment rasterized, 0.17
/// splatted; thirty-first session). At 512², 10,000 segments: cornrows' 6,400 rasterize
/// 2 ms faster, twists' 29,000 splat 10 ms faster.
pub const TEXELS_PER_SEGMENT: f32 = 26.0;

/// Whether `braids`' wisps go into light maps of cells `texel_m` wide
/// ([`light_cell_m`](super::uniforms::light_cell_m)) by the splat: where the maps draw them as ribbons, enough of
/// them for the map's size ([`TEXELS_PER_SEGMENT`]), and their vertices can be read as
/// texels.
pub fn splats(braids: &BraidBuffers, texel_m: f32) -> bool {
    let texels = super::uniforms::light_map_texels(texel_m);
    let enough = |r: &Ribbons| (r.count / 6) as f32 * TEXELS_PER_SEGMENT >= texels;
    source(braids, texel_m).is_some_and(|(r, _)| enough(r))
}

/// What the splat reads of `braids` in maps of cells `texel_m` wide: the ribbons the light
/// draws and the vertices they index, as texels; `None` where the light draws no ribbons
/// or the vertices cannot be read as texels.
fn source(braids: &BraidBuffers, texel_m: f32) -> Option<(&Ribbons, &BufferView)> {
    let picked = braids.pick(Detail::FULL, texel_m, false);
    Some((
        picked.ribbons(texel_m)?,
        picked.mesh.vertex_texels.as_ref()?,
    ))
}

impl BraidSplatPass {
    /// Builds both pipelines.
    pub fn new(gpu: &Gpu) -> Result<BraidSplatPass> {
        let bindings = [
            Binding::texels(BIND_SPLAT_VERTICES),
            Binding::storage(BIND_SPLAT_SEGMENTS),
            Binding::storage(BIND_SPLAT_RUNS),
            Binding::storage(BIND_SPLAT_OPACITY),
            Binding::texels(BIND_FRAME_TEXELS),
        ];
        let splat = Pipeline::compute::<SplatParams>(
            gpu,
            "braid splat",
            "braid_splat/splat.comp",
            &bindings,
        )?;
        let resolve_bindings = [Binding::texels(BIND_SPLAT_TEXELS)];
        // One triangle over the whole map (the blended-quad floor's vertex shader).
        let desc = GraphicsDesc {
            color_count: OSM_TARGETS_PER_PASS,
            blend: Blend::Additive,
            depth_write: false,
            ..GraphicsDesc::new(
                "common/fullscreen.vert",
                "braid_splat/resolve.frag",
                super::osm_pass::OSM_FORMAT,
                vk::SampleCountFlags::TYPE_1,
            )
        }
        .bindings(&resolve_bindings)
        .push::<ResolveParams>();
        let resolve = Pipeline::graphics(gpu, "braid splat resolve", &desc)?;
        Ok(BraidSplatPass { splat, resolve })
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

    /// Records the splat of `braids`' ribbons into `s`' slices, where it has them
    /// ([`splats`]).
    pub fn record(&self, s: &Splat, braids: &BraidBuffers) {
        let Some((ribbons, vertices)) = source(braids, s.texel_m) else {
            return;
        };
        log::trace!(
            "braids for the light: {} ribbon segments splatted in {} runs",
            ribbons.count / 6,
            ribbons.run_count
        );
        let bound = [
            Bound::Texels(BIND_SPLAT_VERTICES, vertices.raw),
            Bound::Buffer(BIND_SPLAT_SEGMENTS, ribbons.indices.descriptor()),
            Bound::Buffer(BIND_SPLAT_RUNS, ribbons.runs.descriptor()),
            Bound::Buffer(BIND_SPLAT_OPACITY, s.target.opacity.descriptor()),
            Bound::Texels(BIND_FRAME_TEXELS, s.frame.view),
        ];
        let params = SplatParams {
            run_count: ribbons.run_count,
            resolution: s.target.resolution,
        };
        let work = (ribbons.run_count, SPLAT_LOCAL_SIZE);
        self.splat
            .dispatch(s.gpu, s.cmd, &bound, &params, work, readers::SPLAT);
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
