//! Scalp coordinates: (u, v) in [0, 1]² to position, normal and tangent frame on the head.
//!
//! u runs front to back over the crown (0 at the forehead, 1 at the nape); v runs across
//! (0 at the left ear side, 0.5 on the centre line, 1 at the right). Directions are cast
//! from the scalp centre (at ear height), with the poles of the sphere in the ears.
//! The CPU builds a map of [`SCALP_MAP_RES`]² texels; the GPU samples the same map the same
//! way, so CPU and GPU agree on where a root lies.

use super::head::Head;
use super::smoothstep;
use crate::shared::SCALP_MAP_RES;
use glam::{Vec2, Vec3};

/// Sagittal angle (from the forward axis towards up) at u = 0 and u = 1, in degrees.
const ALPHA_FRONT: f32 = 15.0;
const ALPHA_BACK: f32 = 235.0;
/// Lateral angle at v = 0 and v = 1 is ±this, in degrees.
const BETA_MAX: f32 = 85.0;

/// A point on the scalp with its frame.
#[derive(Debug, Clone, Copy)]
pub struct ScalpPoint {
    /// Position on the head surface.
    pub position: Vec3,
    /// Outward unit normal.
    pub normal: Vec3,
    /// Unit tangent along +u (towards the nape).
    pub tangent_u: Vec3,
    /// Unit tangent along +v (normal × tangent_u, towards the right).
    pub tangent_v: Vec3,
    /// Hairline mask in [0, 1]: where hair may grow.
    pub mask: f32,
}

/// One texel of the GPU scalp map (std430: two vec4).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ScalpTexel {
    /// xyz position, w hairline mask.
    pub position_mask: [f32; 4],
    /// xyz normal, w unused.
    pub normal: [f32; 4],
}

/// The scalp of a head, tabulated.
#[derive(Debug, Clone)]
pub struct Scalp {
    /// The head it lies on.
    pub head: Head,
    /// Texels, row-major: index = iv * RES + iu.
    pub map: Vec<ScalpTexel>,
}

/// Unit direction from the scalp centre for scalp coordinates (u, v).
pub fn direction(uv: Vec2) -> Vec3 {
    let alpha = (ALPHA_FRONT + (ALPHA_BACK - ALPHA_FRONT) * uv.x).to_radians();
    let beta = ((uv.y - 0.5) * 2.0 * BETA_MAX).to_radians();
    // The head's left is +x; v = 0 is the left side.
    Vec3::new(
        -beta.sin(),
        beta.cos() * alpha.sin(),
        beta.cos() * alpha.cos(),
    )
}

/// Scalp coordinates of a direction from the scalp centre, if it is in range.
pub fn coordinates(dir: Vec3) -> Option<Vec2> {
    let d = dir.normalize_or_zero();
    let beta = (-d.x).clamp(-1.0, 1.0).asin().to_degrees();
    let mut alpha = d.y.atan2(d.z).to_degrees();
    if alpha < ALPHA_FRONT - 90.0 {
        alpha += 360.0;
    }
    let u = (alpha - ALPHA_FRONT) / (ALPHA_BACK - ALPHA_FRONT);
    let v = beta / (2.0 * BETA_MAX) + 0.5;
    ((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)).then_some(Vec2::new(u, v))
}

/// The hairline: 1 where hair grows, 0 on the face, ears and neck, soft in between.
pub fn hairline_mask(uv: Vec2) -> f32 {
    let alpha = ALPHA_FRONT + (ALPHA_BACK - ALPHA_FRONT) * uv.x;
    let beta = ((uv.y - 0.5) * 2.0 * BETA_MAX).abs();
    // The front hairline recedes at the temples.
    let front_edge = 38.0 + 40.0 * (beta / BETA_MAX).powf(2.5);
    let front = smoothstep(front_edge - 2.5, front_edge + 2.5, alpha);
    // Clear of the ears, which sit at the poles.
    let ears = smoothstep(83.0, 78.0, beta);
    // The nape hairline.
    let nape_edge = 212.0 - 10.0 * (beta / BETA_MAX).powi(2);
    let nape = smoothstep(nape_edge + 3.0, nape_edge - 3.0, alpha);
    front * ears * nape
}

impl Scalp {
    /// Casts every texel's ray onto the head.
    pub fn new(head: Head) -> Scalp {
        let res = SCALP_MAP_RES as usize;
        let center = head.scalp_center();
        let rows = super::parallel_rows(res, |iv| {
            (0..res)
                .map(|iu| {
                    let uv = Vec2::new(iu as f32, iv as f32) / (res - 1) as f32;
                    let p = Self::cast(&head, center, direction(uv));
                    let n = head.normal(p);
                    ScalpTexel {
                        position_mask: [p.x, p.y, p.z, hairline_mask(uv)],
                        normal: [n.x, n.y, n.z, 0.0],
                    }
                })
                .collect::<Vec<_>>()
        });
        Scalp {
            head,
            map: rows.into_iter().flatten().collect(),
        }
    }

