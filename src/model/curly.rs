//! Natural curly hair (paper §3.1): coil parameters, the shell mesh laid over the scalp,
//! the fins at its edges, and the per-style shape map. The textures themselves are grown on
//! the GPU (`glsl/curly/shell_gen/shell_gen.comp`); the CPU only sets parameters.

use super::scalp::{Scalp, ScalpPoint};
use super::smoothstep;
use crate::shared::SHORT_HAIR_M;
use glam::{Vec2, Vec3, Vec4};

/// Type-4 curl patterns. Coil sizes follow Lifted Curls (Shi et al., SCA 2023: type-4 coil
/// radius ≤ 5 mm); densities follow Loussouarn 2001 (African scalps, 190 ± 40 hairs/cm²,
/// range 90–290) with trichoscopy's 148–160/cm² (PMC6219221) for the looser pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoilType {
    /// Loose S-coils, about 5 mm across.
    T4a,
    /// Tighter Z-shaped coils, about 3 mm across.
    T4b,
    /// The tightest coils, about 2 mm across, densely packed.
    T4c,
}

/// How the shells are shaded (paper Fig. 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShellShading {
    /// Flat colour (Fig. 7a).
    Unlit,
    /// Lower layers darkened, no lighting (Fig. 7b).
    SelfShadow,
    /// Illumination model and self-shadowing (Fig. 7c).
    Full,
}

impl ShellShading {
    /// The `SHELL_*` value of `glsl/common/shared.glsl`.
    pub fn shader_value(self) -> u32 {
        match self {
            ShellShading::Unlit => crate::shared::SHELL_UNLIT,
            ShellShading::SelfShadow => crate::shared::SHELL_SELF_SHADOW,
            ShellShading::Full => crate::shared::SHELL_FULL,
        }
    }
}

/// The overall shape of a curly style: an outer surface, from which each shell's height
/// over every scalp point follows (`height` is its thickness where it is fullest).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurlyShape {
    /// A short natural cut of even height (Fig. 1a; a teeny weeny afro at 2–3 cm).
    Short,
    /// A round afro: the outer surface is an ellipsoid around the cranium, `height` out
    /// from the crown, reaching down over the ears to the nape.
    Afro,
    /// A tapered afro: round and full on top, tapering to short at the sides and nape.
    Tapered,
    /// A high-top fade: a tall, flat-topped block over sides faded to the skin.
    HighTop,
    /// A fade: full on top, with a visible gradient down to the skin at the sides and nape.
    Fade,
    /// An afro puff: hair gathered into a ball on the back of the crown, `height` thick
    /// at its fullest; elsewhere the hair lies slicked back.
    Puff,
    /// Two afro puffs, one on each side of the crown.
    Puffs,
}

impl CurlyShape {
    /// Whether the shape fades to the skin somewhere, so the scalp under it must show
    /// through where its hair is short (see [`scalp_cover`]).
    pub fn fades(self) -> bool {
        matches!(self, CurlyShape::HighTop | CurlyShape::Fade)
    }

    /// How far hair low on the sides and back bends down (0: not at all): an afro's,
    /// combed out, hangs down over the ears and the nape under its own weight, so the
    /// volume rounds under beside the face instead of ending in a brim.
    pub fn droop(self) -> f32 {
        match self {
            CurlyShape::Afro => 1.6,
            _ => 0.0,
        }
    }
}

/// Parameters of curly hair, in millimetres where they are lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurlyParams {
    /// Coil radius.
    pub coil_radius: f32,
    /// Coil pitch (height per turn).
    pub pitch: f32,
    /// Strand diameter.
    pub thickness: f32,
    /// Strands per cm² of scalp.
    pub density: f32,
    /// Side of one texture tile.
    pub tile: f32,
    /// Hair height at the tallest.
    pub height: f32,
    /// Variation of radius, pitch and lean, 0..1.
    pub randomness: f32,
    /// Looser coil over this many mm near the scalp.
    pub spongy: f32,
    /// Phase locking into clumps, 0..1.
    pub clumping: f32,
    /// Strands per clump.
    pub clump_size: f32,
    /// Probability that a strand skips half a period (frizz).
    pub skip: f32,
    /// Probability that a strand's curl reverses (switchback).
    pub switchback: f32,
    /// Number of shells.
    pub shells: u32,
    /// Shape of the style.
    pub shape: CurlyShape,
    /// Fig. 7 shading mode.
    pub shading: ShellShading,
    /// Brightness of the innermost shell relative to the outermost (self-shadowing, §4.1).
    pub shadow_floor: f32,
    /// Exponent of the ramp from the floor to 1 across the shells.
    pub shadow_gamma: f32,
    /// Silhouette fins on (Lengyel 2001).
    pub fins: bool,
    /// Stray coils per cm² of scalp standing out past the outer shell: the frizz halo
    /// ([`super::frizz`]). 0: none, as in the paper.
    pub frizz: f32,
    /// Laid edges: baby hairs smoothed flat in swirls along the front hairline
    /// ([`super::frizz::edges`]).
    pub edges: bool,
    /// A crisp line-up: the hair ends sharply at the hairline at full height, as a barber
    /// cuts a fade's edge, instead of thinning out over the last few millimetres.
    pub line_up: bool,
    /// Draw as explicit coiled strands instead of shells (for comparison).
    pub explicit: bool,
}

