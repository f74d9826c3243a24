//! Pass: strand expansion on the GPU (`glsl/straight/expand.comp`).

use crate::error::{Error, Result};
use crate::gpu::{Binding, Bound, Buffer, Gpu, MemoryLocation, Pipeline, TexelBuffer};
use crate::model::scalp::Scalp;
use crate::model::strands::ExpandInputs;
use crate::shared::*;
use ash::vk;

/// The expansion pipeline.
pub struct StrandExpandPass {
    pipeline: Pipeline<crate::model::strands::ExpandParams>,
}

/// Uploaded inputs and the strand buffer they expand into.
pub struct StrandBuffers {
    controls: Buffer,
    points: TexelBuffer,
    scalp: TexelBuffer,
    deleted: Buffer,
    edits: Buffer,
    /// STRAND_POINTS vec4 per strand: xyz, w = taper (negative: deleted).
    pub strands: Buffer,
    /// Strand count.
    pub count: u32,
    params: crate::model::strands::ExpandParams,
}

impl StrandBuffers {
    /// Uploads the control hairs and allocates the strand buffer.
    pub fn new(gpu: &Gpu, inputs: &ExpandInputs, scalp: &Scalp) -> Result<StrandBuffers> {
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        let edits: &[_] = if inputs.edits.is_empty() {
            &[Default::default()]
        } else {
            &inputs.edits
        };
        let count = inputs.params.strand_count;
        fits_one_binding(gpu, count)?;
        Ok(StrandBuffers {
            controls: Buffer::with_data(gpu, "control hairs", &inputs.controls, storage)?,
            points: TexelBuffer::with_data(gpu, "control points", &inputs.points)?,
            scalp: TexelBuffer::with_data(gpu, "scalp map", &scalp.map)?,
            deleted: Buffer::with_data(gpu, "deleted strands", &inputs.deleted, storage)?,
            edits: Buffer::with_data(gpu, "strand edits", edits, storage)?,
            strands: Buffer::new(
                gpu,
                "strands",
                count as u64 * STRAND_POINTS as u64 * 16,
                storage | vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::GpuOnly,
            )?,
            count,
            params: inputs.params,
        })
    }
}

/// `Ok` where `count` strands fit the one storage buffer the strand pass binds
/// (`maxStorageBufferRange`); else an input error naming the most strands that fit.
fn fits_one_binding(gpu: &Gpu, count: u32) -> Result<()> {
    let per_strand = STRAND_POINTS as u64 * 16;
    let limit = gpu.limits.max_storage_buffer_range as u64;
    if count as u64 * per_strand <= limit {
        return Ok(());
    }
    Err(Error::Input(format!(
        "strands: {count} strands need {} MB of strand points, but {} binds at most {} MB \
         of a storage buffer (maxStorageBufferRange): at most {} strands",
        (count as u64 * per_strand).div_ceil(1 << 20),
        gpu.info.name,
        limit >> 20,
        limit / per_strand
    )))
}

impl StrandExpandPass {
    /// Builds the pipeline.
    pub fn new(gpu: &Gpu) -> Result<StrandExpandPass> {
        let bindings = [
            Binding::storage(BIND_EXPAND_CONTROLS),
            Binding::texels(BIND_EXPAND_POINTS),
            Binding::texels(BIND_EXPAND_SCALP),
            Binding::storage(BIND_EXPAND_DELETED),
            Binding::storage(BIND_EXPAND_EDITS),
            Binding::storage(BIND_EXPAND_STRANDS),
        ];
        let pipeline = Pipeline::compute::<crate::model::strands::ExpandParams>(
            gpu,
            "strand expansion",
            "straight/expand.comp",
            &bindings,
        )?;
        Ok(StrandExpandPass { pipeline })
    }

    /// Records the dispatch and the barrier that makes the strands visible to vertex shaders
    /// and copies.
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, b: &StrandBuffers) {
        let bound = [
            Bound::Buffer(BIND_EXPAND_CONTROLS, b.controls.descriptor()),
            Bound::Texels(BIND_EXPAND_POINTS, b.points.view),
            Bound::Texels(BIND_EXPAND_SCALP, b.scalp.view),
            Bound::Buffer(BIND_EXPAND_DELETED, b.deleted.descriptor()),
            Bound::Buffer(BIND_EXPAND_EDITS, b.edits.descriptor()),
            Bound::Buffer(BIND_EXPAND_STRANDS, b.strands.descriptor()),
        ];
        let work = (b.count, EXPAND_LOCAL_SIZE);
        let readers = crate::render::readers::STRANDS;
        self.pipeline
            .dispatch(gpu, cmd, &bound, &b.params, work, readers);
    }
}
