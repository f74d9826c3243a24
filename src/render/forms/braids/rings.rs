//! The braids' extrusion rings: the coarser meshes over the same vertices (one ring in a few,
//! fewer sides), the smaller rings for narrow wisps, the tubes of the coarsest level, the
//! ribbons of the light's maps, and which of them a view draws.

use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::model::braids::CurveParams;
use crate::shared::*;
use ash::vk;

/// One braid as the extrusion reads it: its spine's points and its samples (rings) in
/// the packed lists, and a hint of its shape.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct Record {
    pub(super) first_point: u32,
    pub(super) point_count: u32,
    pub(super) first_sample: u32,
    pub(super) sample_count: u32,
    pub(super) hint: [f32; 4],
}

/// The coarser meshes: (one ring in this many along a wisp, one vertex in this many around
/// it), each what [`BraidBuffers::pick`] can ask for: every second ring (by pixel size, or
/// lod 1), and every third with four sides of eight (lod 2). Four sides of eight show no
/// facets on a wisp a pixel or two across.
pub(super) const COARSE: [(u32, u32); 2] = [(2, 1), (3, 2)];

/// The smaller rings' coarser mesh: every second ring (they are drawn at lod 0 and 1 only).
pub(super) const SMALL_COARSE: [(u32, u32); 1] = [(2, 1)];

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
pub(super) fn uses_rings(ring: u32, wisp_width_m: f32, pixel_m: f32) -> bool {
    let widest = match ring {
        BRAID_RING_TINY => TINY_RING_PIXELS,
        _ => SMALL_RING_PIXELS,
    };
    wisp_width_m <= widest * pixel_m
}

/// What each level of detail keeps at most: (one ring in `along`, one vertex in `around`).
pub(super) const LEVELS: [(u32, u32); 3] = [(1, 1), (2, 1), (3, 2)];

/// Rings per pixel (or light-map cell) kept along a wisp: closer rings than this make no
/// difference to a pixel's coverage or shading.
pub(super) const RINGS_PER_PIXEL: f32 = 1.0;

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
pub(super) const MAX_ALONG_BY_SIZE: u32 = 2;

/// The coarsest level's tubes: every ring, four sides.
pub(super) const TUBE_COARSE: [(u32, u32); 1] = [(1, 2)];

/// Rings per period of the control curve along a tube.
pub(super) const TUBE_RINGS_PER_PERIOD: f32 = 3.0;

/// A tube's radius, as a fraction of the braid's (control-curve radius plus wisp radius):
/// the wisps do not fill their envelope.
pub(super) const TUBE_RADIUS: f32 = 0.85;

/// Triangles over the extruded vertices that skip rings: one in `along` along each wisp
/// (always its last), one vertex in `around` about it. The vertex layout is the
/// extrusion's: per braid, per wisp, `sample_count` rings of `ring` vertices. Wound
/// as the extrusion winds its own: counter-clockwise seen from outside.
pub(super) fn coarse_indices(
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
    pub(super) fn new(gpu: &Gpu, records: &[Record], wisps: u32, along: u32) -> Result<Ribbons> {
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
