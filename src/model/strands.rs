//! Strand expansion data, shared with `glsl/straight/expand.comp`, and its exact CPU
//! reference. The GPU does the real work; this twin exists so tests can check it.

use super::control_hairs::ControlHair;
use super::random::Rng;
use super::scalp::Scalp;
use super::smoothstep;
use crate::shared::{CONTROL_NEIGHBOURS, CONTROL_POINTS, STRAND_POINTS};
use glam::{Vec2, Vec3, Vec4};

/// Push constants of the expansion pass (std430 layout, 48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ExpandParams {
    /// Strands to grow.
    pub strand_count: u32,
    /// Strands per control hair.
    pub copies: u32,
    /// Control hairs.
    pub control_count: u32,
    /// Seed of all per-strand variation.
    pub seed: u32,
    /// Radius (m) over which a control hair's shape reaches its neighbours' strands.
    pub blend_radius: f32,
    /// Relative length variation, e.g. 0.08 for ±8 %.
    pub length_jitter: f32,
    /// Looseness at the tips (m).
    pub frizz: f32,
    /// Strand parameter where the tip taper begins.
    pub taper_start: f32,
    /// Entries in the edit buffer.
    pub edit_count: u32,
    /// Padding to 16 bytes.
    pub pad: [u32; 3],
}

/// One control hair as the GPU reads it (std430, 64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GpuControl {
    /// Root u, v and jitter extents in u and v.
    pub root_uv: [f32; 4],
    /// Length (m), then unused.
    pub info: [f32; 4],
    /// Nearest other control hairs (-1: none).
    pub neighbours: [i32; CONTROL_NEIGHBOURS as usize],
}

/// A stray-strand move (paper §3.2): one control point of one strand, displaced (32 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct StrandEdit {
    /// Strand index.
    pub strand: u32,
    /// Control point index, 1..CONTROL_POINTS-1 (the root cannot move).
    pub point: u32,
    /// Padding.
    pub pad: [u32; 2],
    /// Offset in metres (xyz).
    pub offset: [f32; 4],
}

/// Everything the expansion pass reads, as uploaded.
#[derive(Debug, Clone, Default)]
pub struct ExpandInputs {
    /// Push constants.
    pub params: ExpandParams,
    /// Control hairs.
    pub controls: Vec<GpuControl>,
    /// Control points, CONTROL_POINTS per control hair, xyz + unused w.
    pub points: Vec<[f32; 4]>,
    /// One bit per strand: set means deleted.
    pub deleted: Vec<u32>,
    /// Point moves.
    pub edits: Vec<StrandEdit>,
}

impl ExpandInputs {
    /// Packs control hairs and edits for upload.
    pub fn new(
        params: ExpandParams,
        hairs: &[ControlHair],
        deleted: &[u32],
        edits: &[StrandEdit],
    ) -> Self {
        let controls = hairs
            .iter()
            .map(|h| GpuControl {
                root_uv: [h.root_uv.x, h.root_uv.y, h.jitter_uv.x, h.jitter_uv.y],
                info: [h.length, 0.0, 0.0, 0.0],
                neighbours: h.neighbours,
            })
            .collect();
        let points = hairs
            .iter()
            .flat_map(|h| h.points.iter().map(|p| [p.x, p.y, p.z, 0.0]))
            .collect();
        let mut mask = vec![0u32; (params.strand_count as usize).div_ceil(32).max(1)];
        for &s in deleted {
            if s < params.strand_count {
                mask[(s / 32) as usize] |= 1 << (s % 32);
            }
        }
        ExpandInputs {
            params: ExpandParams {
                edit_count: edits.len() as u32,
                ..params
            },
            controls,
            points,
            deleted: mask,
            edits: edits.to_vec(),
        }
    }

    fn point(&self, hair: usize, j: usize) -> Vec3 {
        Vec4::from(self.points[hair * CONTROL_POINTS as usize + j]).truncate()
    }

