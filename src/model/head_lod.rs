//! Levels of detail for a head mesh: coarser index lists over the same vertices, made by
//! meshoptimizer's edge-collapse simplifier, each with the geometric error it costs.
//!
//! On lavapipe a head whose triangles are a pixel or two across pays for every triangle's
//! 4×4 pixel blocks, many times over its pixels; a level whose error is well under a pixel
//! looks the same for a fraction of the triangles. The eyes, the lips and a bust's flat cut
//! are locked, so the face keeps every vertex it has; under hair, so is the scalp inside
//! the hairline, since hair touches it and a surface moved by a fraction of a pixel still
//! hides or bares roots.

use super::head::Mesh;
use crate::shared::SURFACE_EYE_MIN;
use meshopt::{SimplifyOptions, VertexDataAdapter};

/// One level: which triangles it draws and how far (m) its surface strays from the full
/// mesh's, at most (normals and the hair mask counted in with it).
#[derive(Debug, Clone, Default)]
pub struct HeadLod {
    /// Triangle indices into the full mesh's vertices, ordered for the vertex cache.
    pub indices: Vec<u32>,
    /// Largest deviation from the full mesh, metres (0 for the full mesh).
    pub error_m: f32,
}

/// Each level keeps about this share of the one before's triangles: close steps, so that a
/// view gets nearly the coarsest mesh its pixels allow.
const LEVEL_RATIO: f32 = 0.8;

/// Levels after the full mesh, at most (the last about a sixth of its triangles).
const COARSER_LEVELS: usize = 8;

/// No level strays further than this (m): coarser heads look wrong at any size.
const MAX_ERROR_M: f32 = 0.003;

/// How much the simplifier weighs a normal's and the hair mask's change, against the
/// position's (relative to the mesh's size): shading changes count as a shape change would.
const NORMAL_WEIGHT: f32 = 0.5;
const MASK_WEIGHT: f32 = 0.5;

/// Hairline mask above which a vertex is kept under hair.
pub const HAIRLINE_KEPT: f32 = 0.01;

/// Whether the vertex of surface code `s` is kept wherever it is: lips (below 0), eyes and
/// the cut (above [`SURFACE_EYE_MIN`]; [`SURFACE_CUT`](crate::shared::SURFACE_CUT) is the
/// largest code).
fn locked(s: f32) -> bool {
    !(0.0..=SURFACE_EYE_MIN).contains(&s)
}

/// The mesh's levels of detail, finest first: the full mesh, then each coarser level while
/// it still drops a twentieth of the triangles. `mask` is the hairline mask per vertex;
/// with `hair`, the vertices inside the hairline are kept too.
pub fn head_lods(mesh: &Mesh, mask: &[f32], hair: bool) -> Vec<HeadLod> {
    let n = mesh.positions.len();
    let full = HeadLod {
        indices: meshopt::optimize_vertex_cache(&mesh.indices, n),
        error_m: 0.0,
    };
    let positions: Vec<[f32; 3]> = mesh.positions.iter().map(|p| p.to_array()).collect();
    let Ok(adapter) = VertexDataAdapter::new(meshopt::typed_to_bytes(&positions), 12, 0) else {
        return vec![full];
    };
    let scale = meshopt::simplify_scale(&adapter);
    let attributes: Vec<f32> = (0..n)
        .flat_map(|i| {
            let nrm = mesh.normals[i];
            [nrm.x, nrm.y, nrm.z, mask.get(i).copied().unwrap_or(0.0)]
        })
        .collect();
    let weights = [NORMAL_WEIGHT, NORMAL_WEIGHT, NORMAL_WEIGHT, MASK_WEIGHT];
    let locks: Vec<bool> = (0..n)
        .map(|i| {
            let scalp = hair && mask.get(i).is_some_and(|&m| m > HAIRLINE_KEPT);
            scalp || locked(mesh.surface.get(i).copied().unwrap_or(0.0))
        })
        .collect();
    let mut levels = vec![full];
    let mut target = mesh.indices.len();
    for _ in 0..COARSER_LEVELS {
        target = ((target as f32 * LEVEL_RATIO) as usize / 3) * 3;
        let mut error = 0.0;
        let indices = meshopt::simplify_with_attributes_and_locks(
            &mesh.indices,
            &adapter,
            &attributes,
            &weights,
            std::mem::size_of::<[f32; 4]>(),
            &locks,
            target,
            f32::MAX,
            SimplifyOptions::None,
            Some(&mut error),
        );
        let previous = levels.last().map_or(0, |l| l.indices.len());
        let shrunk = (indices.len() as f32) < previous as f32 * 0.95;
        if indices.is_empty() || !shrunk || error * scale > MAX_ERROR_M {
            break;
        }
        levels.push(HeadLod {
            indices: meshopt::optimize_vertex_cache(&indices, n),
            error_m: error * scale,
        });
    }
    levels
}

/// `indices` (triangles) without those whose three vertices are all `hidden`.
pub fn without_hidden(indices: &[u32], hidden: &[bool]) -> Vec<u32> {
    let is_hidden = |&v: &u32| hidden.get(v as usize) == Some(&true);
    indices
        .chunks_exact(3)
        .filter(|t| !t.iter().all(is_hidden))
        .flatten()
        .copied()
        .collect()
}

/// The coarsest of levels with errors `errors` (finest first, as [`head_lods`] gives them)
/// that strays at most `allowed_m` metres; the finest if none does.
pub fn coarsest_within(errors: impl IntoIterator<Item = f32>, allowed_m: f32) -> usize {
    errors
        .into_iter()
        .enumerate()
        .filter(|&(_, e)| e <= allowed_m)
        .map(|(i, _)| i)
        .last()
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::without_hidden;

    #[test]
    fn only_triangles_hidden_at_every_corner_are_left_out() {
        // Two triangles sharing the edge 1–2: vertices 1, 2 and 3 hidden, 0 not.
        let hidden = [false, true, true, true];
        assert_eq!(without_hidden(&[0, 1, 2, 1, 3, 2], &hidden), vec![0, 1, 2]);
        // Nothing hidden keeps everything; a vertex past `hidden` counts as shown.
        assert_eq!(without_hidden(&[1, 3, 2], &[false; 4]), vec![1, 3, 2]);
        assert_eq!(without_hidden(&[1, 3, 7], &hidden), vec![1, 3, 7]);
    }
}
