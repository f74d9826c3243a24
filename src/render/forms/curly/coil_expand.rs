//! Pass: curly hair as explicit coiled strands (`glsl/curly/coil_expand/coil_expand.comp`), drawn
//! by the strand pass, to compare with the shells at the same density.

use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, MemoryLocation, Pipeline, TexelBuffer};
use crate::model::curly::{CurlyParams, ShellGenParams};
use crate::model::scalp::Scalp;
use crate::shared::{BIND_COIL_SCALP, BIND_COIL_STRANDS, EXPAND_LOCAL_SIZE, STRAND_POINTS};
use ash::vk;
use glam::{Vec2, Vec3};

/// Push constants: the coil parameters, then the strand count (64 + 16 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CoilExpandParams {
    coil: ShellGenParams,
    strand_count: u32,
    pad: [u32; 3],
}

/// The expansion pipeline.
pub struct CoilExpandPass {
    pipeline: Pipeline<CoilExpandParams>,
}

/// The scalp map and the strand buffer it grows.
pub struct CoilStrands {
    scalp: TexelBuffer,
    /// STRAND_POINTS vec4 per strand, as the strand pass reads them.
    pub strands: Buffer,
    /// Strand count.
    pub count: u32,
    params: CoilExpandParams,
}

/// Hair-bearing scalp area in cm²: the hairline mask integrated over the scalp map.
pub fn hair_area_cm2(scalp: &Scalp) -> f32 {
    let n = 128;
    let h = 1.0 / n as f32;
    let mut area = 0.0;
    for j in 0..n {
        for i in 0..n {
            let uv = Vec2::new((i as f32 + 0.5) * h, (j as f32 + 0.5) * h);
            let p = |d: Vec2| scalp.sample(uv + d).position;
            let du: Vec3 = p(Vec2::new(0.5 * h, 0.0)) - p(Vec2::new(-0.5 * h, 0.0));
            let dv: Vec3 = p(Vec2::new(0.0, 0.5 * h)) - p(Vec2::new(0.0, -0.5 * h));
            area += scalp.sample(uv).mask * du.cross(dv).length();
        }
    }
    area * 1e4
}

impl CoilStrands {
    /// As many strands as the density asks for over the hair-bearing scalp.
    pub fn new(gpu: &Gpu, scalp: &Scalp, curly: &CurlyParams, seed: u32) -> Result<CoilStrands> {
        let count = (curly.density * hair_area_cm2(scalp)).round().max(1.0) as u32;
        Ok(CoilStrands {
            scalp: TexelBuffer::with_data(gpu, "scalp map", &scalp.map)?,
            strands: Buffer::new(
                gpu,
                "coiled strands",
                count as u64 * STRAND_POINTS as u64 * 16,
                vk::BufferUsageFlags::STORAGE_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::GpuOnly,
            )?,
            count,
            params: CoilExpandParams {
                coil: curly.gen_params(seed),
                strand_count: count,
                pad: [0; 3],
            },
        })
    }
}

impl CoilExpandPass {
    /// Builds the pipeline.
    pub fn new(gpu: &Gpu) -> Result<CoilExpandPass> {
        let bindings = [
            Binding::texels(BIND_COIL_SCALP),
            Binding::storage(BIND_COIL_STRANDS),
        ];
        let pipeline = Pipeline::compute::<CoilExpandParams>(
            gpu,
            "coil expansion",
            "curly/coil_expand/coil_expand.comp",
            &bindings,
        )?;
        Ok(CoilExpandPass { pipeline })
    }

    /// Records the dispatch and the barrier before the strands are drawn.
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, c: &CoilStrands) {
        let bound = [
            Bound::Texels(BIND_COIL_SCALP, c.scalp.view),
            Bound::Buffer(BIND_COIL_STRANDS, c.strands.descriptor()),
        ];
        let work = (c.count, EXPAND_LOCAL_SIZE);
        let readers = crate::render::readers::COILS;
        self.pipeline
            .dispatch(gpu, cmd, &bound, &c.params, work, readers);
    }
}
