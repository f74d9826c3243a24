//! Pass: curly-hair shell textures grown on the GPU (`glsl/shell_gen/shell_gen.comp`).

use crate::error::Result;
use crate::gpu::{self, Access, Binding, Bound, Gpu, Image, ImageDesc, Pipeline};
use crate::model::curly::ShellGenParams;
use crate::shared::{BIND_SHELLGEN_OPACITY, BIND_SHELLGEN_TANGENT, SHELLGEN_LOCAL, SHELL_TEXELS};
use ash::vk;

/// Format of both shell maps.
pub const SHELL_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;

/// The generation pipeline.
pub struct ShellGenPass {
    pipeline: Pipeline,
}

/// Opacity and tangent maps, one array layer per shell, with mips.
pub struct ShellTextures {
    /// Opacity per shell (all channels).
    pub opacity: Image,
    /// Strand direction per shell: xyz in the tile frame (x along u, y along v, z out of
    /// the scalp) mapped to 0..1; alpha repeats the opacity.
    pub tangent: Image,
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
            params,
        })
    }
}

impl ShellGenPass {
    /// Builds the pipeline.
    pub fn new(gpu: &Gpu) -> Result<ShellGenPass> {
        let bindings = [
            Binding {
                binding: BIND_SHELLGEN_OPACITY,
                ty: vk::DescriptorType::STORAGE_IMAGE,
            },
            Binding {
                binding: BIND_SHELLGEN_TANGENT,
                ty: vk::DescriptorType::STORAGE_IMAGE,
            },
        ];
        let pipeline = Pipeline::compute::<ShellGenParams>(
            gpu,
            "shell generation",
            "shell_gen/shell_gen.comp",
            &bindings,
        )?;
        Ok(ShellGenPass { pipeline })
    }

    /// Records one dispatch for every texel of every shell, then the mips, leaving both maps
    /// ready for sampling in fragment shaders.
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, t: &ShellTextures) {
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
        self.pipeline.bind(
            cmd,
            &[
                storage(&t.opacity, BIND_SHELLGEN_OPACITY),
                storage(&t.tangent, BIND_SHELLGEN_TANGENT),
            ],
        );
        self.pipeline.push(cmd, &t.params);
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
                super::readers::SHELL_MAPS,
            );
        }
    }
}