    /// First surface crossing along a ray from inside the cranium.
    fn cast(head: &Head, center: Vec3, dir: Vec3) -> Vec3 {
        let mut t = 0.0f32;
        for _ in 0..200 {
            let d = head.sdf(center + dir * t);
            if d >= 0.0 {
                break;
            }
            t += (-d).max(1e-4);
        }
        // Bisect between inside and outside for a sub-micron root.
        let (mut a, mut b) = ((t - 2e-3).max(0.0), t);
        while head.sdf(center + dir * a) >= 0.0 && a > 0.0 {
            a = (a - 2e-3).max(0.0);
        }
        for _ in 0..30 {
            let m = 0.5 * (a + b);
            if head.sdf(center + dir * m) < 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        center + dir * (0.5 * (a + b))
    }

    /// Bilinear lookup in the map, the same arithmetic as `glsl/common/scalp.glsl`.
    pub fn lookup(&self, uv: Vec2) -> ScalpTexel {
        let res = SCALP_MAP_RES as usize;
        let x = uv.clamp(Vec2::ZERO, Vec2::ONE) * (res - 1) as f32;
        let i0 = (x.x.floor() as usize).min(res - 2);
        let j0 = (x.y.floor() as usize).min(res - 2);
        let f = x - Vec2::new(i0 as f32, j0 as f32);
        let t = |i: usize, j: usize| self.map[j * res + i];
        let mut out = ScalpTexel::default();
        for c in 0..4 {
            let lerp = |a: f32, b: f32, s: f32| a + (b - a) * s;
            let mix = |g: fn(&ScalpTexel) -> [f32; 4]| {
                let a = lerp(g(&t(i0, j0))[c], g(&t(i0 + 1, j0))[c], f.x);
                let b = lerp(g(&t(i0, j0 + 1))[c], g(&t(i0 + 1, j0 + 1))[c], f.x);
                lerp(a, b, f.y)
            };
            out.position_mask[c] = mix(|t| t.position_mask);
            out.normal[c] = mix(|t| t.normal);
        }
        out
    }

    /// Position, normal, tangent frame and mask at (u, v).
    pub fn sample(&self, uv: Vec2) -> ScalpPoint {
        let t = self.lookup(uv);
        let position = Vec3::from_slice(&t.position_mask[..3]);
        let normal = Vec3::from_slice(&t.normal[..3]).normalize_or(Vec3::Y);
        let h = 1.0 / SCALP_MAP_RES as f32;
        let du = Vec3::from_slice(&self.lookup(uv + Vec2::new(h, 0.0)).position_mask[..3])
            - Vec3::from_slice(&self.lookup(uv - Vec2::new(h, 0.0)).position_mask[..3]);
        let tangent_u = (du - normal * du.dot(normal)).normalize_or(Vec3::NEG_Z);
        let tangent_v = normal.cross(tangent_u);
        ScalpPoint {
            position,
            normal,
            tangent_u,
            tangent_v,
            mask: t.position_mask[3],
        }
    }

    /// Metres per unit of u and of v at (u, v): converts a distance on the head to a (u, v) step.
    pub fn metres_per_uv(&self, uv: Vec2) -> Vec2 {
        let h = 1.0 / SCALP_MAP_RES as f32;
        let p = |d: Vec2| Vec3::from_slice(&self.lookup(uv + d).position_mask[..3]);
        let su = (p(Vec2::new(h, 0.0)) - p(Vec2::new(-h, 0.0))).length() / (2.0 * h);
        let sv = (p(Vec2::new(0.0, h)) - p(Vec2::new(0.0, -h))).length() / (2.0 * h);
        Vec2::new(su.max(1e-4), sv.max(1e-4))
    }

    /// The same scalp with its hair mask limited to `weight(uv)` (a layer's region), so
    /// everything grown from it stays inside the region.
    pub fn restricted(&self, weight: impl Fn(Vec2) -> f32) -> Scalp {
        let res = SCALP_MAP_RES as usize;
        let mut map = self.map.clone();
        for (k, t) in map.iter_mut().enumerate() {
            let uv = Vec2::new((k % res) as f32, (k / res) as f32) / (res - 1) as f32;
            t.position_mask[3] *= weight(uv);
        }
        Scalp {
            head: self.head,
            map,
        }
    }

    /// Hair mask of a point on the head (0 off the scalp), for shading the mesh.
    pub fn mask_at(&self, p: Vec3) -> f32 {
        let dir = p - self.head.scalp_center();
        let Some(uv) = coordinates(dir) else {
            return 0.0;
        };
        let t = self.lookup(uv);
        let on_scalp = Vec3::from_slice(&t.position_mask[..3]);
        if (on_scalp - p).length() > 0.006 * self.head.scale {
            return 0.0;
        }
        t.position_mask[3]
    }
}
