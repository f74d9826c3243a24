//! Mesh simplification by vertex clustering, for coarser levels of detail: vertices are
//! merged per cell of a grid, and per side they face, so that the two sides of a thin
//! part (an ear, the lips) stay apart; triangles that collapse are dropped.

use super::head::Mesh;
use glam::Vec3;
use std::collections::HashMap;

/// A simplified mesh and where each of the original's vertices went.
#[derive(Debug, Clone, Default)]
pub struct Clustered {
    /// The simplified mesh.
    pub mesh: Mesh,
    /// For each vertex of the original, its vertex in `mesh`.
    pub of_vertex: Vec<u32>,
}

/// Which of six directions a normal mostly faces.
fn facing(n: Vec3) -> u8 {
    let a = n.abs();
    let (axis, v) = if a.x >= a.y && a.x >= a.z {
        (0, n.x)
    } else if a.y >= a.z {
        (1, n.y)
    } else {
        (2, n.z)
    };
    axis * 2 + u8::from(v < 0.0)
}

/// `mesh` with its vertices merged per cube of side `cell` (metres) and per facing
/// direction: positions and normals are the cluster's means, each surface value the one of
/// the vertex nearest that mean (surface codes do not average).
pub fn cluster(mesh: &Mesh, cell: f32) -> Clustered {
    let mut index: HashMap<(i32, i32, i32, u8), u32> = HashMap::new();
    let mut of_vertex = Vec::with_capacity(mesh.positions.len());
    let mut sums: Vec<(Vec3, Vec3, u32)> = Vec::new();
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        let c = (*p / cell).floor().as_ivec3();
        let key = (c.x, c.y, c.z, facing(*n));
        let next = index.len() as u32;
        let id = *index.entry(key).or_insert(next);
        if id == next {
            sums.push((Vec3::ZERO, Vec3::ZERO, 0));
        }
        let s = &mut sums[id as usize];
        s.0 += *p;
        s.1 += *n;
        s.2 += 1;
        of_vertex.push(id);
    }
    let positions: Vec<Vec3> = sums.iter().map(|s| s.0 / s.2 as f32).collect();
    let normals = sums.iter().map(|s| s.1.normalize_or(Vec3::Y)).collect();
    let surface = if mesh.surface.is_empty() {
        Vec::new()
    } else {
        let mut best = vec![(f32::INFINITY, 0.0f32); positions.len()];
        for (i, &id) in of_vertex.iter().enumerate() {
            let d = mesh.positions[i].distance_squared(positions[id as usize]);
            if d < best[id as usize].0 {
                best[id as usize] = (d, mesh.surface[i]);
            }
        }
        best.into_iter().map(|b| b.1).collect()
    };
    let mut seen = std::collections::HashSet::new();
    let mut indices = Vec::new();
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| of_vertex[t[k] as usize]);
        if a == b || b == c || a == c {
            continue;
        }
        // The same triangle, whichever corner it starts from, once.
        let start = [a, b, c].into_iter().min().unwrap_or(a);
        let key = match start {
            s if s == a => (a, b, c),
            s if s == b => (b, c, a),
            _ => (c, a, b),
        };
        if seen.insert(key) {
            indices.extend_from_slice(&[a, b, c]);
        }
    }
    Clustered {
        mesh: Mesh {
            positions,
            normals,
            surface,
            indices,
        },
        of_vertex,
    }
}

impl Clustered {
    /// The per-vertex `values` of the original mesh, averaged per cluster.
    pub fn average(&self, values: &[f32]) -> Vec<f32> {
        let mut sums = vec![(0.0f32, 0u32); self.mesh.positions.len()];
        for (&id, &v) in self.of_vertex.iter().zip(values) {
            sums[id as usize].0 += v;
            sums[id as usize].1 += 1;
        }
        sums.into_iter().map(|(s, n)| s / n.max(1) as f32).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A w×w grid of unit squares in the plane z = 0, facing +z.
    fn grid(w: u32, size: f32) -> Mesh {
        let mut m = Mesh::default();
        for y in 0..=w {
            for x in 0..=w {
                m.positions
                    .push(Vec3::new(x as f32, y as f32, 0.0) * size / w as f32);
                m.normals.push(Vec3::Z);
            }
        }
        for y in 0..w {
            for x in 0..w {
                let v = |dx: u32, dy: u32| (y + dy) * (w + 1) + x + dx;
                m.indices.extend_from_slice(&[
                    v(0, 0),
                    v(1, 0),
                    v(1, 1),
                    v(0, 0),
                    v(1, 1),
                    v(0, 1),
                ]);
            }
        }
        m
    }

    #[test]
    fn clustering_a_fine_grid_leaves_about_one_vertex_per_cell() {
        // 40×40 squares over 10 cm, clustered by 1 cm: 10-11 cells a side.
        let c = cluster(&grid(40, 0.1), 0.0101);
        let n = c.mesh.positions.len();
        assert!((100..=121).contains(&n), "{n} vertices");
        // The plane stays a plane, facing the same way, and keeps most of its area.
        assert!(c.mesh.positions.iter().all(|p| p.z.abs() < 1e-6));
        assert!(c.mesh.normals.iter().all(|n| n.distance(Vec3::Z) < 1e-5));
        let area: f32 = c
            .mesh
            .indices
            .chunks_exact(3)
            .map(|t| {
                let [a, b, c] = [0, 1, 2].map(|k| c.mesh.positions[t[k] as usize]);
                let n = (b - a).cross(c - a);
                assert!(n.z > 0.0, "a triangle flipped");
                0.5 * n.length()
            })
            .sum();
        assert!(area > 0.7 * 0.01, "area {area} m²");
        assert_eq!(c.average(&vec![0.5; 41 * 41]), vec![0.5; n]);
    }

    #[test]
    fn opposite_sides_of_a_sheet_are_not_merged() {
        let mut m = grid(4, 0.01);
        let back = grid(4, 0.01);
        let offset = m.positions.len() as u32;
        m.positions.extend(back.positions);
        m.normals.extend(back.normals.iter().map(|n| -*n));
        m.indices.extend(
            back.indices
                .chunks_exact(3)
                .flat_map(|t| [t[0], t[2], t[1]].map(|i| i + offset)),
        );
        let c = cluster(&m, 0.1);
        assert_eq!(c.mesh.positions.len(), 2);
    }
}
