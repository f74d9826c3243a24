//! Pass: braid and twist wisps extruded on the GPU (`glsl/braids/extrude/extrude.comp`).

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

#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
struct Record {
    first_point: u32,
    point_count: u32,
    first_sample: u32,
    sample_count: u32,
    hint: [f32; 4],
}

/// Bytes of an extruded vertex: position + arc length, normal + ring position, tangent +
/// wisp (three `vec4`).
pub const BRAID_VERTEX_BYTES: u32 = 48;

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

/// The extrusion pipelines: the wisps, one specialized to each of their meshes
/// (BRAID_RING, BRAID_RING_SMALL or BRAID_RING_TINY vertices a ring), and the tubes.
pub struct BraidExtrudePass {
    wisps: [(u32, Pipeline); 3],
    tubes: Pipeline,
}

/// Spines in, wisp vertices and indices out.
pub struct BraidBuffers {
    /// The extrusion's inputs: spine points and braid records (`None` for
    /// [`BraidBuffers::small`], which its wisps' dispatch writes).
    inputs: Option<(Buffer, Buffer)>,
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
    params: ExtrudeParams,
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
        let Packed {
            points,
            records,
            samples,
            rings,
            widest,
        } = packed;
        let vertex_count = *samples as u64 * curve.wisps as u64 * ring as u64;
        // The extrusion binds both outputs whole: each must fit one storage buffer.
        let limit = gpu.limits.max_storage_buffer_range as u64;
        let largest = vertex_count * BRAID_VERTEX_BYTES as u64;
        if largest > limit {
            return Err(crate::error::Error::Input(format!(
                "braids: {} braids of {} wisps need {} MB of wisp vertices, more than this \
                 device's largest storage buffer ({} MB); use fewer rows or columns, or \
                 shorter or wider braids",
                records.len(),
                curve.wisps,
                largest.div_ceil(1 << 20),
                limit >> 20
            )));
        }
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        let triangles = records
            .iter()
            .map(|r| (r.sample_count as u64 - 1) * curve.wisps as u64 * ring as u64 * 2)
            .sum();
        let coarse = coarse
            .iter()
            .map(|&(along, around)| {
                let indices = coarse_indices(records, curve.wisps, ring, (along, around));
                let buffer = Buffer::with_data(
                    gpu,
                    "braid indices (coarse)",
                    &indices,
                    vk::BufferUsageFlags::INDEX_BUFFER,
                )?;
                Ok(((along, around), buffer, indices.len() as u32))
            })
            .collect::<Result<Vec<_>>>()?;
        // The wisps' triangles: written by the extrusion for its eight-sided rings (tests and
        // `afrohair export` read them back), from here once for the smaller rings, whose
        // dispatch writes only their vertices.
        let (indices, index_count) = match ring {
            BRAID_RING => (
                Buffer::new(
                    gpu,
                    "braid indices",
                    vertex_count * 6 * 4,
                    storage
                        | vk::BufferUsageFlags::INDEX_BUFFER
                        | vk::BufferUsageFlags::TRANSFER_SRC,
                    MemoryLocation::GpuOnly,
                )?,
                (vertex_count * 6) as u32,
            ),
            _ => {
                let full = coarse_indices(records, curve.wisps, ring, (1, 1));
                let usage = vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::TRANSFER_SRC;
                let buffer = Buffer::with_data(gpu, "braid indices, fewer sides", &full, usage)?;
                (buffer, full.len() as u32)
            }
        };
        Ok(BraidBuffers {
            coarse,
            tube: None,
            small: None,
            ring,
            set: BRAID_SET_FULL,
            ribbons: Vec::new(),
            vertex_texels: None,
            wisp_width_m: 2.0 * curve.wisp_radius * widest,
            ring_m: curve.period() / rings,
            two_ring_error_m: chord_error_m(curve, *rings, 2),
            inputs: match ring {
                BRAID_RING => Some((
                    Buffer::with_data(gpu, "braid spines", points, storage)?,
                    Buffer::with_data(gpu, "braid records", records, storage)?,
                )),
                _ => None,
            },
            vertices: Buffer::new(
                gpu,
                "braid vertices",
                vertex_count * BRAID_VERTEX_BYTES as u64,
                storage
                    | vk::BufferUsageFlags::VERTEX_BUFFER
                    | vk::BufferUsageFlags::UNIFORM_TEXEL_BUFFER
                    | vk::BufferUsageFlags::TRANSFER_SRC,
                MemoryLocation::GpuOnly,
            )?,
            indices,
            index_count,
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

/// The coarser meshes: (one ring in this many along a wisp, one vertex in this many around
/// it), each what [`BraidBuffers::pick`] can ask for: every second ring (by pixel size, or
/// lod 1), and every third with four sides of eight (lod 2). Four sides of eight show no
/// facets on a wisp a pixel or two across.
const COARSE: [(u32, u32); 2] = [(2, 1), (3, 2)];

/// The smaller rings' coarser mesh: every second ring (they are drawn at lod 0 and 1 only).
const SMALL_COARSE: [(u32, u32); 1] = [(2, 1)];

/// Widest (px, or a light map's cells of two texels) a wisp is drawn with BRAID_RING_SMALL
/// sides. Up to 10–12 px across, six sides look as eight do (FLIP 0.002–0.006 for cornrows,
/// twists and Fulani braids at 640×360, what a 0.05° turn of the camera changes); close
/// up, twenty pixels and more across, their facets show in the wisps' sheen.
pub const SMALL_RING_PIXELS: f32 = 12.0;

/// Widest (px, or a light map's cells of two texels) a wisp is drawn with BRAID_RING_TINY
/// sides: up to 7 px across (the widest wisps of cornrows, flat-twists and locs at
/// 640×360) a square wisp, as wide on average, turns no lumpier than the braid's own
/// stitches (FLIP 0.002–0.015 against eight sides).
pub const TINY_RING_PIXELS: f32 = 7.0;

/// Widest (a light map's cells of two texels) a wisp is drawn into the light's maps as a
/// ribbon facing the light: box braids at 640×360 (1.9 cells; FLIP 0.003–0.005 against
/// four sides, front, side and back), locs and the loc updo (3.5; 0.001–0.005) and flat
/// twists (2.6; 0.001–0.004) there, and close up at 1920×1080 knotless braids (3.1;
/// 0.004), the braided ponytail (3.1; 0.002), senegalese twists (3.3; 0.005) and cornrows
/// with tails (3.5; 0.003), where specks of sheen and a shadow's edge move. Wider, its four
/// sides' self-shadowing shows: jumbo braids at 3.8 cells 0.007, box braids close up at
/// 1920×1080 (3.8) 0.008.
pub const RIBBON_CELLS: f32 = 3.6;

/// Whether wisps up to `wisp_width_m` across are drawn with `ring` sides where a pixel (or
/// a light map's cell of two texels) spans `pixel_m` metres at the hair.
fn uses_rings(ring: u32, wisp_width_m: f32, pixel_m: f32) -> bool {
    let widest = match ring {
        BRAID_RING_TINY => TINY_RING_PIXELS,
        _ => SMALL_RING_PIXELS,
    };
    wisp_width_m <= widest * pixel_m
}

/// What each level of detail keeps at most: (one ring in `along`, one vertex in `around`).
const LEVELS: [(u32, u32); 3] = [(1, 1), (2, 1), (3, 2)];

/// Rings per pixel (or light-map cell) kept along a wisp: closer rings than this make no
/// difference to a pixel's coverage or shading.
const RINGS_PER_PIXEL: f32 = 1.0;

/// How far (m) a wisp drawn over one ring in `along` of `rings` a period strays from its
/// true surface, at most: its centre's distance from the chord between two kept rings,
/// plus what a tube of the wisp's radius loses on the outside of the bend (w(1 − cos(Δφ/2))
/// for a turn of Δφ between the kept rings). Measured over one period of the curve.
pub fn chord_error_m(curve: &CurveParams, rings: f32, along: u32) -> f32 {
    const STARTS: u32 = 64;
    const STEPS: u32 = 16;
    let chord = std::f32::consts::TAU * along as f32 / rings;
    let tangent = |t: f32| (curve.centre_at(t + 1e-3) - curve.centre_at(t - 1e-3)).normalize();
    (0..STARTS)
        .map(|i| {
            let t0 = std::f32::consts::TAU * i as f32 / STARTS as f32;
            let (a, b) = (curve.centre_at(t0), curve.centre_at(t0 + chord));
            let line = (b - a).normalize_or_zero();
            let off = (1..STEPS)
                .map(|s| {
                    let v = curve.centre_at(t0 + chord * s as f32 / STEPS as f32) - a;
                    (v - line * v.dot(line)).length()
                })
                .fold(0.0, f32::max);
            let turn = tangent(t0).dot(tangent(t0 + chord)).clamp(-1.0, 1.0).acos();
            off + curve.wisp_radius * (1.0 - (0.5 * turn).cos())
        })
        .fold(0.0, f32::max)
}

/// The most rings a full-detail frame leaves out for the pixel size: one in two. Beyond
/// that the facets' highlights turn the braids grainy and light (at 320×240).
const MAX_ALONG_BY_SIZE: u32 = 2;

/// The coarsest level's tubes: every ring, four sides.
const TUBE_COARSE: [(u32, u32); 1] = [(1, 2)];

/// Rings per period of the control curve along a tube.
const TUBE_RINGS_PER_PERIOD: f32 = 3.0;

/// A tube's radius, as a fraction of the braid's (control-curve radius plus wisp radius):
/// the wisps do not fill their envelope.
const TUBE_RADIUS: f32 = 0.85;

/// Triangles over the extruded vertices that skip rings: one in `along` along each wisp
/// (always its last), one vertex in `around` about it. The vertex layout is the
/// extrusion's: per braid, per wisp, `sample_count` rings of `ring` vertices. Wound
/// as the extrusion winds its own: counter-clockwise seen from outside.
fn coarse_indices(
    records: &[Record],
    wisps: u32,
    ring: u32,
    (along, around): (u32, u32),
) -> Vec<u32> {
    let mut out = Vec::new();
    for r in records {
        let n = r.sample_count;
        if n < 2 {
            continue;
        }
        let kept = kept_rings(n, along);
        for w in 0..wisps {
            let base = (r.first_sample * wisps + w * n) * ring;
            for pair in kept.windows(2) {
                let (a, b) = (base + pair[0] * ring, base + pair[1] * ring);
                for j in (0..ring).step_by(around as usize) {
                    let k = (j + around) % ring;
                    out.extend_from_slice(&[a + j, a + k, b + j, a + k, b + k, b + j]);
                }
            }
        }
    }
    out
}

/// The rings of a wisp of `n` kept by one in `along`: every `along`-th, and the last.
fn kept_rings(n: u32, along: u32) -> Vec<u32> {
    let mut kept: Vec<u32> = (0..n).step_by(along as usize).collect();
    if kept.last() != Some(&(n - 1)) {
        kept.push(n - 1);
    }
    kept
}

/// The light's ribbons over the four-sided wisps' rings that one ring in `along` keeps.
pub struct Ribbons {
    /// One ring in this many kept.
    pub along: u32,
    /// Their triangles, two a segment (read as storage by the splat too).
    pub indices: Buffer,
    /// Index count.
    pub count: u32,
    /// Runs of consecutive segments along one wisp (first segment, count), at most
    /// SPLAT_RUN each: what one invocation of the splat walks.
    pub runs: Buffer,
    /// How many runs.
    pub run_count: u32,
}

impl Ribbons {
    fn new(gpu: &Gpu, records: &[Record], wisps: u32, along: u32) -> Result<Ribbons> {
        let (indices, runs) = ribbon_indices(records, wisps, along);
        let usage = vk::BufferUsageFlags::INDEX_BUFFER | vk::BufferUsageFlags::STORAGE_BUFFER;
        let storage = vk::BufferUsageFlags::STORAGE_BUFFER;
        Ok(Ribbons {
            along,
            indices: Buffer::with_data(gpu, "braid light ribbons", &indices, usage)?,
            count: indices.len() as u32,
            // A buffer holds at least one run, so that it can be bound.
            runs: Buffer::with_data(gpu, "braid ribbon runs", &runs_or_empty(&runs), storage)?,
            run_count: runs.len() as u32,
        })
    }
}

/// `runs`, or one empty run where there are none.
fn runs_or_empty(runs: &[[u32; 2]]) -> Vec<[u32; 2]> {
    match runs.is_empty() {
        true => vec![[0, 0]],
        false => runs.to_vec(),
    }
}

/// The light's ribbons over the extruded rings: per braid, per wisp, one quad between
/// every `along`-th ring (and the last), over vertices 2r and 2r + 1 on ring r of all;
/// and the runs of at most SPLAT_RUN of those segments along each wisp.
fn ribbon_indices(records: &[Record], wisps: u32, along: u32) -> (Vec<u32>, Vec<[u32; 2]>) {
    let (mut out, mut runs) = (Vec::new(), Vec::new());
    for r in records.iter().filter(|r| r.sample_count >= 2) {
        let (n, kept) = (r.sample_count, kept_rings(r.sample_count, along));
        for w in 0..wisps {
            let first = r.first_sample * wisps + w * n;
            let first_segment = (out.len() / 6) as u32;
            for pair in kept.windows(2) {
                let (a, b) = (2 * (first + pair[0]), 2 * (first + pair[1]));
                out.extend_from_slice(&[a, a + 1, b, a + 1, b + 1, b]);
            }
            let segments = (kept.len() - 1) as u32;
            for start in (0..segments).step_by(SPLAT_RUN as usize) {
                runs.push([first_segment + start, SPLAT_RUN.min(segments - start)]);
            }
        }
    }
    (out, runs)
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
        let wisps = |set| -> Result<(u32, Pipeline)> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::braids::{CurveKind, EndStyle};

    fn curve(kind: CurveKind, r: f32, k: f32, f: f32, w: f32) -> CurveParams {
        CurveParams {
            kind,
            r,
            k,
            f,
            wisps: 2,
            wisp_radius: w,
            taper_start: 0.9,
            end: EndStyle::Tapered,
        }
    }

    #[test]
    fn coarse_indices_close_rings_of_any_size_and_keep_each_wisps_last_ring() {
        // Two braids (5 and 4 samples) of two wisps, six vertices a ring.
        let record = |first_sample, sample_count| Record {
            first_sample,
            sample_count,
            ..Default::default()
        };
        let records = [record(0, 5), record(5, 4)];
        let (wisps, ring) = (2u32, 6u32);
        let vertices = 9 * wisps * ring;
        let full = coarse_indices(&records, wisps, ring, (1, 1));
        // (samples − 1) quads a side, two triangles each.
        assert_eq!(full.len() as u32, (4 + 3) * wisps * ring * 6);
        assert!(full.iter().all(|&k| k < vertices));
        // Each ring's last quad joins its last vertex back to its first.
        assert_eq!(&full[(ring as usize - 1) * 6..][..2], &[ring - 1, 0]);
        // Every second ring, and the last: rings 0, 2, 4 of the first braid, 0, 2, 3 of
        // the second (its last ring, 3, kept though odd).
        let half = coarse_indices(&records, wisps, ring, (2, 1));
        assert_eq!(half.len() as u32, (2 + 2) * wisps * ring * 6);
        let second_braid_wisp0 = 5 * wisps * ring;
        assert!(half.contains(&(second_braid_wisp0 + 3 * ring)));
        assert!(!half.contains(&(second_braid_wisp0 + ring)));
        // One vertex in two around: three sides of six.
        let sides = coarse_indices(&records, wisps, ring, (1, 2));
        assert_eq!(sides.len(), full.len() / 2);
        assert!(sides.iter().all(|&k| k % 2 == 0));
    }

    #[test]
    fn a_helix_loses_what_its_chords_cut_off() {
        // A twist's centre is a helix: radius of bend ρ = (r² + k²)/r, turning by
        // Δθ r/√(r² + k²) per chord of Δθ; centre and tube together lose
        // (ρ + w)(1 − cos(Δφ/2)). twists: r 2.75, k 1.76, w 2.97 mm, two of 14 rings.
        let c = curve(CurveKind::Twist, 2.75e-3, 1.76e-3, 1.0, 2.97e-3);
        let (r, k, w) = (c.r, c.k, c.wisp_radius);
        let rho = (r * r + k * k) / r;
        let turn = std::f32::consts::TAU * 2.0 / 14.0 * r / (r * r + k * k).sqrt();
        let expected = (rho + w) * (1.0 - (0.5 * turn).cos());
        let got = chord_error_m(&c, 14.0, 2);
        assert!(
            (got - expected).abs() < 0.03 * expected,
            "{got} against {expected}"
        );
        assert!(
            chord_error_m(&c, 14.0, 1) < 0.3 * got,
            "every ring strays far less"
        );
        // No winding, no error.
        let straight = curve(CurveKind::Twist, 0.0, 1e-3, 1.0, 3e-3);
        assert!(chord_error_m(&straight, 14.0, 2) < 1e-6);
    }

    #[test]
    fn a_braid_bends_harder_than_a_twist_of_its_radius() {
        // Eq. (3)'s figure-eight turns twice as fast across the braid.
        let twist = curve(CurveKind::Twist, 6e-3, 2.4e-3, 2.0, 4.8e-3);
        let braid = curve(CurveKind::Braid, 6e-3, 2.4e-3, 2.0, 4.8e-3);
        assert!(chord_error_m(&braid, 14.0, 2) > 2.0 * chord_error_m(&twist, 14.0, 2));
    }
}
