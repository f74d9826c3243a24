//! The shell and fin meshes: a grid over the hair-bearing scalp with tile coordinates, the
//! fins on its edges and the skirt on the hairline.

use super::lod::{patch, HIDDEN_EDGE_M};
use super::shape::{hairline_distance, shell_direction};
use super::*;
use crate::model::scalp::{Scalp, ScalpPoint};
use crate::model::smoothstep;
use crate::shared::SHORT_HAIR_M;
use glam::{Vec2, Vec3, Vec4};

/// The shell mesh (drawn once per shell, instanced) and the fin mesh.
#[derive(Debug, Clone, Default)]
pub struct ShellMesh {
    /// Shell vertices.
    pub vertices: Vec<ShellVertex>,
    /// Their tile coordinates.
    pub texcoords: Vec<ShellTexcoord>,
    /// Shell triangles.
    pub indices: Vec<u32>,
    /// Fin vertices (four per grid vertex: root and top, for fins along u and along v).
    pub fin_vertices: Vec<ShellVertex>,
    /// Their tile coordinates.
    pub fin_texcoords: Vec<ShellTexcoord>,
    /// Fin triangles.
    pub fin_indices: Vec<u32>,
    /// The shell triangles in patches of the grid, in index order.
    pub patches: ShellPatches,
    /// Shell triangles over every second grid line, for the light's maps: a quarter of
    /// the triangles, over the same vertices.
    pub light_indices: Vec<u32>,
    /// Shell triangles over every fourth grid line, for views where even those of
    /// `light_indices` are a few pixels ([`GridLevel::Coarser`]).
    pub coarser_indices: Vec<u32>,
    /// Shell triangles over every eighth grid line ([`GridLevel::Coarsest`]).
    pub coarsest_indices: Vec<u32>,
    /// The mean distance between neighbouring fins inside the hairline (m): the thickness
    /// of the slab of hair each fin shows side-on.
    pub fin_spacing: f32,
}

impl ShellMesh {
    /// The side of a fine grid cell (m), for the grid's level of detail
    /// ([`GridLevel::for_view`]): fins stand on every second grid line, two cells apart.
    pub fn fine_cell(&self) -> f32 {
        0.5 * self.fin_spacing
    }

    /// Every fin quad: its six indices (a0 b0 b1, a0 b1 a1) and its corners a0 b0 b1 a1,
    /// each a world position and shell surface normal ([`ShellVertex::fin_corner`]).
    pub fn fin_quads(&self) -> impl Iterator<Item = ([u32; 6], [(Vec3, Vec3); 4])> + '_ {
        self.fin_indices.chunks_exact(6).map(|q| {
            let indices = <[u32; 6]>::try_from(q).expect("six indices");
            let corners =
                [q[0], q[1], q[2], q[5]].map(|k| self.fin_vertices[k as usize].fin_corner());
            (indices, corners)
        })
    }
}

/// Every grid vertex's [`ShellVertex::surface`]: the scalp's normal, and the outer shell's
/// from central differences over the grid (each vertex's top: its scalp point `heights`
/// along `dirs`), turned to the side the hair grows to.
fn surface_normals(
    points: &[ScalpPoint],
    heights: &[f32],
    dirs: &[Vec3],
    n: usize,
) -> Vec<[f32; 4]> {
    let at = |i: usize, j: usize| j * (n + 1) + i;
    let top = |k: usize| points[k].position + dirs[k] * heights[k];
    (0..points.len())
        .map(|k| {
            let (i, j) = (k % (n + 1), k / (n + 1));
            let du = top(at((i + 1).min(n), j)) - top(at(i.saturating_sub(1), j));
            let dv = top(at(i, (j + 1).min(n))) - top(at(i, j.saturating_sub(1)));
            let mut t = du.cross(dv).normalize_or(dirs[k]);
            if t.dot(dirs[k]) < 0.0 {
                t = -t;
            }
            let (a, b) = (oct_encode(points[k].normal), oct_encode(t));
            [a.x, a.y, b.x, b.y]
        })
        .collect()
}

