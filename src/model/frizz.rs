//! The frizz halo of curly hair: stray coils standing out past the shells' outer surface,
//! as natural coily hair shows a broken, fuzzy silhouette (strands that skip a period and
//! stretch out of their coil). They are explicit strands, a few thousand at most, drawn,
//! lit and shadowed by the strand pass like any other.

use super::curly::{CurlyParams, ShellMesh};
use super::random::Rng;
use crate::shared::STRAND_POINTS;
use glam::{Vec3, Vec4};

/// Most strays in one layer.
pub const MAX_STRAYS: u32 = 4000;

/// Shortest local hair height (m) that throws strays: short hair has no halo to speak of.
const MIN_HEIGHT: f32 = 0.004;

/// Strays stand out of the fuller part of a style: where the hair is at least this share
/// of its height (not from the thin edge of a tall style near its hairline).
const MIN_SHARE: f32 = 0.5;

/// A stray: a loose coil from `start` along unit `axis`, `length` metres long, a turn every
/// `pitch` metres from angle `phase`.
struct Coil {
    start: Vec3,
    axis: Vec3,
    length: f32,
    pitch: f32,
    phase: f32,
}

impl Coil {
    /// Appends its STRAND_POINTS points (w = width factor, tapering to the tip), `radius(t)`
    /// from the axis at `t` of the way along.
    fn push(&self, out: &mut Vec<Vec4>, radius: impl Fn(f32) -> f32) {
        let a = self.axis;
        let (bu, bv) = (
            a.any_orthonormal_vector(),
            a.cross(a.any_orthonormal_vector()),
        );
        for j in 0..STRAND_POINTS {
            let t = j as f32 / (STRAND_POINTS - 1) as f32;
            let z = self.length * t;
            let theta = self.phase + std::f32::consts::TAU * z / self.pitch;
            let q = self.start + a * z + (bu * theta.cos() + bv * theta.sin()) * radius(t);
            out.push(q.extend(1.0 - 0.6 * t));
        }
    }
}

/// How many strays a layer of `params` throws over `area_cm2` of hair-bearing scalp.
pub fn stray_count(params: &CurlyParams, area_cm2: f32) -> u32 {
    ((params.frizz * area_cm2).round() as u32).min(MAX_STRAYS)
}

