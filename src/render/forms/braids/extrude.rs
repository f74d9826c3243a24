//! Pass: braid and twist wisps extruded on the GPU (`glsl/braids/extrude/extrude.comp`):
//! the spines packed, the buffers of every mesh it writes, and its dispatch. Which of its
//! meshes and rings a view draws is [`super::rings`].

use super::rings::*;
use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, BufferView, Gpu, MemoryLocation, Pipeline};
use crate::model::braids::{samples_for, CurveKind, CurveParams, EndStyle, Spine};
use crate::render::detail::{Detail, CHORD_ERROR_PIXELS};
use crate::shared::*;
use ash::vk;

/// Every mesh of a braided layer (BRAID_SET_* bits): what exports and tests read back.
pub const ALL_SETS: u32 = BRAID_SET_FULL | BRAID_SET_SMALL | BRAID_SET_TINY | BRAID_SET_TUBE;

/// Rings per period of the control curve: about 14 keeps crossings smooth at a few
/// centimetres and costs little at full-head distance.
pub const RINGS_PER_PERIOD: f32 = 14.0;

/// Bytes of an extruded vertex: position + arc length, normal + ring position, tangent +
/// wisp (three `vec4`).
pub const BRAID_VERTEX_BYTES: u32 = 48;

/// Push constants (48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct ExtrudeParams {
    r: f32,
    k: f32,
    f: f32,
    wisp_radius: f32,
    taper_start: f32,
    pub(super) end_style: u32,
    wisps: u32,
    curve: u32,
    braid_count: u32,
    loose_spread: f32,
    pad: [u32; 2],
}

/// The extrusion pipelines: the wisps, one specialized to each of their meshes
/// (BRAID_RING, BRAID_RING_SMALL or BRAID_RING_TINY vertices a ring), and the tubes.
pub struct BraidExtrudePass {
    wisps: [(u32, Pipeline<ExtrudeParams>); 3],
    tubes: Pipeline<ExtrudeParams>,
}

/// Spines in, wisp vertices and indices out.
pub struct BraidBuffers {
    /// The extrusion's inputs: spine points and braid records (`None` for
    /// [`BraidBuffers::small`], which its wisps' dispatch writes).
    pub(super) inputs: Option<(Buffer, Buffer)>,
    /// 48-byte vertices: position + arc length, normal + ring position, tangent + wisp.
    pub vertices: Buffer,
    /// Triangle indices.
    pub indices: Buffer,
    /// Index count.
    pub index_count: u32,
    /// Triangles (the last ring of each wisp makes degenerate ones, not counted).
    pub triangles: u64,
    /// Coarser meshes over the same vertices (see `coarse_indices`): (one ring in
    /// `along`, one vertex in `around`), the index buffer and its count.
    pub coarse: Vec<((u32, u32), Buffer, u32)>,
    /// Spacing of the rings along a wisp, m.
    pub ring_m: f32,
    /// How far (m) a wisp's surface strays from its true curve when drawn over every
    /// second ring ([`chord_error_m`]).
    pub two_ring_error_m: f32,
    /// The coarsest level: a tube along each spine in place of its wisps (its `coarse[0]`
    /// draws it with four sides).
    pub tube: Option<Box<BraidBuffers>>,
    /// The same wisps with fewer vertices a ring, written by the same dispatch: from the
    /// eight-sided wisps BRAID_RING_SMALL, for wisps at most [`SMALL_RING_PIXELS`] across;
    /// from those BRAID_RING_TINY, for wisps at most [`TINY_RING_PIXELS`].
    pub small: Option<Box<BraidBuffers>>,
    /// The widest a wisp gets (m): twice its radius at the widest spine point.
    pub wisp_width_m: f32,
    /// Vertices a ring: BRAID_RING, BRAID_RING_SMALL or BRAID_RING_TINY.
    pub ring: u32,
    /// Which mesh of its layer this is: one BRAID_SET_* bit.
    pub set: u32,
    /// The four-sided wisps only: ribbons over their rings for the light's maps, two
    /// vertices a ring (`glsl/braids/ribbon.glsl`), one quad a segment, for each `along`
    /// its meshes keep one ring in.
    pub ribbons: Vec<Ribbons>,
    /// The four-sided wisps only: their vertices as RGBA32F texels, three a vertex, for
    /// the splat of their ribbons into the light's slices (`None` where the device cannot
    /// address them all through one view: the ribbons are rasterized then).
    pub vertex_texels: Option<BufferView>,
    pub(super) params: ExtrudeParams,
}

