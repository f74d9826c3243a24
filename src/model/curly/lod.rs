//! The shell mesh's levels of detail: patches culled by the way they face, the shells
//! hidden under opaque hair, the grids a view draws over, and how many shells a view needs.

use super::CurlyParams;
use glam::Vec3;

/// Quads in a culling patch, a run along one row of the shell grid. Smaller patches cull
/// closer to the silhouette but cost more draws.
pub const SHELL_PATCH: usize = 8;

/// Below this cosine between a shell surface normal over a grid vertex and the way to the eye, the
/// shells there are turned away. The shell shader discards below 0; the margin covers the
/// interpolation between vertices with room to spare (its error is about the grid spacing
/// times the normals' change across a cell, microns against centimetres).
const PATCH_FACING_MARGIN: f32 = 0.05;

/// Whether a fin with these corners (world position and shell surface normal) can show
/// from `eye`. Fins fade out where the shells' facing (the cosine between their normal and
/// the way to the eye) passes FIN_FACING either way; the margin covers the
/// interpolation between corners.
pub fn fin_may_show(corners: &[(Vec3, Vec3); 4], eye: Vec3) -> bool {
    let limit = crate::shared::FIN_FACING + PATCH_FACING_MARGIN;
    let facing = corners.map(|(p, d)| d.dot((eye - p).normalize_or_zero()));
    !(facing.iter().all(|&f| f > limit) || facing.iter().all(|&f| f < -limit))
}

/// A patch of the shell grid (a run of quads along a row): triangles `first..first + count`
/// of the index list, and the grid vertices they use.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShellPatch {
    /// First index of its triangles.
    pub first: u32,
    /// How many indices.
    pub count: u32,
    /// The grid vertices its triangles use, ascending.
    pub vertices: Vec<u32>,
    /// Whether the hair over all of them is whole (well inside the hairline, and no shorter
    /// than SHORT_HAIR_M), so that its deep shells lie under opaque hair
    /// ([`hidden_layers`]).
    pub solid: bool,
}

/// The shell mesh's patches with what culling them needs: each grid vertex's scalp point
/// and shell surface normals.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShellPatches {
    /// The patches, in index order.
    pub patches: Vec<ShellPatch>,
    /// The patches of the coarser triangles (`ShellMesh::light_indices`), in their order.
    pub coarse: Vec<ShellPatch>,
    /// The patches of every fourth grid line (`ShellMesh::coarser_indices`), in their
    /// order.
    pub coarser: Vec<ShellPatch>,
    /// The patches of every eighth (`ShellMesh::coarsest_indices`), in their order.
    pub coarsest: Vec<ShellPatch>,
    /// Every grid vertex's point and surface normal at the scalp and at the outer shell.
    pub(super) roots: Vec<[(Vec3, Vec3); 2]>,
}

/// Indices `(first, count)` of an index list.
pub type IndexRange = (u32, u32);

/// Appends patch `p`'s triangles to `ranges`, joining the last range when they follow it.
fn merge_range(ranges: &mut Vec<IndexRange>, p: &ShellPatch) {
    match ranges.last_mut() {
        Some(last) if last.0 + last.1 == p.first => last.1 += p.count,
        _ => ranges.push((p.first, p.count)),
    }
}

/// A patch of triangles `first..end` of an index list over grid vertices `corners`, or
/// none if it has no triangles; `solid` tells from its (sorted, distinct) vertices whether
/// its hair is whole.
pub(super) fn patch(
    first: u32,
    end: u32,
    mut corners: Vec<u32>,
    solid: impl Fn(&[u32]) -> bool,
) -> Option<ShellPatch> {
    corners.sort_unstable();
    corners.dedup();
    (end > first).then(|| ShellPatch {
        first,
        count: end - first,
        solid: solid(&corners),
        vertices: corners,
    })
}

/// Optical depth, seen face-on, above which the shells of a solid patch are hidden: the
/// estimate below is of the mean, and gaps between coils run deep, so it keeps a wide
/// margin (e^-16 of the light gets through on average).
const HIDDEN_DEPTH: f32 = 16.0;