/// Builds the shell and fin meshes: a grid over the hair-bearing scalp with tile
/// coordinates from arc length, so the texture has the same physical scale everywhere.
// Long: the shell grid, its fins and its patch lists share the grid's indexing.
pub fn shell_mesh(scalp: &Scalp, params: &CurlyParams) -> ShellMesh {
    let n = SHELL_GRID;
    let tile_m = params.tile / 1000.0;
    let at = |i: usize, j: usize| j * (n + 1) + i;
    let uv = |i: usize, j: usize| Vec2::new(i as f32 / n as f32, j as f32 / n as f32);
    let points: Vec<_> = (0..=n)
        .flat_map(|j| (0..=n).map(move |i| (i, j)))
        .map(|(i, j)| scalp.sample(uv(i, j)))
        .collect();
    // Arc length along u from the front (per v), and along v from the centre line (per u).
    let mut st = vec![Vec2::ZERO; points.len()];
    for j in 0..=n {
        for i in 1..=n {
            st[at(i, j)].x = st[at(i - 1, j)].x
                + points[at(i, j)]
                    .position
                    .distance(points[at(i - 1, j)].position);
        }
    }
    for i in 0..=n {
        for j in (n / 2 + 1)..=n {
            st[at(i, j)].y = st[at(i, j - 1)].y
                + points[at(i, j)]
                    .position
                    .distance(points[at(i, j - 1)].position);
        }
        for j in (0..n / 2).rev() {
            st[at(i, j)].y = st[at(i, j + 1)].y
                - points[at(i, j)]
                    .position
                    .distance(points[at(i, j + 1)].position);
        }
    }
    let hairline = hairline_distance(&points, n);
    let heights: Vec<f32> = (0..points.len())
        .map(|k| shape_height(params, scalp, uv(k % (n + 1), k / (n + 1)), hairline[k]))
        .collect();
    let dirs: Vec<Vec3> = points
        .iter()
        .zip(&heights)
        .map(|(p, &h)| shell_direction(p, &scalp.head, h, params.shape.droop()))
        .collect();
    let surface = surface_normals(&points, &heights, &dirs, n);
    let mut mesh = ShellMesh::default();
    for (k, p) in points.iter().enumerate() {
        let (i, j) = (k % (n + 1), k / (n + 1));
        let h = heights[k];
        let v = ShellVertex {
            position: p.position.extend(p.mask).to_array(),
            normal: dirs[k].extend(h).to_array(),
            tangent: p.tangent_u.extend(0.0).to_array(),
            surface: surface[k],
        };
        let scalp_uv = uv(i, j);
        let tc = ShellTexcoord {
            st: [st[k].x / tile_m, st[k].y / tile_m, scalp_uv.x, scalp_uv.y],
        };
        mesh.vertices.push(v);
        mesh.texcoords.push(tc);
        // Fins: the same point at its fin's foot and at the top (tangent.w the foot's
        // height fraction, and 1), once for fins along u and once for fins along v (w + 2),
        // so a fin knows its own plane. The foot stands FIN_DEPTH_M under the top, or on
        // the scalp: fins.frag drops whatever lies deeper, and on a tall afro that was most
        // of every fin, rasterized only to be discarded.
        let foot = fin_foot(h);
        for w in [foot, 1.0, 2.0 + foot, 3.0] {
            mesh.fin_vertices.push(ShellVertex {
                tangent: p.tangent_u.extend(w).to_array(),
                ..v
            });
            mesh.fin_texcoords.push(tc);
        }
    }
    let hairy = |k: usize| points[k].mask > 0.02;
    // Where a fade takes the hair to nothing the shaders give every fragment zero opacity
    // (short_hair_cover): a quad, or a fin, with no such corner is left out, not drawn
    // 15 times to be discarded.
    let shown = |k: usize| hairy(k) && short_hair_cover(heights[k]) > 0.0;
    let solid = |corners: &[u32]| {
        corners.iter().all(|&k| {
            let v = &mesh.vertices[k as usize];
            v.position[3] >= 0.999
                && v.normal[3] >= SHORT_HAIR_M
                && hairline[k as usize] >= HIDDEN_EDGE_M
        })
    };
    // Row by row, each row in patches, so that a patch turned away from the eye can be
    // skipped without changing the order the others draw (and blend) in. The light's maps
    // are soft (opacity over slices several millimetres deep), so every second grid line
    // is detail enough for them; lavapipe pays for every triangle's set-up, visible or not
    // (measured at b08a7aa, 2026-12-13). The coarser grids come in patches too (of
    // the same extent, so fewer quads), for the inside view, and for the shells themselves
    // where their cells look small (GridLevel::for_view).
    use GridLevel::{Coarse, Coarser, Coarsest, Fine};
    for level in [Fine, Coarse, Coarser, Coarsest] {
        let step = level.step();
        let (indices, patches) = match level {
            GridLevel::Fine => (&mut mesh.indices, &mut mesh.patches.patches),
            GridLevel::Coarse => (&mut mesh.light_indices, &mut mesh.patches.coarse),
            GridLevel::Coarser => (&mut mesh.coarser_indices, &mut mesh.patches.coarser),
            GridLevel::Coarsest => (&mut mesh.coarsest_indices, &mut mesh.patches.coarsest),
        };
        for j in (0..n).step_by(step) {
            for pi in (0..n).step_by(SHELL_PATCH) {
                let first = indices.len() as u32;
                let mut corners = Vec::new();
                for i in (pi..(pi + SHELL_PATCH).min(n)).step_by(step) {
                    let (i2, j2) = ((i + step).min(n), (j + step).min(n));
                    if !(j..=j2).any(|jj| (i..=i2).any(|ii| shown(at(ii, jj)))) {
                        continue;
                    }
                    let q = [at(i, j), at(i2, j), at(i2, j2), at(i, j2)].map(|k| k as u32);
                    indices.extend_from_slice(&[q[0], q[2], q[1], q[0], q[3], q[2]]);
                    corners.extend_from_slice(&q);
                }
                let end = indices.len() as u32;
                patches.extend(patch(first, end, corners, solid));
            }
        }
    }
    mesh.patches.roots = mesh
        .vertices
        .iter()
        .map(|v| [v.at(0.0), v.at(1.0)])
        .collect();
    // A fin stands on every grid edge of every second grid line inside the hairline.
    let (mut sum, mut edges) = (0.0, 0usize);
    for j in 0..=n {
        for i in 0..=n {
            let along_u = (i < n && j % 2 == 0).then(|| at(i + 1, j));
            let along_v = (j < n && i % 2 == 0).then(|| at(i, j + 1));
            for (first, a, b) in [(0, at(i, j), along_u), (2, at(i, j), along_v)] {
                let Some(b) = b else { continue };
                if hairy(a) && hairy(b) {
                    sum += points[a].position.distance(points[b].position);
                    edges += 1;
                    if !shown(a) && !shown(b) {
                        continue;
                    }
                    let (a0, a1, b0, b1) = (
                        4 * a as u32 + first,
                        4 * a as u32 + first + 1,
                        4 * b as u32 + first,
                        4 * b as u32 + first + 1,
                    );
                    mesh.fin_indices
                        .extend_from_slice(&[a0, b0, b1, a0, b1, a1]);
                }
            }
        }
    }
    // Fins stand on every second grid line: two grid edges apart.
    mesh.fin_spacing = 2.0 * sum / edges.max(1) as f32;
    hairline_skirt(&mut mesh, n);
    mesh
}