impl BraidBuffers {
    /// Packs the spines and allocates the outputs: the wisps, and the tubes that stand for
    /// them at the coarsest level of detail.
    pub fn new(gpu: &Gpu, spines: &[Spine], curve: &CurveParams) -> Result<BraidBuffers> {
        // The wisps and their six- and four-sided rings share one packing of the spines.
        let packed = Packed::new(spines, curve, RINGS_PER_PERIOD);
        let ring = |ring, coarse: &[_]| Self::extruded(gpu, &packed, curve, coarse, ring);
        let mut wisps = ring(BRAID_RING, &COARSE)?;
        let mut small = ring(BRAID_RING_SMALL, &SMALL_COARSE)?;
        small.small = Some(Box::new(ring(BRAID_RING_TINY, &SMALL_COARSE)?));
        small.set = BRAID_SET_SMALL;
        if let Some(tiny) = small.small.as_mut() {
            tiny.set = BRAID_SET_TINY;
            tiny.ribbons = std::iter::once(1)
                .chain(SMALL_COARSE.map(|c| c.0))
                .map(|along| Ribbons::new(gpu, &packed.records, curve.wisps, along))
                .collect::<Result<_>>()?;
            let format = vk::Format::R32G32B32A32_SFLOAT;
            tiny.vertex_texels =
                BufferView::of(gpu, "braid vertices (texels)", &tiny.vertices, format)?;
        }
        wisps.small = Some(Box::new(small));
        // One wisp along the spine, as thick as the braid's mass, a ring every third of a
        // period: at a pixel or two across, a braid reads as a rope.
        let tube = CurveParams {
            kind: CurveKind::Twist,
            r: 0.0,
            wisps: 1,
            wisp_radius: TUBE_RADIUS * (curve.r + curve.wisp_radius),
            ..*curve
        };
        let packed = Packed::new(spines, &tube, TUBE_RINGS_PER_PERIOD);
        let mut tube = Self::extruded(gpu, &packed, &tube, &TUBE_COARSE, BRAID_RING)?;
        tube.set = BRAID_SET_TUBE;
        wisps.tube = Some(Box::new(tube));
        Ok(wisps)
    }

    /// The extrusion of `packed` spines along `curve` with `ring` vertices a ring, with
    /// coarser index buffers that keep one ring in `along` and one vertex in `around` for
    /// each pair of `coarse`.
    fn extruded(
        gpu: &Gpu,
        packed: &Packed,
        curve: &CurveParams,
        coarse: &[(u32, u32)],
        ring: u32,
    ) -> Result<BraidBuffers> {
        let records = &packed.records;
        let vertex_count = fitting_vertices(gpu, packed, curve, ring)?;
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        let triangles = records
            .iter()
            .map(|r| (r.sample_count as u64 - 1) * curve.wisps as u64 * ring as u64 * 2)
            .sum();
        let coarse = coarse
            .iter()
            .map(|&(along, around)| {
                let indices = coarse_indices(records, curve.wisps, ring, (along, around));
                let usage = vk::BufferUsageFlags::INDEX_BUFFER;
                let buffer = Buffer::with_data(gpu, "braid indices (coarse)", &indices, usage)?;
                Ok(((along, around), buffer, indices.len() as u32))
            })
            .collect::<Result<Vec<_>>>()?;
        let (indices, index_count) = wisp_indices(gpu, records, curve, ring, vertex_count)?;
        let vertex_usage = storage
            | vk::BufferUsageFlags::VERTEX_BUFFER
            | vk::BufferUsageFlags::UNIFORM_TEXEL_BUFFER
            | vk::BufferUsageFlags::TRANSFER_SRC;
        Ok(BraidBuffers {
            coarse,
            tube: None,
            small: None,
            ring,
            set: BRAID_SET_FULL,
            ribbons: Vec::new(),
            vertex_texels: None,
            wisp_width_m: 2.0 * curve.wisp_radius * packed.widest,
            ring_m: curve.period() / packed.rings,
            two_ring_error_m: chord_error_m(curve, packed.rings, 2),
            inputs: match ring {
                BRAID_RING => Some((
                    Buffer::with_data(gpu, "braid spines", &packed.points, storage)?,
                    Buffer::with_data(gpu, "braid records", records, storage)?,
                )),
                _ => None,
            },
            vertices: Buffer::new(
                gpu,
                "braid vertices",
                vertex_count * BRAID_VERTEX_BYTES as u64,
                vertex_usage,
                MemoryLocation::GpuOnly,
            )?,
            indices,
            index_count,
            triangles,
            params: ExtrudeParams::of(curve, records.len() as u32),
        })
    }
}