/// `count` strays over the shell mesh: STRAND_POINTS points per stray (w = width factor,
/// tapering to the tip), each a loose, stretched coil that starts inside the hair volume,
/// at 70–90 % of the local height, and stands out 2–10 mm past it, leaning off the shells'
/// offset direction.
pub fn strays(mesh: &ShellMesh, params: &CurlyParams, count: u32, seed: u32) -> Vec<Vec4> {
    let shortest = MIN_HEIGHT.max(MIN_SHARE * params.height / 1000.0);
    let roots: Vec<usize> = (0..mesh.vertices.len())
        .filter(|&k| mesh.vertices[k].position[3] > 0.5 && mesh.vertices[k].normal[3] >= shortest)
        .collect();
    if roots.is_empty() || count == 0 {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(count as usize * STRAND_POINTS as usize);
    for i in 0..count {
        let mut r = Rng::new(seed ^ 0x2f6b_1c3d, i);
        let v = &mesh.vertices[roots[(r.uniform() * roots.len() as f32) as usize % roots.len()]];
        let p = Vec3::from_slice(&v.position[..3]);
        let d = Vec3::from_slice(&v.normal[..3]).normalize_or(Vec3::Y);
        let h = v.normal[3];
        let tu = Vec3::from_slice(&v.tangent[..3]).normalize_or(d.any_orthonormal_vector());
        let tv = d.cross(tu).normalize_or(d.any_orthonormal_vector());
        // The stray leans off the offset direction by up to about 40°.
        let a = std::f32::consts::TAU * r.uniform();
        let lean = 0.85 * r.uniform().sqrt();
        let axis = (d + (tu * a.cos() + tv * a.sin()) * lean).normalize();
        let inside = 0.1 + 0.2 * r.uniform();
        let start = p + d * h * (1.0 - inside);
        let length = inside * h + 0.002 + 0.008 * r.uniform();
        // A stretched coil: wider and longer in pitch than the hair's own.
        let radius = params.coil_radius / 1000.0 * (0.8 + 1.2 * r.uniform());
        let pitch = params.pitch / 1000.0 * (1.5 + 2.0 * r.uniform());
        let phase = std::f32::consts::TAU * r.uniform();
        // The coil opens from the volume outwards.
        let coil = Coil {
            start,
            axis,
            length,
            pitch,
            phase,
        };
        coil.push(&mut out, |t| radius * (0.3 + 0.7 * t));
    }
    out
}

/// Most strays of locs' fuzz in one layer: a loc's surface is all fuzz, so more than a
/// curly halo's.
pub const MAX_LOC_STRAYS: u32 = 16000;

/// Locs' fuzz: `per_cm` stray hairs per centimetre of each spine, at most
/// [`MAX_LOC_STRAYS`] in all, STRAND_POINTS points each (w = width factor). Each starts just inside the loc's
/// surface (`radius` metres from the spine at width scale 1) and stands out of it 2–7 mm
/// as a loose coil, leaning along the loc; a third of them are in the first 4 cm, where a
/// loc's new growth frizzes at the root.
pub fn loc_strays(
    spines: &[super::braids::Spine],
    radius: f32,
    per_cm: f32,
    seed: u32,
) -> Vec<Vec4> {
    let lengths: Vec<f32> = spines
        .iter()
        .map(|s| {
            s.points
                .windows(2)
                .map(|w| w[0].truncate().distance(w[1].truncate()))
                .sum()
        })
        .collect();
    let total_cm: f32 = lengths.iter().sum::<f32>() * 100.0;
    let count = ((per_cm * total_cm).round() as u32).min(MAX_LOC_STRAYS);
    let mut out = Vec::with_capacity(count as usize * STRAND_POINTS as usize);
    if count == 0 {
        return out;
    }
    for i in 0..count {
        let mut r = Rng::new(seed ^ 0x51c3_a7e9, i);
        let k = ((r.uniform() * spines.len() as f32) as usize).min(spines.len() - 1);
        let (s, len) = (&spines[k], lengths[k]);
        if s.points.len() < 2 {
            continue;
        }
        let root = r.uniform() < 0.33;
        let at = if root { len.min(0.04) } else { len } * r.uniform();
        // The spine point and direction at arc length `at`.
        let (mut acc, mut p, mut t, mut w) = (0.0, s.points[0].truncate(), Vec3::NEG_Y, 1.0);
        for seg in s.points.windows(2) {
            let (a, b) = (seg[0].truncate(), seg[1].truncate());
            let d = a.distance(b);
            if acc + d >= at {
                let f = ((at - acc) / d.max(1e-9)).clamp(0.0, 1.0);
                p = a.lerp(b, f);
                t = (b - a).normalize_or(Vec3::NEG_Y);
                w = seg[0].w + (seg[1].w - seg[0].w) * f;
                break;
            }
            acc += d;
        }
        let a = std::f32::consts::TAU * r.uniform();
        let (bu, bv) = (
            t.any_orthonormal_vector(),
            t.cross(t.any_orthonormal_vector()),
        );
        let out_dir = bu * a.cos() + bv * a.sin();
        let start = p + out_dir * (0.85 * radius * w);
        let axis = (out_dir + t * (0.8 * r.uniform() - 0.2)).normalize();
        let length = 0.003 + 0.006 * r.uniform();
        let coil = 0.0006 + 0.0008 * r.uniform();
        let pitch = 0.002 + 0.002 * r.uniform();
        let phase = std::f32::consts::TAU * r.uniform();
        let stray = Coil {
            start,
            axis,
            length,
            pitch,
            phase,
        };
        stray.push(&mut out, |t| coil * t);
    }
    out
}

/// Baby hairs per grid vertex on the front hairline's soft edge.
const EDGES_PER_VERTEX: u32 = 2;

/// Width (m) of one swoop of laid edges across the forehead.
const EDGE_SECTION_M: f32 = 0.012;

/// Laid edges ("baby hairs"): short, fine hairs at the front hairline, smoothed flat onto
/// the skin of the forehead and temples in S-shaped swirls, STRAND_POINTS points each (w =
/// width factor). They grow from the grid vertices on the hairline's soft edge (mask 0.2 to
/// 0.7) in the front third of the scalp, run out of the hair towards the face, and follow
/// the head's curve.
pub fn edges(mesh: &ShellMesh, seed: u32) -> Vec<Vec4> {
    let mut out = Vec::new();
    for (k, v) in mesh.vertices.iter().enumerate() {
        let uv = &mesh.texcoords[k].st;
        let mask = v.position[3];
        if !(0.2..=0.7).contains(&mask) || uv[2] > 0.33 {
            continue;
        }
        let p = Vec3::from_slice(&v.position[..3]);
        let n = Vec3::from_slice(&v.normal[..3]).normalize_or(Vec3::Y);
        // Towards the face: against the scalp's u, which runs from the forehead back.
        let out_dir = -Vec3::from_slice(&v.tangent[..3]).normalize_or(Vec3::Z);
        let side = n.cross(out_dir).normalize_or(Vec3::X);
        // Edges are laid in swoops, each a section about 12 mm wide across the forehead
        // whose hairs all follow one brushed S-curve (they are combed and set together),
        // not each its own way.
        let section = (p.x / EDGE_SECTION_M).floor() as i32;
        let mut rs = Rng::new(seed ^ 0x3c6e_f372, section as u32);
        let s_waves = 0.6 + 0.6 * rs.uniform();
        let s_phase = std::f32::consts::TAU * rs.uniform();
        let s_lean = (rs.uniform() - 0.5) * 0.9;
        let s_swirl = 0.002 + 0.002 * rs.uniform();
        for h in 0..EDGES_PER_VERTEX {
            let mut r = Rng::new(seed ^ 0x6a09_e667, k as u32 * EDGES_PER_VERTEX + h);
            let root = p + side * 0.002 * (r.uniform() - 0.5);
            let length = 0.006 + 0.008 * r.uniform();
            let swirl = s_swirl * (0.8 + 0.4 * r.uniform());
            let waves = s_waves * (0.9 + 0.2 * r.uniform());
            let phase = s_phase + 0.3 * (r.uniform() - 0.5);
            let lean = s_lean + 0.15 * (r.uniform() - 0.5);
            let dir = (out_dir + side * lean).normalize();
            let across = n.cross(dir).normalize_or(side);
            for j in 0..STRAND_POINTS {
                let t = j as f32 / (STRAND_POINTS - 1) as f32;
                let s = length * t;
                let wave =
                    swirl * ((std::f32::consts::TAU * waves * t + phase).sin() - phase.sin());
                // On the skin: lifted a strand's width, bent down with a 9 cm head's curve.
                let drop = 0.0003 - s * s / (2.0 * 0.09);
                let q = root + dir * s + across * wave + n * drop;
                out.push(q.extend(1.0 - 0.7 * t));
            }
        }
    }
    out
}
