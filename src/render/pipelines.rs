//! The pipelines the forms of hair record with: the generation (compute) passes, built once,
//! and the raster passes, built for each shadow mode and count of lights.

use super::accessory_pass::AccessoryPass;
use super::braid_extrude::BraidExtrudePass;
use super::braid_pass::BraidPass;
use super::coil_expand::CoilExpandPass;
use super::head_pass::HeadPass;
use super::shell_gen::ShellGenPass;
use super::shell_pass::ShellPass;
use super::strand_expand::StrandExpandPass;
use super::strand_pass::StrandPass;
use super::targets::{RasterKey, RasterTargets, COLOR_FORMAT, DEPTH_FORMAT};
use crate::error::Result;
use crate::gpu::Gpu;
use ash::vk;

/// The generation passes.
pub struct ComputePasses {
    /// Straight strands from control hairs.
    pub expand: StrandExpandPass,
    /// Shell opacity and tangent maps.
    pub shell_gen: ShellGenPass,
    /// Explicit coiled strands.
    pub coil_expand: CoilExpandPass,
    /// Braid and twist wisps.
    pub braid_extrude: BraidExtrudePass,
    /// Braid ribbons into the light's opacity slices.
    pub braid_splat: super::braid_splat::BraidSplatPass,
}

impl ComputePasses {
    /// Builds every generation pipeline.
    pub fn new(gpu: &Gpu) -> Result<ComputePasses> {
        Ok(ComputePasses {
            expand: StrandExpandPass::new(gpu)?,
            shell_gen: ShellGenPass::new(gpu)?,
            coil_expand: CoilExpandPass::new(gpu)?,
            braid_extrude: BraidExtrudePass::new(gpu)?,
            braid_splat: super::braid_splat::BraidSplatPass::new(gpu)?,
        })
    }
}

/// The raster pipelines, built for one shadow mode and count of lights.
pub struct RasterPasses {
    /// The head.
    pub head: HeadPass,
    /// Strands (straight, imported and coiled).
    pub strands: StrandPass,
    /// Shells and fins.
    pub shells: ShellPass,
    /// Braid and twist wisps, and the scalp cap.
    pub braid_pass: BraidPass,
    /// Beads, cuffs and bands on braids.
    pub accessories: AccessoryPass,
}

impl RasterPasses {
    /// Builds every raster pipeline for `samples`, specialized for `key`.
    pub fn new(gpu: &Gpu, samples: vk::SampleCountFlags, key: RasterKey) -> Result<RasterPasses> {
        let t = RasterTargets {
            color: COLOR_FORMAT,
            depth: DEPTH_FORMAT,
            samples,
            key,
        };
        Ok(RasterPasses {
            head: HeadPass::new(gpu, t)?,
            strands: StrandPass::new(gpu, t)?,
            shells: ShellPass::new(gpu, t)?,
            braid_pass: BraidPass::new(gpu, t)?,
            accessories: AccessoryPass::new(gpu, t)?,
        })
    }
}

/// What a form records with: the context and both sets of pipelines.
pub struct Pipelines<'a> {
    /// The context.
    pub gpu: &'a Gpu,
    /// The generation passes.
    pub compute: &'a ComputePasses,
    /// The raster passes of the frame's shadow mode.
    pub raster: &'a RasterPasses,
}