/// How many vertices `packed` spines extruded with `ring` vertices a ring make, or an
/// error where they would not fit one storage buffer (the extrusion binds its outputs
/// whole).
fn fitting_vertices(gpu: &Gpu, packed: &Packed, curve: &CurveParams, ring: u32) -> Result<u64> {
    let vertex_count = packed.samples as u64 * curve.wisps as u64 * ring as u64;
    let limit = gpu.limits.max_storage_buffer_range as u64;
    let largest = vertex_count * BRAID_VERTEX_BYTES as u64;
    if largest > limit {
        return Err(crate::error::Error::Input(format!(
            "braids: {} braids of {} wisps need {} MB of wisp vertices, more than this \
             device's largest storage buffer ({} MB); use fewer rows or columns, or \
             shorter or wider braids",
            packed.records.len(),
            curve.wisps,
            largest.div_ceil(1 << 20),
            limit >> 20
        )));
    }
    Ok(vertex_count)
}

/// The wisps' triangles and their count: written by the extrusion for its eight-sided
/// rings (tests and `afrohair export` read them back), from here once for the smaller
/// rings, whose dispatch writes only their vertices.
fn wisp_indices(
    gpu: &Gpu,
    records: &[Record],
    curve: &CurveParams,
    ring: u32,
    vertex_count: u64,
) -> Result<(Buffer, u32)> {
    let usage = vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC;
    if ring == BRAID_RING {
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER | usage;
        let bytes = vertex_count * 6 * 4;
        let buffer = Buffer::new(
            gpu,
            "braid indices",
            bytes,
            storage,
            MemoryLocation::GpuOnly,
        )?;
        return Ok((buffer, (vertex_count * 6) as u32));
    }
    let full = coarse_indices(records, curve.wisps, ring, (1, 1));
    let buffer = Buffer::with_data(gpu, "braid indices, fewer sides", &full, usage)?;
    Ok((buffer, full.len() as u32))
}

impl ExtrudeParams {
    /// The extrusion's push constants for `braids` braids along `curve`.
    fn of(curve: &CurveParams, braids: u32) -> ExtrudeParams {
        ExtrudeParams {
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
            braid_count: braids,
            loose_spread: 1.5,
            pad: [0; 2],
        }
    }
}

