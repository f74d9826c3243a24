//! Control hairs of a straightened style (paper §3.2): roots spread over the scalp, each a
//! smooth curve combed from its root, falling under gravity and clearing the head.

use super::body::Body;
use super::scalp::Scalp;
use super::smoothstep;
use crate::shared::{CONTROL_NEIGHBOURS, CONTROL_POINTS};
use glam::{Vec2, Vec3};

/// How the control hairs are grown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombParams {
    /// Number of control hairs (the paper's example has 68).
    pub count: u32,
    /// Hair length in metres.
    pub length: f32,
    /// Scalp v of the side parting (0.5 is a centre parting).
    pub part: f32,
    /// How much the roots stand off the scalp before the hair falls, 0..1.
    pub lift: f32,
    /// Pull of gravity against the hair's stiffness, 0..1.
    pub gravity: f32,
}

impl Default for CombParams {
    fn default() -> Self {
        CombParams {
            count: 68,
            length: 0.21,
            part: 0.38,
            lift: 0.12,
            gravity: 0.45,
        }
    }
}

/// One control hair.
#[derive(Debug, Clone)]
pub struct ControlHair {
    /// Root in scalp coordinates.
    pub root_uv: Vec2,
    /// Half-extent in (u, v) of the disc that this hair's copies are rooted in.
    pub jitter_uv: Vec2,
    /// The curve, root first.
    pub points: Vec<Vec3>,
    /// Arc length in metres.
    pub length: f32,
    /// Indices of the nearest other control hairs, nearest first (-1: none).
    pub neighbours: [i32; CONTROL_NEIGHBOURS as usize],
}

/// Spreads `count` roots evenly over the hair-bearing scalp by farthest-point sampling.
pub fn spread_roots(scalp: &Scalp, count: usize) -> Vec<Vec2> {
    const GRID: usize = 96;
    let mut candidates = Vec::new();
    for j in 0..GRID {
        for i in 0..GRID {
            let uv = Vec2::new(
                (i as f32 + 0.5) / GRID as f32,
                (j as f32 + 0.5) / GRID as f32,
            );
            let s = scalp.sample(uv);
            if s.mask > 0.9 {
                candidates.push((uv, s.position));
            }
        }
    }
    if candidates.is_empty() || count == 0 {
        return Vec::new();
    }
    let crown = Vec2::new(0.35, 0.5);
    let first = (0..candidates.len())
        .min_by(|&a, &b| {
            (candidates[a].0 - crown)
                .length()
                .total_cmp(&(candidates[b].0 - crown).length())
        })
        .unwrap();
    let mut chosen = vec![first];
    let mut dist: Vec<f32> = candidates
        .iter()
        .map(|c| c.1.distance(candidates[first].1))
        .collect();
    while chosen.len() < count.min(candidates.len()) {
        let next = (0..dist.len())
            .max_by(|&a, &b| dist[a].total_cmp(&dist[b]))
            .unwrap();
        chosen.push(next);
        for (d, c) in dist.iter_mut().zip(&candidates) {
            *d = d.min(c.1.distance(candidates[next].1));
        }
    }
    chosen.into_iter().map(|i| candidates[i].0).collect()
}

/// Grows a combed, falling curve of [`CONTROL_POINTS`] points from a root.
pub fn comb(head: &dyn Body, scalp: &Scalp, uv: Vec2, params: &CombParams) -> Vec<Vec3> {
    let s = scalp.sample(uv);
    let side = if uv.y >= params.part { 1.0 } else { -1.0 };
    // Near the parting the hair is combed sideways; further back, towards the nape.
    let sideways = 1.0 - smoothstep(0.25, 0.65, uv.x);
    let comb = (s.tangent_u * (0.4 + uv.x) + s.tangent_v * side * sideways * 1.2).normalize();
    let mut dir = (s.normal * params.lift + comb).normalize();
    // Hair rooted higher lies over hair rooted lower.
    let layer = smoothstep(-0.06, 0.09, s.position.y);
    let margin = 0.002 + 0.010 * layer;
    let n = CONTROL_POINTS as usize;
    let seg = params.length / (n - 1) as f32;
    let mut points = vec![s.position];
    for j in 1..n {
        let t = j as f32 / (n - 1) as f32;
        dir = (dir + Vec3::NEG_Y * params.gravity * (0.35 + 0.65 * t)).normalize();
        let prev = points[j - 1];
        let ramp = smoothstep(0.0, 3.0, j as f32);
        let mut p = head.push_out(prev + dir * seg, margin * ramp);
        dir = (p - prev).normalize_or(dir);
        p = prev + dir * seg;
        points.push(p);
    }
    // Relax kinks left by the collisions, keep clear of the head, then restore the length.
    for _ in 0..3 {
        let copy = points.clone();
        for j in 2..n - 1 {
            points[j] = copy[j] * 0.5 + (copy[j - 1] + copy[j + 1]) * 0.25;
        }
        for (j, p) in points.iter_mut().enumerate().skip(2) {
            *p = head.push_out(*p, margin * smoothstep(0.0, 3.0, j as f32));
        }
    }
    for j in 1..n {
        let margin_j = margin * smoothstep(0.0, 3.0, j as f32);
        let prev = points[j - 1];
        let mut p = points[j];
        for _ in 0..3 {
            let dir = (head.push_out(p, margin_j) - prev).normalize_or(Vec3::NEG_Y);
            p = prev + dir * seg;
        }
        points[j] = p;
    }
    points
}