/// How far inside the hairline (m) hair must be for its deep shells to be hidden: nearer,
/// the eye can look in through the volume's side (the skirt) and along them.
pub(super) const HIDDEN_EDGE_M: f32 = 0.03;

/// How many of the innermost layers of `p`'s shells lie under opaque hair wherever the hair
/// is whole: their patches there are not drawn ([`ShellPatch::solid`]). Counted from the
/// outer shell down, each layer adds the optical depth of its slab seen face-on: the strands
/// still growing through it (tips end over the top COIL_TIP_SPREAD of the height), each as
/// wide as its thickness over the coil's horizontal run (2π r per pitch) across the slab.
/// The image does not change (tests/curly.rs compares with every shell drawn).
pub fn hidden_layers(p: &CurlyParams) -> u32 {
    let slab = p.height / p.shells.max(1) as f32;
    let run = (std::f32::consts::TAU * p.coil_radius / p.pitch.max(1e-3)).max(1.0);
    let full = p.density / 100.0 * p.thickness * run * slab;
    let mut depth = 0.0;
    for layer in (0..p.shells).rev() {
        if depth >= HIDDEN_DEPTH {
            return layer + 1;
        }
        let f = (layer as f32 + 0.5) / p.shells as f32;
        let growing = ((1.0 - f) / crate::shared::COIL_TIP_SPREAD).clamp(0.0, 1.0);
        depth += full * growing;
    }
    0
}

/// Shells for hair `height_mm` tall: about [`SHELL_SPACING_MM`] apart, at least 16 (the
/// paper's), at most `MAX_SHELLS`.
pub fn shells_for_height(height_mm: f32) -> u32 {
    let n = (height_mm / SHELL_SPACING_MM).ceil() as u32;
    n.clamp(16, crate::shared::MAX_SHELLS)
}

/// The spacing (mm) that [`shells_for_height`] aims at.
pub const SHELL_SPACING_MM: f32 = 1.0;

/// The widest a cell of a coarser shell grid may look, in pixels, for the shells to be
/// drawn over it ([`GridLevel::for_view`]). The shells' surface is smooth, and what varies
/// across it (the hairline's mask, the height, the shadows per vertex) varies over
/// centimetres; the coils come from the textures. lavapipe, though, shades pixels in
/// blocks, a triangle at a time: triangles of a pixel or two cost it several times their
/// pixels (measured at a47d345, 2026-12-20).
pub const COARSE_GRID_PIXELS: f32 = 16.0;

/// Which of the shell mesh's four grids a view draws the shells over: every grid line,
/// every second (`ShellMesh::light_indices`, a quarter of the triangles) or every fourth
/// (`ShellMesh::coarser_indices`, a sixteenth) or every eighth (`coarsest_indices`, a
/// sixty-fourth), all over the same vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum GridLevel {
    /// Every grid line.
    Fine,
    /// Every second.
    Coarse,
    /// Every fourth.
    Coarser,
    /// Every eighth.
    Coarsest,
}

impl GridLevel {
    /// The coarsest grid whose cells look at most [`COARSE_GRID_PIXELS`] wide, where the
    /// fine grid's cells are `fine_cell` and a pixel `pixel` (both m, at the hair), and at
    /// least `at_least`.
    pub fn for_view(fine_cell: f32, pixel: f32, at_least: GridLevel) -> GridLevel {
        let fits = |level: GridLevel| level.step() as f32 * fine_cell <= COARSE_GRID_PIXELS * pixel;
        [GridLevel::Coarsest, GridLevel::Coarser, GridLevel::Coarse]
            .into_iter()
            .find(|&l| fits(l))
            .unwrap_or(GridLevel::Fine)
            .max(at_least)
    }

    /// Fine grid lines per cell.
    pub fn step(self) -> usize {
        match self {
            GridLevel::Fine => 1,
            GridLevel::Coarse => 2,
            GridLevel::Coarser => 4,
            GridLevel::Coarsest => 8,
        }
    }
}