/// Hair at least this tall (m) at the hairline stands a skirt there; it fades in from half
/// of it. Shorter hair ends in the soft hairline alone.
pub const SKIRT_HEIGHT_M: f32 = 0.02;

/// The hairline's skirt: fins standing on the hairline itself (the grid's mask = 0.5
/// contour, by marching squares), root to top. Where tall hair rises from the hairline, the
/// shells end there side by side and, seen from beside the face, showed as the teeth of a
/// comb; the skirt is that side of the volume, the boundary hairs seen side-on.
fn hairline_skirt(mesh: &mut ShellMesh, n: usize) {
    let at = |i: usize, j: usize| j * (n + 1) + i;
    let mask = |k: usize| mesh.vertices[k].position[3] - 0.5;
    // The contour's points, one per crossed grid edge (shared by the two cells beside it, so
    // the skirt has no cracks), and its segments between them.
    let mut points: std::collections::HashMap<(usize, usize), usize> = Default::default();
    let mut crossed: Vec<(ShellVertex, ShellTexcoord)> = Vec::new();
    let mut segments: Vec<(usize, usize)> = Vec::new();
    let mut here = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            here.clear();
            for e in 0..4 {
                let (a, b) = (c[e], c[(e + 1) % 4]);
                let (ma, mb) = (mask(a), mask(b));
                if (ma < 0.0) != (mb < 0.0) {
                    let key = (a.min(b), a.max(b));
                    let k = *points.entry(key).or_insert_with(|| {
                        let (lo, hi) = key;
                        let t = mask(lo) / (mask(lo) - mask(hi));
                        crossed.push(blend_vertex(mesh, lo, hi, t));
                        crossed.len() - 1
                    });
                    here.push(k);
                }
            }
            for pair in here.chunks_exact(2) {
                segments.push((pair[0], pair[1]));
            }
        }
    }
    // Each point's skirt normal: across the contour, from its segments' directions.
    let pos = |k: usize| Vec3::from_slice(&crossed[k].0.position[..3]);
    let mut along = vec![Vec3::ZERO; crossed.len()];
    for &(a, b) in &segments {
        let mut d = pos(b) - pos(a);
        // Turn every segment the same way round as the first at its point.
        for k in [a, b] {
            if along[k].dot(d) < 0.0 {
                d = -d;
            }
        }
        along[a] += d;
        along[b] += d;
    }
    let arc = contour_arc_length(&segments, crossed.len(), pos);
    // Only where the hair is tall enough; a point gets its two fin vertices (root, top) when
    // a kept segment first uses it.
    let mut vertex_of: Vec<Option<u32>> = vec![None; crossed.len()];
    for (a, b) in segments {
        if crossed[a].0.normal[3].max(crossed[b].0.normal[3]) < 0.5 * SKIRT_HEIGHT_M {
            continue;
        }
        let [a0, b0] = [a, b].map(|k| {
            *vertex_of[k].get_or_insert_with(|| {
                let (v, mut tc) = crossed[k];
                // Fins find their place along their own line from the texcoords; the
                // skirt's line is the contour (see fins.vert).
                tc.st[2] = arc[k];
                let plane = along[k]
                    .cross(Vec3::from_slice(&v.normal[..3]))
                    .normalize_or(Vec3::from_slice(&v.tangent[..3]));
                let first = mesh.fin_vertices.len() as u32;
                for w in [4.0, 5.0] {
                    let mut v = v;
                    v.position[3] = smoothstep(0.5 * SKIRT_HEIGHT_M, SKIRT_HEIGHT_M, v.normal[3]);
                    v.tangent = plane.extend(w).to_array();
                    mesh.fin_vertices.push(v);
                    mesh.fin_texcoords.push(tc);
                }
                first
            })
        });
        // Root and top at a, then at b.
        mesh.fin_indices
            .extend_from_slice(&[a0, b0, b0 + 1, a0, b0 + 1, a0 + 1]);
    }
}