    /// The CPU twin of `expand.comp` for strand `s`: STRAND_POINTS points, xyz and taper
    /// in w (w < 0: deleted).
    // Long: mirrors `glsl/straight/expand.comp` step by step, so the two can be read
    // side by side.
    pub fn expand(&self, scalp: &Scalp, s: u32) -> Vec<Vec4> {
        let p = &self.params;
        let cp = CONTROL_POINTS as usize;
        let c = (s / p.copies.max(1)).min(p.control_count - 1) as usize;
        let ctrl = &self.controls[c];
        let mut rng = Rng::new(p.seed, s);
        // Root: jittered in the control hair's disc, kept inside the hairline.
        let base = Vec2::new(ctrl.root_uv[0], ctrl.root_uv[1]);
        let extent = Vec2::new(ctrl.root_uv[2], ctrl.root_uv[3]);
        let mut uv = base;
        for _ in 0..4 {
            let angle = 6.283_185_5 * rng.uniform();
            let radius = rng.uniform().sqrt();
            let cand = (base + Vec2::new(angle.cos(), angle.sin()) * radius * extent)
                .clamp(Vec2::ZERO, Vec2::ONE);
            if scalp.lookup(cand).position_mask[3] > 0.5 {
                uv = cand;
                break;
            }
        }
        let root = Vec4::from(scalp.lookup(uv).position_mask).truncate();
        // Daldegan-style blend of the nearby control hairs' shapes.
        let mut shape = vec![Vec3::ZERO; cp];
        let mut wsum = 0.0f32;
        let mut length = 0.0f32;
        for n in 0..=CONTROL_NEIGHBOURS as usize {
            let idx = if n == 0 {
                c as i32
            } else {
                ctrl.neighbours[n - 1]
            };
            if idx < 0 {
                continue;
            }
            let idx = idx as usize;
            let r0 = self.point(idx, 0);
            let q = (root.distance(r0) / p.blend_radius).min(1.0);
            let mut w = (1.0 - q * q) * (1.0 - q * q);
            if n == 0 {
                w += 1e-3;
            }
            if w <= 0.0 {
                continue;
            }
            for (j, sj) in shape.iter_mut().enumerate() {
                *sj += (self.point(idx, j) - r0) * w;
            }
            length += self.controls[idx].info[0] * w;
            wsum += w;
        }
        let frizz = Vec3::new(
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
        ) * (2.0 * p.frizz);
        let length = length / wsum * (1.0 + p.length_jitter * (2.0 * rng.uniform() - 1.0));
        let mut curve: Vec<Vec3> = (0..cp)
            .map(|j| {
                let t = j as f32 / (cp - 1) as f32;
                root + shape[j] / wsum + frizz * (t * t)
            })
            .collect();
        for e in &self.edits[..p.edit_count as usize] {
            if e.strand == s {
                let off = Vec4::from(e.offset).truncate();
                for (j, cj) in curve.iter_mut().enumerate().skip(1) {
                    let d = (j as f32 - e.point as f32).abs();
                    let w = (1.0 - d / 2.0).max(0.0);
                    *cj += off * (w * w);
                }
            }
        }
        // Catmull-Rom resampling, then every segment set to length / (STRAND_POINTS - 1).
        let sp = STRAND_POINTS as usize;
        let at = |i: i32| curve[i.clamp(0, cp as i32 - 1) as usize];
        let sample = |t: f32| {
            let x = t * (cp - 1) as f32;
            let i = (x.floor() as i32).min(cp as i32 - 2);
            let f = x - i as f32;
            let (p0, p1, p2, p3) = (at(i - 1), at(i), at(i + 1), at(i + 2));
            0.5 * (2.0 * p1
                + (p2 - p0) * f
                + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * (f * f)
                + (3.0 * p1 - p0 - 3.0 * p2 + p3) * (f * f * f))
        };
        let seg = length / (sp - 1) as f32;
        let deleted = self.deleted[(s / 32) as usize] & (1 << (s % 32)) != 0;
        let mut out = Vec::with_capacity(sp);
        let mut prev_sample = sample(0.0);
        let mut pos = root;
        let mut dir = Vec3::NEG_Y;
        for j in 0..sp {
            let t = j as f32 / (sp - 1) as f32;
            if j > 0 {
                let cur = sample(t);
                let d = cur - prev_sample;
                if d.length() > 1e-9 {
                    dir = d.normalize();
                }
                pos += dir * seg;
                prev_sample = cur;
            }
            let taper = 1.0 - 0.85 * smoothstep(p.taper_start, 1.0, t);
            out.push(pos.extend(if deleted { -1.0 } else { taper }));
        }
        out
    }
}
