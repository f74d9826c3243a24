//! Pass: curly-hair shell textures grown on the GPU: each strand's coil splatted into the
//! texels of every slab it crosses (`glsl/curly/shell_gen/shell_gen.comp`), then stored into the
//! maps (`glsl/curly/shell_gen/shell_store.comp`).

use crate::error::Result;
use crate::gpu::{
    self, Access, Binding, Bound, Buffer, Gpu, Image, ImageDesc, MemoryLocation, Pipeline,
};
use crate::model::curly::ShellGenParams;
use crate::shared::{
    BIND_SHELLGEN_OPACITY, BIND_SHELLGEN_TANGENT, BIND_SHELLGEN_TEXELS, SHELLGEN_LOCAL,
    SHELLGEN_STRANDS_LOCAL, SHELL_TEXELS,
};
use ash::vk;
use ash::vk::{AccessFlags2 as A, PipelineStageFlags2 as S};

/// Format of both shell maps.
pub const SHELL_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;

/// The generation pipelines.
pub struct ShellGenPass {
    splat: Pipeline<ShellGenParams>,
    store: Pipeline<ShellGenParams>,
}

/// A texel no strand crosses, as an RGBA8 word of the tangent map: the tangent straight out
/// of the scalp, (0, 0, 1) mapped to (128, 128, 255), and no opacity.
const EMPTY_TEXEL: u32 = 0x00ff_8080;

/// The splat's atomic reads and writes of the texels.
const SPLAT: Access = Access::new(
    S::COMPUTE_SHADER,
    A::from_raw(A::SHADER_STORAGE_READ.as_raw() | A::SHADER_STORAGE_WRITE.as_raw()),
);

/// The fill that empties the texels (a transfer, whichever transfer stage it counts as).
const FILL: Access = Access::new(S::ALL_TRANSFER, A::TRANSFER_WRITE);

/// Opacity and tangent maps, one array layer per shell, with mips.
pub struct ShellTextures {
    /// Opacity per shell (all channels).
    pub opacity: Image,
    /// Strand direction per shell: xyz in the tile frame (x along u, y along v, z out of
    /// the scalp) mapped to 0..1; alpha repeats the opacity.
    pub tangent: Image,
    /// The texels as they are splatted, one RGBA8 word each.
    texels: Buffer,
    /// The generation parameters.
    pub params: ShellGenParams,
}

impl ShellTextures {
    /// Allocates the maps for `params.shells` shells.
    pub fn new(gpu: &Gpu, params: ShellGenParams) -> Result<ShellTextures> {
        let desc = ImageDesc {
            width: SHELL_TEXELS,
            height: SHELL_TEXELS,
            layers: params.shells,
            mips: SHELL_TEXELS.ilog2() + 1,
            format: SHELL_FORMAT,
            usage: vk::ImageUsageFlags::STORAGE
                | vk::ImageUsageFlags::SAMPLED
                | vk::ImageUsageFlags::TRANSFER_SRC
                | vk::ImageUsageFlags::TRANSFER_DST,
            samples: vk::SampleCountFlags::TYPE_1,
        };
        Ok(ShellTextures {
            opacity: Image::new(gpu, "shell opacity maps", desc)?,
            tangent: Image::new(gpu, "shell tangent maps", desc)?,
            texels: Buffer::new(
                gpu,
                "shell generation texels",
                params.shells as u64 * SHELL_TEXELS as u64 * SHELL_TEXELS as u64 * 4,
                vk::BufferUsageFlags::STORAGE_BUFFER | vk::BufferUsageFlags::TRANSFER_DST,
                MemoryLocation::GpuOnly,
            )?,
            params,
        })
    }
}

impl ShellGenPass {
    /// Builds the pipelines.
    pub fn new(gpu: &Gpu) -> Result<ShellGenPass> {
        let splat = Pipeline::compute::<ShellGenParams>(
            gpu,
            "shell generation",
            "curly/shell_gen/shell_gen.comp",
            &[Binding::storage(BIND_SHELLGEN_TEXELS)],
        )?;
        let bindings = [
            Binding {
                binding: BIND_SHELLGEN_OPACITY,
                ty: vk::DescriptorType::STORAGE_IMAGE,
            },
            Binding {
                binding: BIND_SHELLGEN_TANGENT,
                ty: vk::DescriptorType::STORAGE_IMAGE,
            },
            Binding::storage(BIND_SHELLGEN_TEXELS),
        ];
        let store = Pipeline::compute::<ShellGenParams>(
            gpu,
            "shell generation store",
            "curly/shell_gen/shell_store.comp",
            &bindings,
        )?;
        Ok(ShellGenPass { splat, store })
    }

    /// Records the splat of every strand across every slab, the store into the maps, then
    /// the mips, leaving both maps ready for sampling in fragment shaders.
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, t: &ShellTextures) {
        // The last generation's store has read the texels before they are emptied.
        gpu::memory_barrier(gpu, cmd, Access::COMPUTE_READ, FILL);
        unsafe {
            gpu.device
                .cmd_fill_buffer(cmd, t.texels.raw, 0, vk::WHOLE_SIZE, EMPTY_TEXEL)
        };
        gpu::memory_barrier(gpu, cmd, FILL, SPLAT);
        let texels = || Bound::Buffer(BIND_SHELLGEN_TEXELS, t.texels.descriptor());
        self.splat.bind(cmd, &[texels()]);
        self.splat.push(cmd, &t.params);
        let strands = t.params.strands.div_ceil(SHELLGEN_STRANDS_LOCAL);
        unsafe { gpu.device.cmd_dispatch(cmd, strands, t.params.shells, 1) };
        gpu::memory_barrier(gpu, cmd, SPLAT, Access::COMPUTE_READ);
        for img in [&t.opacity, &t.tangent] {
            gpu::image_barrier(
                gpu,
                cmd,
                img,
                gpu::UNUSED,
                (Access::COMPUTE_WRITE, vk::ImageLayout::GENERAL),
            );
        }
        let storage = |img: &Image, binding| {
            Bound::Image(
                binding,
                vk::DescriptorImageInfo {
                    sampler: vk::Sampler::null(),
                    image_view: img.base_view,
                    image_layout: vk::ImageLayout::GENERAL,
                },
            )
        };
        self.store.bind(
            cmd,
            &[
                storage(&t.opacity, BIND_SHELLGEN_OPACITY),
                storage(&t.tangent, BIND_SHELLGEN_TANGENT),
                texels(),
            ],
        );
        self.store.push(cmd, &t.params);
        let groups = SHELL_TEXELS.div_ceil(SHELLGEN_LOCAL);
        unsafe {
            gpu.device
                .cmd_dispatch(cmd, groups, groups, t.params.shells)
        };
        for img in [&t.opacity, &t.tangent] {
            gpu::generate_mips(
                gpu,
                cmd,
                img,
                Access::COMPUTE_WRITE,
                crate::render::readers::SHELL_MAPS,
            );
        }
    }
}
