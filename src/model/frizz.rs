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
        let (bu, bv) = (
            axis.any_orthonormal_vector(),
            axis.cross(axis.any_orthonormal_vector()),
        );
        for j in 0..STRAND_POINTS {
            let t = j as f32 / (STRAND_POINTS - 1) as f32;
            let z = length * t;
            let theta = phase + std::f32::consts::TAU * z / pitch;
            // The coil opens from the volume outwards.
            let rr = radius * (0.3 + 0.7 * t);
            let q = start + axis * z + (bu * theta.cos() + bv * theta.sin()) * rr;
            out.push(q.extend(1.0 - 0.6 * t));
        }
    }
    out
}