/// The paper's control hairs for a straightened style.
pub fn generate(head: &dyn Body, scalp: &Scalp, params: &CombParams) -> Vec<ControlHair> {
    let roots = spread_roots(scalp, params.count as usize);
    assemble(scalp, &roots, |_, uv| {
        (comb(head, scalp, uv, params), params.length)
    })
}

/// A control hair given by hand, as the paper's authors designed styles: its root in scalp
/// coordinates and the points of its curve after the root, as offsets from the root
/// (metres, head axes).
#[derive(Debug, Clone, PartialEq)]
pub struct ExplicitControl {
    /// Root in scalp coordinates.
    pub root_uv: Vec2,
    /// The curve's points after the root, relative to the root.
    pub offsets: Vec<Vec3>,
}

/// Control hairs from explicit curves, each resampled to [`CONTROL_POINTS`] points evenly
/// spaced along its length.
pub fn explicit(scalp: &Scalp, controls: &[ExplicitControl]) -> Vec<ControlHair> {
    let roots: Vec<Vec2> = controls.iter().map(|c| c.root_uv).collect();
    assemble(scalp, &roots, |i, uv| {
        let c = &controls[i];
        let root = scalp.sample(uv).position;
        let polyline: Vec<Vec3> = std::iter::once(root)
            .chain(c.offsets.iter().map(|o| root + *o))
            .collect();
        let points = resample(&polyline, CONTROL_POINTS as usize);
        let length = polyline.windows(2).map(|w| w[0].distance(w[1])).sum();
        (points, length)
    })
}

/// `n` points along `polyline`, evenly spaced by arc length, first and last kept.
fn resample(polyline: &[Vec3], n: usize) -> Vec<Vec3> {
    arc_samples(polyline, n)
        .into_iter()
        .map(|(k, t)| polyline[k - 1].lerp(polyline[k], t))
        .collect()
}

/// Where `n` points evenly spaced by arc length fall along `polyline` (at least two
/// points): for each, the segment's end index k (1..len) and the fraction t along
/// segment k − 1 → k, so callers can interpolate anything carried per point.
pub fn arc_samples(polyline: &[Vec3], n: usize) -> Vec<(usize, f32)> {
    let mut along = vec![0.0f32];
    for w in polyline.windows(2) {
        along.push(along.last().copied().unwrap_or(0.0) + w[0].distance(w[1]));
    }
    let total = along.last().copied().unwrap_or(0.0);
    (0..n)
        .map(|j| {
            let s = total * j as f32 / (n - 1) as f32;
            let k = along
                .partition_point(|&a| a < s)
                .clamp(1, polyline.len() - 1);
            let span = (along[k] - along[k - 1]).max(1e-9);
            (k, ((s - along[k - 1]) / span).clamp(0.0, 1.0))
        })
        .collect()
}

/// Control hairs rooted at `roots` with `curve(i, root)` = (points, length): each gets its
/// nearest neighbours and a root disc for its copies from the spacing of the roots.
fn assemble(
    scalp: &Scalp,
    roots: &[Vec2],
    curve: impl Fn(usize, Vec2) -> (Vec<Vec3>, f32),
) -> Vec<ControlHair> {
    let positions: Vec<Vec3> = roots.iter().map(|&uv| scalp.sample(uv).position).collect();
    roots
        .iter()
        .enumerate()
        .map(|(i, &uv)| {
            let mut others: Vec<(f32, usize)> = positions
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(j, p)| (p.distance(positions[i]), j))
                .collect();
            others.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut neighbours = [-1i32; CONTROL_NEIGHBOURS as usize];
            for (slot, (_, j)) in neighbours.iter_mut().zip(&others) {
                *slot = *j as i32;
            }
            let spacing = others.first().map_or(0.02, |o| o.0);
            let jitter_uv = Vec2::splat(0.75 * spacing) / scalp.metres_per_uv(uv);
            let (points, length) = curve(i, uv);
            ControlHair {
                root_uv: uv,
                jitter_uv,
                points,
                length,
                neighbours,
            }
        })
        .collect()
}
