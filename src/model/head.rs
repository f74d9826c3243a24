//! A procedural head, neck and shoulders: a signed-distance model meshed with surface nets.
//!
//! Units are metres. +y is up, +z is where the face looks, +x is the head's left.

use super::sdf::{capsule, ellipsoid, smax, smin};
use glam::Vec3;

/// The head model. All hair is placed on it through [`super::scalp::Scalp`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Head {
    /// Overall scale (1 = an adult head about 23 cm from chin to crown).
    pub scale: f32,
}

impl Default for Head {
    fn default() -> Self {
        Head { scale: 1.0 }
    }
}

/// A triangle mesh with per-vertex normals and a hair-mask value.
#[derive(Debug, Clone, Default)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit normals.
    pub normals: Vec<Vec3>,
    /// What each vertex's surface is, for shading: 0 skin, down to −1 lips; on an eye, 2 +
    /// the cosine of its angle from the gaze (sclera, iris and pupil by angle);
    /// [`SURFACE_CUT`](crate::shared::SURFACE_CUT) on a bust's flat cut. Empty: all skin.
    pub surface: Vec<f32>,
    /// Triangle indices, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

/// A part of the head's model: a shape, in mirrored coordinates (both sides) or not,
/// blended into what came before it with radius `k` (or carved out of it).
struct Part {
    shape: Shape,
    mirrored: bool,
    carve: bool,
    k: f32,
}

enum Shape {
    /// Centre and radii.
    Ellipsoid([f32; 3], [f32; 3]),
    /// Two ends and a radius.
    Capsule([f32; 3], [f32; 3], f32),
}

impl Part {
    fn distance(&self, p: Vec3, m: Vec3) -> f32 {
        let q = if self.mirrored { m } else { p };
        match self.shape {
            Shape::Ellipsoid(c, r) => ellipsoid(q, c.into(), r.into()),
            Shape::Capsule(a, b, r) => capsule(q, a.into(), b.into(), r),
        }
    }

    fn blend(&self, d: f32, p: Vec3, m: Vec3) -> f32 {
        let e = self.distance(p, m);
        match self.carve {
            true => smax(d, -e, self.k),
            false => smin(d, e, self.k),
        }
    }
}

const fn e(c: [f32; 3], r: [f32; 3], k: f32) -> Part {
    Part {
        shape: Shape::Ellipsoid(c, r),
        mirrored: false,
        carve: false,
        k,
    }
}

/// [`e`] on both sides.
const fn both(part: Part) -> Part {
    Part {
        mirrored: true,
        ..part
    }
}

/// [`e`] carved out.
const fn carved(part: Part) -> Part {
    Part {
        carve: true,
        ..part
    }
}

/// After the cranium, in order: the forehead, face and jaw, brow ridge, eye sockets and
/// eyes, a broad nose, and lips.
const FACE: &[Part] = &[
    e([0.0, 0.012, 0.03], [0.067, 0.07, 0.072], 0.02),
    e([0.0, -0.055, 0.028], [0.056, 0.07, 0.068], 0.025),
    both(e([0.038, -0.085, 0.03], [0.02, 0.025, 0.04], 0.02)),
    e([0.0, -0.106, 0.058], [0.024, 0.018, 0.02], 0.02),
    both(e([0.043, -0.028, 0.055], [0.022, 0.016, 0.022], 0.015)),
    e([0.0, 0.006, 0.079], [0.055, 0.012, 0.018], 0.015),
    carved(both(e(
        [0.031, -0.013, 0.097],
        [0.017, 0.011, 0.012],
        0.008,
    ))),
    both(e([0.031, -0.014, 0.076], [0.012, 0.012, 0.012], 0.004)),
    Part {
        shape: Shape::Capsule([0.0, -0.004, 0.09], [0.0, -0.042, 0.107], 0.008),
        mirrored: false,
        carve: false,
        k: 0.012,
    },
    e([0.0, -0.046, 0.104], [0.013, 0.012, 0.012], 0.006),
    both(e([0.012, -0.05, 0.097], [0.01, 0.009, 0.01], 0.005)),
    e([0.0, -0.066, 0.091], [0.024, 0.008, 0.009], 0.008),
    e([0.0, -0.078, 0.088], [0.021, 0.008, 0.009], 0.008),
];