/// Each contour point's distance (mm) along its contour from one end (or, on a closed
/// loop, from an arbitrary start), walking the segments between `count` points at `pos`.
fn contour_arc_length(
    segments: &[(usize, usize)],
    count: usize,
    pos: impl Fn(usize) -> Vec3,
) -> Vec<f32> {
    let mut next = vec![Vec::new(); count];
    for &(a, b) in segments {
        next[a].push(b);
        next[b].push(a);
    }
    let mut arc = vec![f32::NAN; count];
    // Chains from their ends first, then what is left (loops).
    let starts = (0..count).filter(|&k| next[k].len() == 1).chain(0..count);
    for start in starts.collect::<Vec<_>>() {
        if !arc[start].is_nan() {
            continue;
        }
        let (mut at, mut s) = (start, 0.0);
        arc[at] = s;
        while let Some(&b) = next[at].iter().find(|&&b| arc[b].is_nan()) {
            s += 1000.0 * pos(at).distance(pos(b));
            arc[b] = s;
            at = b;
        }
    }
    arc
}

/// The vertex a fraction `t` of the way from grid vertex `a` to `b`, and its texcoords.
fn blend_vertex(mesh: &ShellMesh, a: usize, b: usize, t: f32) -> (ShellVertex, ShellTexcoord) {
    let (va, vb) = (&mesh.vertices[a], &mesh.vertices[b]);
    let mix4 = |x: [f32; 4], y: [f32; 4]| Vec4::from(x).lerp(Vec4::from(y), t).to_array();
    let normal = {
        let d = Vec3::from_slice(&va.normal[..3]).lerp(Vec3::from_slice(&vb.normal[..3]), t);
        d.normalize_or(Vec3::Y)
            .extend(va.normal[3] + (vb.normal[3] - va.normal[3]) * t)
            .to_array()
    };
    let surface = |lo: usize| {
        let n = |v: &ShellVertex| oct_decode(Vec2::new(v.surface[lo], v.surface[lo + 1]));
        oct_encode(n(va).lerp(n(vb), t).normalize_or(n(va)))
    };
    let (s0, s1) = (surface(0), surface(2));
    let v = ShellVertex {
        position: mix4(va.position, vb.position),
        normal,
        tangent: mix4(va.tangent, vb.tangent),
        surface: [s0.x, s0.y, s1.x, s1.y],
    };
    let tc = ShellTexcoord {
        st: mix4(mesh.texcoords[a].st, mesh.texcoords[b].st),
    };
    (v, tc)
}