impl BraidBuffers {
    /// What to draw at `detail` where a pixel (or a light map's cell of two texels, not for
    /// the `camera`) spans `pixel_m` metres at the hair: the mesh (the wisps, or the tubes
    /// at the last level), its index buffer and count. Rings closer than a pixel's
    /// `RINGS_PER_PIXEL`th are left out; each level of detail leaves out more, sides too.
    pub fn pick(&self, detail: Detail, pixel_m: f32, camera: bool) -> Picked<'_> {
        if detail.lod >= Detail::MAX_LOD {
            if let Some(tube) = &self.tube {
                let ((along, _), b, n) = &tube.coarse[0];
                return Picked::new(tube, b.raw, *n, *along);
            }
        }
        let level = LEVELS[(detail.lod as usize).min(LEVELS.len() - 1)];
        // Small wisps over the six- or four-sided rings, unless the level keeps fewer
        // sides still: by the camera's pixels, or by what a light map resolves (two texels,
        // `pixel_m` there), which depends on the light alone. A wisp a few of those across
        // casts the same shadow with fewer sides (renders FLIP 0.001–0.005 against
        // eight-sided light maps, close up at 1920×1080 too), and the light's maps of box
        // braids cost a third less.
        if let Some(small) = self.small.as_ref().filter(|_| level.1 == 1) {
            if uses_rings(small.ring, self.wisp_width_m, pixel_m) {
                return small.pick(detail, pixel_m, camera);
            }
        }
        // By pixel size alone at most every second ring (fewer changes the wisps' sheen):
        // where two rings fall in a pixel, or, for the camera, where skipping one moves
        // the surface by under CHORD_ERROR_PIXELS. The light's maps keep the rings there:
        // the wisps' self-shadowing grooves follow them (FLIP 0.009 close up otherwise).
        let by_size = (pixel_m / (RINGS_PER_PIXEL * self.ring_m)).floor() as u32;
        let by_error = match camera && self.two_ring_error_m <= CHORD_ERROR_PIXELS * pixel_m {
            true => 2,
            false => 1,
        };
        let along = by_size.max(by_error).min(MAX_ALONG_BY_SIZE).max(level.0);
        let around = level.1;
        // The coarsest mesh that keeps at least what is asked for.
        let best = self
            .coarse
            .iter()
            .filter(|((a, r), _, _)| *a <= along && *r <= around)
            .max_by_key(|((a, r), _, _)| a * r);
        match best {
            Some(((along, _), b, n)) => Picked::new(self, b.raw, *n, *along),
            None => Picked::new(self, self.indices.raw, self.index_count, 1),
        }
    }

    /// The wisps with `ring` vertices a ring: these, or one of their smaller rings.
    pub fn with_ring(&self, ring: u32) -> Option<&BraidBuffers> {
        match self.ring == ring {
            true => Some(self),
            false => self.small.as_deref()?.with_ring(ring),
        }
    }

    /// Whether its wisps fray (loose ends), so that their shader discards.
    pub fn frays(&self) -> bool {
        self.params.end_style == END_LOOSE
    }

    /// Bytes an extrusion of the meshes in `sets` (BRAID_SET_* bits) writes: vertices, and
    /// the eight-sided wisps' and the tubes' indices (the smaller rings' indices are
    /// written once, from the CPU).
    pub fn bytes_written(&self, sets: u32) -> u64 {
        let own = match (self.set & sets != 0, &self.inputs) {
            (false, _) => 0,
            (true, Some(_)) => self.vertices.size + self.indices.size,
            (true, None) => self.vertices.size,
        };
        let nested: u64 = [&self.tube, &self.small]
            .into_iter()
            .flatten()
            .map(|b| b.bytes_written(sets))
            .sum();
        own + nested
    }

    /// The meshes (BRAID_SET_* bits) a frame draws whose camera is at `camera` (detail and
    /// pixel size at the hair, m) and that draws light maps of texels `light_texels_m`
    /// wide ([`BraidBuffers::pick`] for each).
    pub fn sets_drawn(&self, camera: (Detail, f32), light_texels_m: &[f32]) -> u32 {
        let light = light_texels_m
            .iter()
            .map(|&t| self.pick(Detail::FULL, t, false).mesh.set);
        light.fold(self.pick(camera.0, camera.1, true).mesh.set, |a, b| a | b)
    }
}

/// What [`BraidBuffers::pick`] picks: a mesh, its index buffer and count, and how many
/// rings along it is one ring kept in.
pub struct Picked<'a> {
    /// The wisps (or tubes) drawn.
    pub mesh: &'a BraidBuffers,
    /// Their triangles.
    pub indices: vk::Buffer,
    /// Index count.
    pub count: u32,
    /// One ring in this many kept.
    pub along: u32,
}

impl<'a> Picked<'a> {
    fn new(mesh: &'a BraidBuffers, indices: vk::Buffer, count: u32, along: u32) -> Self {
        Picked {
            mesh,
            indices,
            count,
            along,
        }
    }