/// The ears (a shell, then its hollow bowl), blended in as one.
const EAR: &[Part] = &[
    both(e([0.077, -0.022, -0.008], [0.012, 0.03, 0.018], 0.0)),
    carved(both(e([0.088, -0.02, -0.004], [0.007, 0.02, 0.011], 0.004))),
];

/// Neck and shoulders.
const BODY: &[Part] = &[
    Part {
        shape: Shape::Capsule([0.0, -0.06, -0.025], [0.0, -0.2, -0.02], 0.05),
        mirrored: false,
        carve: false,
        k: 0.03,
    },
    e([0.0, -0.255, -0.02], [0.2, 0.065, 0.11], 0.06),
];

/// Mirror helper: the model is symmetric in x.
fn mirrored(p: Vec3) -> Vec3 {
    v(p.x.abs(), p.y, p.z)
}

impl Head {
    /// Centre of the cranium ellipsoid.
    pub fn cranium_center(&self) -> Vec3 {
        v(0.0, 0.0, -0.01) * self.scale
    }

    /// Where scalp coordinates are cast from: below the cranium centre, at ear height, so
    /// the poles of the parameterization fall inside the ears, where no hair grows.
    pub fn scalp_center(&self) -> Vec3 {
        v(0.0, -0.022, -0.008) * self.scale
    }

    /// Signed distance in metres: negative inside the head, neck and shoulders.
    pub fn sdf(&self, p: Vec3) -> f32 {
        let p = p / self.scale;
        let m = mirrored(p);
        let mut d = ellipsoid(p, v(0.0, 0.0, -0.01), v(0.074, 0.086, 0.098));
        let blend = |d: f32, parts: &[Part]| parts.iter().fold(d, |d, part| part.blend(d, p, m));
        d = blend(d, FACE);
        d = smin(d, blend(EAR[0].distance(p, m), &EAR[1..]), 0.008);
        d = blend(d, BODY);
        // Cut the torso flat at the bottom so the mesh is closed.
        d = d.max(-(p.y + 0.30));
        d * self.scale
    }

    /// Unit outward normal (the normalized SDF gradient).
    pub fn normal(&self, p: Vec3) -> Vec3 {
        let e = 2e-4 * self.scale;
        let dx = self.sdf(p + Vec3::X * e) - self.sdf(p - Vec3::X * e);
        let dy = self.sdf(p + Vec3::Y * e) - self.sdf(p - Vec3::Y * e);
        let dz = self.sdf(p + Vec3::Z * e) - self.sdf(p - Vec3::Z * e);
        v(dx, dy, dz).normalize_or(Vec3::Y)
    }