/// Fewest shells drawn at a distance (the paper needs about 12 for the volume to read).
pub const LOD_MIN_SHELLS: u32 = 12;

/// Most shells drawn seen from inside (turned away from the eye), behind the others. That
/// is where the eye looks past the hairline into the volume (up under an overhang, or at
/// the inner side of hair hanging beside the face): there, nothing nearer covers them.
/// Only hair tall enough for a skirt ([`SKIRT_HEIGHT_M`](super::SKIRT_HEIGHT_M)) has an inside to see.
/// Most of them lie behind nearer hair or the head, so a few do, over the coarser grid of
/// the light's maps (lavapipe pays for every triangle drawn).
pub const INSIDE_SHELLS: u32 = 4;

/// How many of `shells` shells to draw where one pixel spans `pixel_m` metres at the hair:
/// one per pixel of the hair's `height_m` thickness (so spacing stays about a pixel), at
/// least [`LOD_MIN_SHELLS`], at most all. Each drawn shell is as opaque as the shells it
/// stands for, and the count changes one shell at a time as the view moves, so nothing
/// pops.
pub fn lod_shells(shells: u32, height_m: f32, pixel_m: f32) -> u32 {
    let wanted = (height_m / pixel_m.max(1e-9)).ceil();
    (wanted.min(shells as f32) as u32)
        .max(LOD_MIN_SHELLS.min(shells))
        .max(1)
}

impl ShellPatches {
    /// The middle of the hair-bearing scalp (the mean of the grid's scalp points).
    pub fn centre(&self) -> Vec3 {
        let sum: Vec3 = self.roots.iter().map(|r| r[0].0).sum();
        sum / self.roots.len().max(1) as f32
    }

    /// Whether any shell over grid vertex `k` can face `eye` (or, `away`, turn away from
    /// it): the innermost or the outermost does (the shells' points and normals between
    /// blend the two).
    fn may_face(&self, k: u32, eye: Vec3, away: bool) -> bool {
        let sign = if away { -1.0 } else { 1.0 };
        self.roots[k as usize].iter().any(|&(p, n)| {
            let to_eye = eye - p;
            sign * n.dot(to_eye) >= -PATCH_FACING_MARGIN * to_eye.length()
        })
    }

    /// Index ranges `(first, count)` of the patches that can face `eye`, runs of adjacent
    /// patches merged. The shell shader discards every fragment of the others: their
    /// surface normal turns away from the eye at every vertex.
    pub fn facing_ranges(&self, eye: Vec3) -> Vec<(u32, u32)> {
        self.view_ranges(eye, GridLevel::Fine).0
    }

    /// The facing ranges, and those of them without the solid patches: what the shells
    /// under opaque hair still draw ([`hidden_layers`]). One pass over the patches of the
    /// grid `level` (ranges into its index list, [`GridLevel`]).
    pub fn view_ranges(&self, eye: Vec3, level: GridLevel) -> (Vec<IndexRange>, Vec<IndexRange>) {
        let (mut facing, mut thin) = (Vec::new(), Vec::new());
        let patches = match level {
            GridLevel::Fine => &self.patches,
            GridLevel::Coarse => &self.coarse,
            GridLevel::Coarser => &self.coarser,
            GridLevel::Coarsest => &self.coarsest,
        };
        for p in patches {
            if p.vertices.iter().any(|&k| self.may_face(k, eye, false)) {
                merge_range(&mut facing, p);
                if !p.solid {
                    merge_range(&mut thin, p);
                }
            }
        }
        (facing, thin)
    }

    /// Index ranges of the coarse patches (into `ShellMesh::light_indices`) that can turn
    /// away from `eye`: those the shells' inside view draws ([`INSIDE_SHELLS`]).
    pub fn away_ranges(&self, eye: Vec3) -> Vec<(u32, u32)> {
        let mut ranges = Vec::new();
        for p in &self.coarse {
            if p.vertices.iter().any(|&k| self.may_face(k, eye, true)) {
                merge_range(&mut ranges, p);
            }
        }
        ranges
    }
}
