//! Pass: braid and twist wisps extruded on the GPU (`glsl/braid_extrude/extrude.comp`).

use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, MemoryLocation, Pipeline};
use crate::model::braids::{samples_for, CurveKind, CurveParams, EndStyle, Spine};
use crate::shared::*;
use ash::vk;

/// Rings per period of the control curve: about 14 keeps crossings smooth at a few
/// centimetres and costs little at full-head distance.
pub const RINGS_PER_PERIOD: f32 = 14.0;

#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
struct Record {
    first_point: u32,
    point_count: u32,
    first_sample: u32,
    sample_count: u32,
    hint: [f32; 4],
}

/// Push constants (48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
struct ExtrudeParams {
    r: f32,
    k: f32,
    f: f32,
    wisp_radius: f32,
    taper_start: f32,
    end_style: u32,
    wisps: u32,
    curve: u32,
    braid_count: u32,
    loose_spread: f32,
    pad: [u32; 2],
}

/// The extrusion pipeline.
pub struct BraidExtrudePass {
    pipeline: Pipeline,
}

/// Spines in, wisp vertices and indices out.
pub struct BraidBuffers {
    spines: Buffer,
    records: Buffer,
    /// 48-byte vertices: position + arc length, normal + ring position, tangent + wisp.
    pub vertices: Buffer,
    /// Triangle indices.
    pub indices: Buffer,
    /// Index count.
    pub index_count: u32,
    /// Triangles (the last ring of each wisp makes degenerate ones, not counted).
    pub triangles: u64,
    params: ExtrudeParams,
}

impl BraidBuffers {
    /// Packs the spines and allocates the outputs.
    pub fn new(gpu: &Gpu, spines: &[Spine], curve: &CurveParams) -> Result<BraidBuffers> {
        let mut points = Vec::new();
        let mut records = Vec::new();
        let mut samples = 0u32;
        for s in spines {
            let n = samples_for(s, curve, RINGS_PER_PERIOD);
            records.push(Record {
                first_point: points.len() as u32,
                point_count: s.points.len() as u32,
                first_sample: samples,
                sample_count: n,
                hint: s.hint.extend(0.0).to_array(),
            });
            points.extend(s.points.iter().map(|p| p.to_array()));
            samples += n;
        }
        let ring = BRAID_RING as u64;
        let vertex_count = samples as u64 * curve.wisps as u64 * ring;
        // The extrusion binds both outputs whole: each must fit one storage buffer.
        let limit = gpu.limits.max_storage_buffer_range as u64;
        let largest = vertex_count * 48;
        if largest > limit {
            return Err(crate::error::Error::Input(format!(
                "braids: {} braids of {} wisps need {} MB of wisp vertices, more than this \
                 device's largest storage buffer ({} MB); use fewer rows or columns, or \
                 shorter or wider braids",
                spines.len(),
                curve.wisps,
                largest.div_ceil(1 << 20),
                limit >> 20
            )));
        }
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        let triangles = records
            .iter()
            .map(|r| (r.sample_count as u64 - 1) * curve.wisps as u64 * ring * 2)
            .sum();
        Ok(BraidBuffers {
            spines: Buffer::with_data(gpu, "braid spines", &points, storage)?,
            records: Buffer::with_data(gpu, "braid records", &records, storage)?,
            vertices: Buffer::new(
                gpu,
                "braid vertices",
                vertex_count * 48,
                storage | vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::GpuOnly,
            )?,
            indices: Buffer::new(
                gpu,
                "braid indices",
                vertex_count * 6 * 4,
                storage | vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::GpuOnly,
            )?,
            index_count: (vertex_count * 6) as u32,
            triangles,
            params: ExtrudeParams {
                r: curve.r,
                k: curve.k,
                f: curve.f,
                wisp_radius: curve.wisp_radius,
                taper_start: curve.taper_start,
                end_style: match curve.end {
                    EndStyle::Tapered => END_TAPERED,
                    EndStyle::Sealed => END_SEALED,
                    EndStyle::Loose => END_LOOSE,
                },
                wisps: curve.wisps,
                curve: match curve.kind {
                    CurveKind::Twist => CURVE_TWIST,
                    CurveKind::Braid => CURVE_BRAID,
                },
                braid_count: records.len() as u32,
                loose_spread: 1.5,
                pad: [0; 2],
            },
        })
    }

    /// Bytes the extrusion writes.
    pub fn bytes_written(&self) -> u64 {
        self.vertices.size + self.indices.size
    }
}

impl BraidExtrudePass {
    /// Builds the pipeline.
    pub fn new(gpu: &Gpu) -> Result<BraidExtrudePass> {
        let bindings = [
            BIND_BRAID_SPINES,
            BIND_BRAID_RECORDS,
            BIND_BRAID_VERTICES,
            BIND_BRAID_INDICES,
        ]
        .map(Binding::storage);
        let pipeline = Pipeline::compute::<ExtrudeParams>(
            gpu,
            "braid extrusion",
            "braid_extrude/extrude.comp",
            &bindings,
        )?;
        Ok(BraidExtrudePass { pipeline })
    }

    /// Records the extrusion and the barrier before drawing (and copies, for tests).
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, b: &BraidBuffers) {
        let bound = [
            (BIND_BRAID_SPINES, &b.spines),
            (BIND_BRAID_RECORDS, &b.records),
            (BIND_BRAID_VERTICES, &b.vertices),
            (BIND_BRAID_INDICES, &b.indices),
        ]
        .map(|(binding, buffer)| Bound::Buffer(binding, buffer.descriptor()));
        let invocations = b.params.braid_count * b.params.wisps;
        let work = (invocations, BRAID_LOCAL_SIZE);
        let readers = super::readers::BRAID_MESH;
        self.pipeline
            .dispatch(gpu, cmd, &bound, &b.params, work, readers);
    }
}