    /// Meshes the surface with surface nets on a grid of `cell` metres.
    // Long: surface nets in one pass (sample, place a vertex per cell, join the quads),
    // sharing the grid's indexing closures.
    pub fn mesh(&self, cell: f32) -> Mesh {
        let lo = v(-0.22, -0.305, -0.15) * self.scale;
        let hi = v(0.22, 0.115, 0.15) * self.scale;
        let n = ((hi - lo) / cell).ceil().as_uvec3() + 1;
        let (nx, ny, nz) = (n.x as usize, n.y as usize, n.z as usize);
        let node = |i: usize, j: usize, k: usize| lo + v(i as f32, j as f32, k as f32) * cell;
        let at = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
        let values: Vec<f32> = super::parallel_rows(nz, |k| {
            let mut slab = Vec::with_capacity(nx * ny);
            for j in 0..ny {
                for i in 0..nx {
                    slab.push(self.sdf(node(i, j, k)));
                }
            }
            slab
        })
        .into_iter()
        .flatten()
        .collect();
        let cells = |i: usize, j: usize, k: usize| (k * (ny - 1) + j) * (nx - 1) + i;
        let mut cell_vertex = vec![u32::MAX; (nx - 1) * (ny - 1) * (nz - 1)];
        let mut mesh = Mesh::default();
        const CORNERS: [[usize; 3]; 8] = [
            [0, 0, 0],
            [1, 0, 0],
            [0, 1, 0],
            [1, 1, 0],
            [0, 0, 1],
            [1, 0, 1],
            [0, 1, 1],
            [1, 1, 1],
        ];
        const EDGES: [[usize; 2]; 12] = [
            [0, 1],
            [2, 3],
            [4, 5],
            [6, 7],
            [0, 2],
            [1, 3],
            [4, 6],
            [5, 7],
            [0, 4],
            [1, 5],
            [2, 6],
            [3, 7],
        ];
        for k in 0..nz - 1 {
            for j in 0..ny - 1 {
                for i in 0..nx - 1 {
                    let vals: [f32; 8] = CORNERS.map(|c| values[at(i + c[0], j + c[1], k + c[2])]);
                    let inside = vals.iter().filter(|&&x| x < 0.0).count();
                    if inside == 0 || inside == 8 {
                        continue;
                    }
                    let mut sum = Vec3::ZERO;
                    let mut count = 0.0;
                    for [a, b] in EDGES {
                        if (vals[a] < 0.0) != (vals[b] < 0.0) {
                            let t = vals[a] / (vals[a] - vals[b]);
                            let pa = node(i + CORNERS[a][0], j + CORNERS[a][1], k + CORNERS[a][2]);
                            let pb = node(i + CORNERS[b][0], j + CORNERS[b][1], k + CORNERS[b][2]);
                            sum += pa + (pb - pa) * t;
                            count += 1.0;
                        }
                    }
                    let p = sum / count;
                    cell_vertex[cells(i, j, k)] = mesh.positions.len() as u32;
                    mesh.positions.push(p);
                    mesh.normals.push(self.normal(p));
                }
            }
        }
        // One quad per grid edge that crosses the surface.
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    let v0 = values[at(i, j, k)];
                    for axis in 0..3 {
                        let (i1, j1, k1) = match axis {
                            0 => (i + 1, j, k),
                            1 => (i, j + 1, k),
                            _ => (i, j, k + 1),
                        };
                        if i1 >= nx || j1 >= ny || k1 >= nz {
                            continue;
                        }
                        let v1 = values[at(i1, j1, k1)];
                        if (v0 < 0.0) == (v1 < 0.0) {
                            continue;
                        }
                        // The four cells around this edge.
                        let around: [(isize, isize, isize); 4] = match axis {
                            0 => [(0, -1, -1), (0, 0, -1), (0, 0, 0), (0, -1, 0)],
                            1 => [(-1, 0, -1), (0, 0, -1), (0, 0, 0), (-1, 0, 0)],
                            _ => [(-1, -1, 0), (0, -1, 0), (0, 0, 0), (-1, 0, 0)],
                        };
                        let mut quad = [0u32; 4];
                        let mut ok = true;
                        for (q, (di, dj, dk)) in around.iter().enumerate() {
                            let (ci, cj, ck) = (i as isize + di, j as isize + dj, k as isize + dk);
                            if ci < 0
                                || cj < 0
                                || ck < 0
                                || ci >= nx as isize - 1
                                || cj >= ny as isize - 1
                                || ck >= nz as isize - 1
                            {
                                ok = false;
                                break;
                            }
                            let idx = cell_vertex[cells(ci as usize, cj as usize, ck as usize)];
                            if idx == u32::MAX {
                                ok = false;
                                break;
                            }
                            quad[q] = idx;
                        }
                        if !ok {
                            continue;
                        }
                        // The cells are listed counter-clockwise about +axis for x and z and
                        // clockwise for y; flip so the quad winds counter-clockwise outside.
                        let ccw = (axis != 1) == (v0 < 0.0);
                        let [a, b, c, d] = if ccw {
                            quad
                        } else {
                            [quad[0], quad[3], quad[2], quad[1]]
                        };
                        // Split along the shorter diagonal, which folds least.
                        let pos = |i: u32| mesh.positions[i as usize];
                        if pos(a).distance(pos(c)) <= pos(b).distance(pos(d)) {
                            mesh.indices.extend_from_slice(&[a, b, c, a, c, d]);
                        } else {
                            mesh.indices.extend_from_slice(&[a, b, d, b, c, d]);
                        }
                    }
                }
            }
        }
        mesh
    }
}
