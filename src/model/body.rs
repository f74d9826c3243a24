//! What hair keeps clear of: the head, neck and shoulders as a signed distance (negative
//! inside). The procedural head has its own; a mesh head (a built-in bust or an OBJ) gets
//! a distance field sampled on a grid around it, so combing, hanging braids and twists
//! avoid whichever head the style is drawn on.

use super::head::{Head, Mesh};
use crate::shared::SURFACE_CUT;
use glam::{UVec3, Vec3};

/// A body hair must stay outside of.
pub trait Body: Sync {
    /// Signed distance in metres: negative inside.
    fn sdf(&self, p: Vec3) -> f32;

    /// Unit outward normal (the normalized gradient).
    fn normal(&self, p: Vec3) -> Vec3 {
        let e = 5e-4;
        let d = |a: Vec3| self.sdf(p + a * e) - self.sdf(p - a * e);
        Vec3::new(d(Vec3::X), d(Vec3::Y), d(Vec3::Z)).normalize_or(Vec3::Y)
    }

    /// Moves `p` out of the body until it is at least `margin` from the surface.
    fn push_out(&self, p: Vec3, margin: f32) -> Vec3 {
        let mut q = p;
        for _ in 0..4 {
            let d = self.sdf(q);
            if d >= margin {
                break;
            }
            q += self.normal(q) * (margin - d);
        }
        q
    }
}

impl Body for Head {
    fn sdf(&self, p: Vec3) -> f32 {
        Head::sdf(self, p)
    }
    fn normal(&self, p: Vec3) -> Vec3 {
        Head::normal(self, p)
    }
}

/// A mesh's signed distance on a grid: each node holds the distance to the nearest of
/// points sampled over the mesh's triangles every [`SURFACE_SPACING`], signed by that
/// point's normal, found by sweeping nearest points across the grid (a vector distance
/// transform). Sampling the triangles, not just the vertices, keeps it accurate to about a
/// millimetre where the mesh is coarse (a bust's crown has centimetre-wide quads), which is
/// what a margin of a few millimetres needs; trilinear between nodes.
pub struct MeshField {
    origin: Vec3,
    cell: f32,
    dims: UVec3,
    values: Vec<f32>,
}

/// Grid spacing of a mesh's field, metres.
pub const FIELD_CELL: f32 = 0.004;

/// Largest spacing of the points sampled over a mesh's triangles for its field, metres.
pub const SURFACE_SPACING: f32 = 0.002;

/// Points over every triangle of `mesh`, at most [`SURFACE_SPACING`] apart, each with its
/// interpolated normal. A bust's flat cut is left out: it is where the model ends, not a
/// surface for hair to rest on, and its edge would turn the field's sign around the rim.
fn surface_points(mesh: &Mesh) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mut points, mut normals) = (Vec::new(), Vec::new());
    let cut = |i: usize| mesh.surface.get(i).is_some_and(|&s| s >= SURFACE_CUT);
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| i as usize);
        if cut(a) && cut(b) && cut(c) {
            continue;
        }
        let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i]);
        let [na, nb, nc] = [a, b, c].map(|i| mesh.normals[i]);
        let longest = pa.distance(pb).max(pb.distance(pc)).max(pc.distance(pa));
        let n = ((longest / SURFACE_SPACING).ceil() as u32).max(1);
        for i in 0..=n {
            for j in 0..=n - i {
                let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
                let w = 1.0 - u - v;
                points.push(pa * w + pb * u + pc * v);
                normals.push((na * w + nb * u + nc * v).normalize_or(na));
            }
        }
    }
    (points, normals)
}