impl CoilType {
    /// Measured coil geometry and density for the pattern.
    pub fn params(self) -> CurlyParams {
        let (coil_radius, pitch, density) = match self {
            CoilType::T4a => (2.5, 6.0, 160.0),
            CoilType::T4b => (1.5, 4.0, 190.0),
            CoilType::T4c => (1.0, 2.5, 230.0),
        };
        CurlyParams {
            coil_radius,
            pitch,
            thickness: 0.09,
            density,
            tile: 8.0,
            height: 12.0,
            randomness: 0.5,
            spongy: 2.0,
            clumping: 0.6,
            clump_size: 6.0,
            skip: 0.15,
            switchback: 0.1,
            shells: 16,
            shape: CurlyShape::Short,
            shading: ShellShading::Full,
            shadow_floor: 0.25,
            shadow_gamma: 1.0,
            fins: true,
            line_up: false,
            edges: false,
            frizz: 0.0,
            explicit: false,
        }
    }
}

/// Push constants of the shell generation pass (64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ShellGenParams {
    /// Tile side, mm.
    pub tile: f32,
    /// Hair height, mm.
    pub height: f32,
    /// Coil radius, mm.
    pub coil_radius: f32,
    /// Pitch, mm.
    pub pitch: f32,
    /// Strand diameter, mm.
    pub thickness: f32,
    /// Variation 0..1.
    pub randomness: f32,
    /// Spongy region, mm.
    pub spongy: f32,
    /// Phase locking 0..1.
    pub clumping: f32,
    /// Half-period skip probability.
    pub skip: f32,
    /// Switchback probability.
    pub switchback: f32,
    /// Strands in the tile.
    pub strands: u32,
    /// Clumps in the tile.
    pub clumps: u32,
    /// Shells.
    pub shells: u32,
    /// Seed.
    pub seed: u32,
    /// Padding.
    pub pad: [u32; 2],
}

impl CurlyParams {
    /// Strands in one tile: half of the density's, because the shell shader overlays the
    /// tile with a rotated copy of itself to hide repetition.
    pub fn strands_per_tile(&self) -> u32 {
        (0.5 * self.density * (self.tile / 10.0).powi(2))
            .round()
            .max(1.0) as u32
    }

    /// The generation pass's push constants.
    pub fn gen_params(&self, seed: u32) -> ShellGenParams {
        let strands = self.strands_per_tile();
        ShellGenParams {
            tile: self.tile,
            height: self.height,
            coil_radius: self.coil_radius,
            pitch: self.pitch,
            thickness: self.thickness,
            randomness: self.randomness,
            spongy: self.spongy,
            clumping: self.clumping,
            skip: self.skip,
            switchback: self.switchback,
            strands,
            clumps: ((strands as f32 / self.clump_size.max(1.0)).ceil() as u32).max(1),
            shells: self.shells,
            seed,
            pad: [0; 2],
        }
    }
}

/// One vertex of the shell and fin meshes (64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ShellVertex {
    /// Scalp position, w = hairline mask.
    pub position: [f32; 4],
    /// Offset direction (the way the hair grows), w = local hair height in metres.
    pub normal: [f32; 4],
    /// Tangent along +u (xyz); w = how far up the fin this vertex is (0 or 1), plus 2 on
    /// fins that run along v, plus 4 on the hairline's skirt, whose xyz is then the normal
    /// of its plane.
    pub tangent: [f32; 4],
    /// The shells' surface normal, octahedral-coded: at the scalp (xy) and at the outer
    /// shell (zw). It differs from the offset direction where hair leans or droops, or its
    /// height changes; facing (opacity, fins, culling) follows the surface.
    pub surface: [f32; 4],
}