    /// The light's ribbons over the same rings, where the mesh has them (the four-sided
    /// wisps do) and its wisps are at most [`RIBBON_CELLS`] of a light map's cells of
    /// `cell_m` metres across.
    pub fn ribbons(&self, cell_m: f32) -> Option<&'a Ribbons> {
        if self.mesh.wisp_width_m > RIBBON_CELLS * cell_m {
            return None;
        }
        self.mesh.ribbons.iter().find(|r| r.along == self.along)
    }
}

/// The spines packed for the extrusion along one curve, `rings` rings a period: their
/// points, one record per braid, the samples along all of them, and the widest spine
/// point's width scale.
struct Packed {
    points: Vec<[f32; 4]>,
    records: Vec<Record>,
    samples: u32,
    rings: f32,
    widest: f32,
}

impl Packed {
    fn new(spines: &[Spine], curve: &CurveParams, rings: f32) -> Packed {
        let mut points = Vec::new();
        let mut records = Vec::new();
        let mut samples = 0u32;
        for s in spines {
            let n = samples_for(s, curve, rings);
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
        let widest = spines
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.w))
            .fold(0.0f32, f32::max);
        Packed {
            points,
            records,
            samples,
            rings,
            widest,
        }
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
        let small = [BIND_BRAID_VERTICES_SMALL, BIND_BRAID_VERTICES_TINY].map(Binding::storage);
        let all: Vec<Binding> = bindings.into_iter().chain(small).collect();
        let wisps = |set| -> Result<(u32, Pipeline<ExtrudeParams>)> {
            let pipeline = Pipeline::compute_specialized::<ExtrudeParams>(
                gpu,
                &format!("braid extrusion, meshes {set:#b}"),
                "braids/extrude/extrude.comp",
                &all,
                &[set],
            )?;
            Ok((set, pipeline))
        };
        Ok(BraidExtrudePass {
            wisps: [
                wisps(BRAID_SET_FULL)?,
                wisps(BRAID_SET_SMALL)?,
                wisps(BRAID_SET_TINY)?,
            ],
            tubes: Pipeline::compute::<ExtrudeParams>(
                gpu,
                "braid extrusion, tubes",
                "braids/extrude/extrude_tubes.comp",
                &bindings,
            )?,
        })
    }

    /// Records the extrusion of `b`'s meshes named in `sets` (BRAID_SET_* bits; the tubes
    /// by their own dispatch) and the barrier before drawing (and copies, for tests).
    pub fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, b: &BraidBuffers, sets: u32) {
        let Some((spines, records)) = &b.inputs else {
            return;
        };
        let mut bound: Vec<Bound> = [
            (BIND_BRAID_SPINES, spines),
            (BIND_BRAID_RECORDS, records),
            (BIND_BRAID_VERTICES, &b.vertices),
            (BIND_BRAID_INDICES, &b.indices),
        ]
        .map(|(binding, buffer)| Bound::Buffer(binding, buffer.descriptor()))
        .into();
        let invocations = b.params.braid_count * b.params.wisps;
        let work = (invocations, BRAID_LOCAL_SIZE);
        let readers = crate::render::readers::BRAID_MESH;
        // The wisps write their six- and four-sided rings too, each by its own dispatch;
        // the tubes have neither.
        let small = b.small.as_ref();
        match (small, small.and_then(|s| s.small.as_ref())) {
            (Some(small), Some(tiny)) => {
                bound.extend([
                    Bound::Buffer(BIND_BRAID_VERTICES_SMALL, small.vertices.descriptor()),
                    Bound::Buffer(BIND_BRAID_VERTICES_TINY, tiny.vertices.descriptor()),
                ]);
                for (_, pipeline) in self.wisps.iter().filter(|(set, _)| sets & set != 0) {
                    pipeline.dispatch(gpu, cmd, &bound, &b.params, work, readers);
                }
            }
            _ if sets & b.set != 0 => self
                .tubes
                .dispatch(gpu, cmd, &bound, &b.params, work, readers),
            _ => {}
        }
        if let Some(tube) = &b.tube {
            self.record(gpu, cmd, tube, sets);
        }
    }
}