impl MeshField {
    /// The field of `mesh` (outward normals), over its bounds and a margin of 4 cm.
    pub fn new(mesh: &Mesh) -> MeshField {
        let cell = FIELD_CELL;
        let (positions, normals) = surface_points(mesh);
        let (lo, hi) = positions
            .iter()
            .fold((Vec3::MAX, Vec3::MIN), |(lo, hi), &p| {
                (lo.min(p), hi.max(p))
            });
        let origin = lo - Vec3::splat(0.04);
        let dims = ((hi + Vec3::splat(0.04) - origin) / cell).ceil().as_uvec3() + 1;
        let at = |i: UVec3| ((i.z * dims.y + i.y) * dims.x + i.x) as usize;
        let count = (dims.x * dims.y * dims.z) as usize;
        // Seed every node next to a point with it, then sweep nearest points along each
        // axis both ways, twice.
        let mut nearest = vec![u32::MAX; count];
        for (k, &p) in positions.iter().enumerate() {
            let i = ((p - origin) / cell).round().as_uvec3().min(dims - 1);
            let slot = &mut nearest[at(i)];
            let node = origin + i.as_vec3() * cell;
            let closer = *slot == u32::MAX
                || positions[*slot as usize].distance_squared(node) > p.distance_squared(node);
            if closer {
                *slot = k as u32;
            }
        }
        let node = |i: UVec3| origin + i.as_vec3() * cell;
        let better = |nearest: &[u32], here: UVec3, from: u32| {
            from != u32::MAX
                && (nearest[at(here)] == u32::MAX
                    || positions[from as usize].distance_squared(node(here))
                        < positions[nearest[at(here)] as usize].distance_squared(node(here)))
        };
        for _ in 0..2 {
            for axis in 0..3 {
                for forward in [true, false] {
                    sweep(dims, axis, forward, |here, prev| {
                        let from = nearest[at(prev)];
                        if better(&nearest, here, from) {
                            nearest[at(here)] = from;
                        }
                    });
                }
            }
        }
        let values = (0..count)
            .map(|n| {
                let i = UVec3::new(
                    n as u32 % dims.x,
                    (n as u32 / dims.x) % dims.y,
                    n as u32 / (dims.x * dims.y),
                );
                let v = nearest[n] as usize;
                let d = node(i) - positions[v];
                let sign = if d.dot(normals[v]) < 0.0 { -1.0 } else { 1.0 };
                sign * d.length()
            })
            .collect();
        MeshField {
            origin,
            cell,
            dims,
            values,
        }
    }
}

/// Calls `visit(here, previous)` for every node along `axis`, each after its neighbour
/// before it in the sweep's direction.
fn sweep(dims: UVec3, axis: usize, forward: bool, mut visit: impl FnMut(UVec3, UVec3)) {
    let n = dims[axis];
    for a in 0..dims[(axis + 1) % 3] {
        for b in 0..dims[(axis + 2) % 3] {
            for s in 1..n {
                let (k, prev) = if forward {
                    (s, s - 1)
                } else {
                    (n - 1 - s, n - s)
                };
                let mut here = UVec3::ZERO;
                here[axis] = k;
                here[(axis + 1) % 3] = a;
                here[(axis + 2) % 3] = b;
                let mut before = here;
                before[axis] = prev;
                visit(here, before);
            }
        }
    }
}

impl Body for MeshField {
    fn sdf(&self, p: Vec3) -> f32 {
        let g = (p - self.origin) / self.cell;
        let max = (self.dims - 1).as_vec3();
        let c = g.clamp(Vec3::ZERO, max);
        // Outside the grid: the distance to it plus its edge's value (hair there is clear).
        let outside = (g - c).length() * self.cell;
        let i = c.floor().as_uvec3().min(self.dims - 2);
        let f = c - i.as_vec3();
        let at = |x: u32, y: u32, z: u32| {
            self.values[(((i.z + z) * self.dims.y + i.y + y) * self.dims.x + i.x + x) as usize]
        };
        let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
        let x00 = lerp(at(0, 0, 0), at(1, 0, 0), f.x);
        let x10 = lerp(at(0, 1, 0), at(1, 1, 0), f.x);
        let x01 = lerp(at(0, 0, 1), at(1, 0, 1), f.x);
        let x11 = lerp(at(0, 1, 1), at(1, 1, 1), f.x);
        lerp(lerp(x00, x10, f.y), lerp(x01, x11, f.y), f.z) + outside
    }
}