/// A unit vector in two numbers (octahedral mapping), as `oct_decode` in
/// glsl/curly/shells/shell_common.glsl reads it.
pub fn oct_encode(n: Vec3) -> Vec2 {
    let p = Vec2::new(n.x, n.y) / (n.x.abs() + n.y.abs() + n.z.abs()).max(1e-12);
    if n.z >= 0.0 {
        p
    } else {
        (Vec2::ONE - Vec2::new(p.y.abs(), p.x.abs())) * Vec2::new(sign(p.x), sign(p.y))
    }
}

/// The inverse of [`oct_encode`].
pub fn oct_decode(e: Vec2) -> Vec3 {
    let z = 1.0 - e.x.abs() - e.y.abs();
    let t = (-z).max(0.0);
    Vec3::new(e.x - t * sign(e.x), e.y - t * sign(e.y), z).normalize()
}

fn sign(x: f32) -> f32 {
    if x >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// The height fraction of a fin's foot where the hair is `height_m` tall: FIN_DEPTH_M
/// under the outer shell (`fins.frag` drops every fragment deeper), or the scalp.
pub fn fin_foot(height_m: f32) -> f32 {
    (1.0 - crate::shared::FIN_DEPTH_M / height_m.max(1e-9)).max(0.0)
}

impl ShellVertex {
    /// A fin vertex's point (its fin's foot, or its top) and the shells' surface normal
    /// there, as `fins.vert` computes them.
    pub fn fin_corner(&self) -> (Vec3, Vec3) {
        self.at(self.tangent[3] % 2.0)
    }

    /// Whether this fin vertex is on the hairline's skirt (tangent.w 4 or 5), which shows
    /// whenever it is seen broadside, at its full height.
    pub fn is_skirt(&self) -> bool {
        self.tangent[3] > 3.5
    }

    /// The point `frac` of the way up the hair here (0 the scalp, 1 the outer shell) and
    /// the shell surface's normal there, as `shells.vert` computes them.
    pub fn at(&self, frac: f32) -> (Vec3, Vec3) {
        let p = Vec3::from_slice(&self.position[..3]);
        let d = Vec3::from_slice(&self.normal[..3]);
        let scalp = oct_decode(Vec2::new(self.surface[0], self.surface[1]));
        let top = oct_decode(Vec2::new(self.surface[2], self.surface[3]));
        (
            p + d * (self.normal[3] * frac),
            scalp.lerp(top, frac).normalize_or(d),
        )
    }
}

/// Texture coordinates in tiles, appended per vertex (16 bytes, second stream).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ShellTexcoord {
    /// Tile coordinates (s, t), then scalp coordinates (u, v).
    pub st: [f32; 4],
}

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
    roots: Vec<[(Vec3, Vec3); 2]>,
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
fn patch(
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
const HIDDEN_EDGE_M: f32 = 0.03;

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
/// pixels (docs/PERFORMANCE.md, the shell grid levels).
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
/// Only hair tall enough for a skirt ([`SKIRT_HEIGHT_M`]) has an inside to see.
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

/// Grid resolution of the shell mesh over scalp coordinates.
pub const SHELL_GRID: usize = crate::shared::SHELL_GRID as usize;

/// Distance over the head from the hairline (m) at which a style reaches its full height.
pub const HAIRLINE_RAMP: f32 = 0.03;

/// Local hair height (m) of a shape at a scalp point `hairline_m` metres inside the hairline.
/// Near the hairline the hair is shorter, so a tall style slopes down to the skin instead of
/// ending in a wall or a step.
/// With a line-up the ramp is a few millimetres, a barber's crisp edge.
pub fn shape_height(params: &CurlyParams, scalp: &Scalp, uv: Vec2, hairline_m: f32) -> f32 {
    let ramp = if params.line_up {
        LINE_UP_RAMP
    } else {
        HAIRLINE_RAMP
    };
    let t = (hairline_m / ramp).clamp(0.0, 1.0);
    // A tall style's hair is long at the hairline too, combed out into the volume.
    let floor = match params.shape {
        // An afro is combed out from the very hairline over the ears and at the nape, so
        // its volume hangs down there instead of leaving a brim; around the face it rises
        // from the hairline.
        CurlyShape::Afro => 0.35 + 0.55 * side_of_head(&scalp.sample(uv)),
        _ => (0.2 + params.height / 200.0).min(0.6),
    };
    let edge = floor + (1.0 - floor) * t * t * (3.0 - 2.0 * t);
    edge * shape_profile(params.shape, params.height / 1000.0, scalp, uv)
}

/// Distance over the head from the hairline (m) over which a line-up reaches full height.
pub const LINE_UP_RAMP: f32 = 0.004;

/// How much of the scalp under curly hair at `uv` takes the hair's colour: 1 where the
/// hair is thick enough to hide it, falling to 0 where a fade takes it to the skin, as the
/// shells thin out (`short_hair_cover` in glsl/curly/shells/shell_common.glsl).
pub fn scalp_cover(params: &CurlyParams, scalp: &Scalp, uv: Vec2) -> f32 {
    if !params.shape.fades() {
        return 1.0;
    }
    let h = shape_profile(params.shape, params.height / 1000.0, scalp, uv);
    short_hair_cover(h)
}

/// How much of its full density curly hair `h` (m) tall shows: short hair is sparse, so a
/// fade shows a gradient to the skin (twin of `short_hair_cover` in
/// glsl/curly/shells/shell_common.glsl).
pub fn short_hair_cover(h: f32) -> f32 {
    smoothstep(0.125 * SHORT_HAIR_M, SHORT_HAIR_M, h)
}

/// The direction shells are offset along at a scalp point. The surface normal alone folds
/// the offset surface over the temples and behind the ears, where the head is concave;
/// leaning towards the ray from the cranium's centre keeps tall styles fold-free, because
/// the cranium is star-shaped about its centre.
/// Drooping hair (the sides and back of an afro) leans from a centre raised above the
/// cranium's and bends down more the lower it grows, so neighbouring directions spread
/// apart downwards and the offset stays fold-free; over the forehead it does neither, so
/// the front stands out over the face rather than down into it.
fn shell_direction(p: &ScalpPoint, head: &super::head::Head, height_m: f32, droop: f32) -> Vec3 {
    let s = head.scale;
    let side = side_of_head(p);
    let centre = head.cranium_center() + Vec3::Y * (0.05 * s * side * droop.min(1.0));
    let radial = (p.position - centre).normalize_or(p.normal);
    let lean = (height_m / 0.02).clamp(0.0, 1.0) * 0.7;
    let d = p.normal.lerp(radial, lean).normalize_or(p.normal);
    let below = smoothstep(-0.05 * s, 0.02 * s, centre.y - 0.05 * s - p.position.y);
    (d - Vec3::Y * (droop * below * side)).normalize_or(d)
}

/// 0 on scalp facing forwards (the forehead), 1 on the sides and back.
fn side_of_head(p: &ScalpPoint) -> f32 {
    1.0 - smoothstep(0.2, 0.75, p.normal.z)
}

/// Geodesic distance (m) of every grid point to the nearest bald one, by chamfer passes
/// over the grid with world-space edge lengths (the scalp's (u, v) is far from isometric).
fn hairline_distance(points: &[ScalpPoint], n: usize) -> Vec<f32> {
    let at = |i: usize, j: usize| j * (n + 1) + i;
    let mut d: Vec<f32> = points
        .iter()
        .map(|p| if p.mask < 0.5 { 0.0 } else { f32::MAX })
        .collect();
    let relax = |d: &mut Vec<f32>, i: usize, j: usize, di: isize, dj: isize| {
        let (ni, nj) = (i as isize + di, j as isize + dj);
        if ni < 0 || nj < 0 || ni > n as isize || nj > n as isize {
            return;
        }
        let (a, b) = (at(i, j), at(ni as usize, nj as usize));
        let via = d[b] + points[a].position.distance(points[b].position);
        if via < d[a] {
            d[a] = via;
        }
    };
    for _ in 0..2 {
        for j in 0..=n {
            for i in 0..=n {
                for (di, dj) in [(-1, 0), (0, -1), (-1, -1), (1, -1)] {
                    relax(&mut d, i, j, di, dj);
                }
            }
        }
        for j in (0..=n).rev() {
            for i in (0..=n).rev() {
                for (di, dj) in [(1, 0), (0, 1), (1, 1), (-1, 1)] {
                    relax(&mut d, i, j, di, dj);
                }
            }
        }
    }
    d
}

/// Distance from `p` along unit `d` to where the ray leaves the ellipsoid (centre `c`,
/// `radii`); 0 where it misses.
fn exit_distance(p: Vec3, d: Vec3, c: Vec3, radii: Vec3) -> f32 {
    let (o, d) = ((p - c) / radii, d / radii);
    let (a, b, cc) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
    let disc = (b * b - 4.0 * a * cc).max(0.0);
    (-b + disc.sqrt()) / (2.0 * a)
}

/// Distance from `p` along unit `d` to where the ray leaves the vertical elliptic cylinder
/// (axis through `c`, `radii` in x and z) capped above at height `top`.
fn exit_block(p: Vec3, d: Vec3, c: Vec3, radii: Vec2, top: f32) -> f32 {
    let to_top = if d.y > 1e-4 {
        (top - p.y) / d.y
    } else {
        f32::MAX
    };
    let flat = |v: Vec3| Vec2::new(v.x, v.z) / radii;
    let (o, dd) = (flat(p - c), flat(d));
    let (a, b, cc) = (dd.dot(dd), 2.0 * o.dot(dd), o.dot(o) - 1.0);
    let to_side = if a > 1e-8 {
        (-b + (b * b - 4.0 * a * cc).max(0.0).sqrt()) / (2.0 * a)
    } else {
        f32::MAX
    };
    to_top.min(to_side).max(0.0)
}

/// A shape's hair height (m) at a scalp point, before the hairline ramp: the distance
/// along the shells' offset direction out to the shape's outer surface.
// Long: one arm per shape, each its outer surface in a few lines.
fn shape_profile(shape: CurlyShape, height_m: f32, scalp: &Scalp, uv: Vec2) -> f32 {
    let p = scalp.sample(uv);
    let s = scalp.head.scale;
    let cranium = scalp.head.cranium_center();
    // Measured along the direction the shells are offset in, so the outside is the surface.
    let d = shell_direction(&p, &scalp.head, height_m, shape.droop());
    let y = p.position.y - cranium.y;
    match shape {
        CurlyShape::Short => height_m,
        CurlyShape::Afro => {
            // An ellipsoid around the cranium, raised a little: round from every side,
            // over the ears and down to the nape.
            let c = cranium + Vec3::new(0.0, -0.005, -0.015) * s;
            let radii = Vec3::new(0.074, 0.086, 0.098) * s + Vec3::splat(height_m);
            exit_distance(p.position, d, c, radii).clamp(0.003, 1.5 * height_m)
        }
        CurlyShape::Tapered => {
            // The afro's round top, tapering from the temples down to 8 mm at the sides
            // and nape.
            let c = cranium + Vec3::new(0.0, 0.01, -0.01) * s;
            let radii = Vec3::new(0.074, 0.086, 0.098) * s + Vec3::splat(height_m);
            let round = exit_distance(p.position, d, c, radii).clamp(0.003, 1.5 * height_m);
            let taper = smoothstep(-0.03 * s, 0.055 * s, y);
            0.008_f32.min(round) + (round - 0.008).max(0.0) * taper
        }
        CurlyShape::HighTop => {
            // A block: a flat top `height` above the crown, sides standing straight up from
            // just outside the head, and below the temples a fade to the skin.
            let top = 0.088 * s + height_m;
            let block = exit_block(p.position, d, cranium, Vec2::new(0.088, 0.108) * s, top);
            let fade = smoothstep(-0.025 * s, 0.035 * s, y);
            0.0005 + (block.clamp(0.003, 1.5 * height_m) - 0.0005) * fade
        }
        CurlyShape::Puff | CurlyShape::Puffs => {
            // A ball (or one on each side) above the crown: the hair rises steeply from
            // where it is gathered and rounds off; away from it, it lies slicked down.
            let c = match shape {
                CurlyShape::Puff => cranium + Vec3::new(0.0, 0.03, -0.085) * s,
                _ => cranium + Vec3::new(0.072 * p.position.x.signum(), 0.055, -0.02) * s,
            };
            let r = 0.035 * s + height_m;
            exit_distance(p.position, d, c, Vec3::splat(r)).clamp(0.003, 2.0 * height_m)
        }
        CurlyShape::Fade => {
            // Full on top, through a gradient several centimetres tall down to half a
            // millimetre (the skin shows through: `scalp_cover`) at the sides and nape.
            0.0005 + (height_m - 0.0005) * smoothstep(-0.03 * s, 0.045 * s, y)
        }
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
    // (docs/PERFORMANCE.md, the shell probes). The coarser grids come in patches too (of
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
