//! The pipelines the forms of hair record with: the generation (compute) passes, built once,
//! and the raster passes, built for each shadow mode and count of lights. Each form brings
//! its own sets ([`HairForm::Compute`], [`HairForm::Raster`]), in a field named for it.

use super::HairForm;
use crate::error::Result;
use crate::gpu::Gpu;
use crate::render::head_pass::HeadPass;
use crate::render::light_splat::LightSplat;
use crate::render::strand_pass::StrandPass;
use crate::render::targets::{RasterKey, RasterTargets, COLOR_FORMAT, DEPTH_FORMAT};
use ash::vk;

/// A form's generation pipelines, built once per renderer.
pub trait ComputeSet: Sized + Send + Sync {
    /// Builds them.
    fn new(gpu: &Gpu) -> Result<Self>;
}

/// A form's raster pipelines, built for one shadow mode and count of lights.
pub trait RasterSet: Sized + Send + Sync {
    /// Builds them for the frame's targets.
    fn new(gpu: &Gpu, targets: RasterTargets) -> Result<Self>;
}

impl ComputeSet for () {
    fn new(_gpu: &Gpu) -> Result<()> {
        Ok(())
    }
}

impl RasterSet for () {
    fn new(_gpu: &Gpu, _targets: RasterTargets) -> Result<()> {
        Ok(())
    }
}

/// `FormCompute` and `FormRaster`: one field a form, named for it.
macro_rules! sets {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
        /// Every form's generation pipelines.
        pub struct FormCompute {
            $(
                #[doc = concat!("`", stringify!($name), "`'s.")]
                pub $name: <$ty as HairForm>::Compute,
            )*
        }

        impl FormCompute {
            fn new(gpu: &Gpu) -> Result<FormCompute> {
                Ok(FormCompute {
                    $($name: ComputeSet::new(gpu)?,)*
                })
            }
        }

        /// Every form's raster pipelines.
        pub struct FormRaster {
            $(
                #[doc = concat!("`", stringify!($name), "`'s.")]
                pub $name: <$ty as HairForm>::Raster,
            )*
        }

        impl FormRaster {
            fn new(gpu: &Gpu, targets: RasterTargets) -> Result<FormRaster> {
                Ok(FormRaster {
                    $($name: RasterSet::new(gpu, targets)?,)*
                })
            }
        }
    };
}

super::each_form!(sets);

/// The generation passes.
pub struct ComputePasses {
    /// Each form's.
    pub forms: FormCompute,
    /// What a splat adds to the light's maps.
    pub light_splat: LightSplat,
}

impl ComputePasses {
    /// Builds every generation pipeline.
    pub fn new(gpu: &Gpu) -> Result<ComputePasses> {
        Ok(ComputePasses {
            forms: FormCompute::new(gpu)?,
            light_splat: LightSplat::new(gpu)?,
        })
    }
}

/// The raster pipelines, built for one shadow mode and count of lights.
pub struct RasterPasses {
    /// The head.
    pub head: HeadPass,
    /// Strands (straight, imported and coiled, strays): every form drawn as strands.
    pub strands: StrandPass,
    /// Each form's own.
    pub forms: FormRaster,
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
            forms: FormRaster::new(gpu, t)?,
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
