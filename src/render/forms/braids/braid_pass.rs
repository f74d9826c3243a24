//! Pass: braid and twist wisps (`glsl/braids/`) and the parted-hair scalp cap (`glsl/braids/cap/`).

use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, GraphicsDesc, Pipeline, TexelBuffer};
use crate::model::curly::{GridLevel, ShellMesh, SHELL_GRID};
use crate::render::detail::Detail;
use crate::render::forms::braids::extrude::{BraidBuffers, BRAID_VERTEX_BYTES};
use crate::render::osm_pass::{LightPipelines, LightTarget};
use crate::render::scalp_mesh::{hairline_masks, ShellMeshBuffers, SHELL_MESH_STREAMS};
use crate::render::targets::{with_frame_bindings, Draw, RasterTargets};
use crate::shared::{BIND_SHELL_MASK, CAP_MASK_EDGE};
use ash::vk;

/// The scalp cap on the GPU: the scalp grid and, for each grid it may be drawn over (fine,
/// every second line, every fourth), its triangles with those near the hairline first, and
/// the hairline mask at every vertex, which the cap looks up per fragment (so its edge
/// stays put whichever grid is drawn).
pub struct CapBuffers {
    mesh: ShellMeshBuffers,
    /// Per [`GridLevel`] up to [`CAP_COARSEST`]: the triangles (`None`: the mesh's own
    /// list, the fine grid's), how many of their indices are the edge's and how many are
    /// inner (where no fragment can be discarded).
    levels: [(Option<Buffer>, u32, u32); 3],
    masks: TexelBuffer,
    /// The side of a fine grid cell (m).
    fine_cell: f32,
}

/// The coarsest grid the cap is drawn over: every fourth line, cells of about 8 mm, whose
/// chords sink under 0.1 mm into the curve of the skull, against the cap's 0.8 mm lift.
const CAP_COARSEST: GridLevel = GridLevel::Coarser;

/// Fine cells around a triangle whose mask must be inside the hairline too for it to be
/// drawn without the discard: a fragment's coordinates are interpolated at its pixel's
/// centre, which for a pixel the triangle only grazes lies up to half a pixel's diagonal
/// outside it (a fine cell is about 1.6 mm, a pixel at the viewer's coarsest rung about
/// 3 mm; wider pixels draw the whole cap with the discard, [`CapBuffers::splits`]). Seen
/// edge-on, a pixel's footprint on the cap is longer still: there a pixel or two of the
/// cap's outline near the hairline may come out differently (0–3 pixels of 230,400 at
/// 640×360, by at most 8 levels of 255, in the cap presets at three yaws).
const EDGE_MARGIN_CELLS: usize = 2;

/// `indices` (triangles over a grid of `n` × `n` cells, vertex `j·(n+1) + i` at cell corner
/// (i, j), with `masks` per vertex) reordered so that every triangle that may reach a mask
/// under [`CAP_MASK_EDGE`] comes first, and how many indices those are. A triangle is
/// inner where every vertex within [`EDGE_MARGIN_CELLS`] of its corners' bounds is above
/// the edge: the shader's bilinear mask cannot fall under it there. Any vertex off the
/// grid makes a triangle the edge's.
fn edge_first(indices: &[u32], masks: &[f32], n: usize) -> (Vec<u32>, u32) {
    let row = n + 1;
    // Above the edge with a margin for the bilinear mix's rounding.
    let inside = |k: usize| masks.get(k).is_some_and(|&m| m > CAP_MASK_EDGE + 1e-3);
    let inner = |t: &[u32]| {
        if t.iter().any(|&k| k as usize >= row * row) {
            return false;
        }
        // The corners' bounds in cells, widened by the margin.
        let (i, j) = t.iter().map(|&k| k as usize).fold(
            ((usize::MAX, 0), (usize::MAX, 0)),
            |((i0, i1), (j0, j1)), k| {
                let (i, j) = (k % row, k / row);
                ((i0.min(i), i1.max(i)), (j0.min(j), j1.max(j)))
            },
        );
        let widen = |(lo, hi): (usize, usize)| {
            lo.saturating_sub(EDGE_MARGIN_CELLS)..=(hi + EDGE_MARGIN_CELLS).min(n)
        };
        widen(j).all(|jj| widen(i).all(|ii| inside(jj * row + ii)))
    };
    let (inner, edge): (Vec<&[u32]>, Vec<&[u32]>) = indices.chunks(3).partition(|t| inner(t));
    let edge_count = (edge.len() * 3) as u32;
    let ordered = edge.into_iter().chain(inner).flatten().copied().collect();
    (ordered, edge_count)
}

impl CapBuffers {
    /// Uploads the scalp grid `grid`.
    pub fn new(gpu: &Gpu, grid: &ShellMesh) -> Result<CapBuffers> {
        let masks: Vec<f32> = grid.vertices.iter().map(|v| v.position[3]).collect();
        let split = |name, indices: &[u32]| {
            let (ordered, edge) = edge_first(indices, &masks, SHELL_GRID);
            let inner = ordered.len() as u32 - edge;
            log::debug!(
                "{name}: {} of {} triangles inner",
                inner / 3,
                ordered.len() / 3
            );
            (ordered, edge, inner)
        };
        let coarser = |name, indices: &[u32]| -> Result<(Option<Buffer>, u32, u32)> {
            let (ordered, edge, inner) = split(name, indices);
            let b = Buffer::with_data(gpu, name, &ordered, vk::BufferUsageFlags::INDEX_BUFFER)?;
            Ok((Some(b), edge, inner))
        };
        // The fine grid's reordered triangles are the mesh's own index list.
        let (fine, edge, inner) = split("scalp cap", &grid.indices);
        let mesh = ShellMeshBuffers::new(gpu, "scalp cap", &grid.vertices, &grid.texcoords, &fine)?;
        Ok(CapBuffers {
            mesh,
            levels: [
                (None, edge, inner),
                coarser("scalp cap, every second line", &grid.light_indices)?,
                coarser("scalp cap, every fourth line", &grid.coarser_indices)?,
            ],
            masks: hairline_masks(gpu, "scalp cap hairline masks", grid)?,
            fine_cell: grid.fine_cell(),
        })
    }

    /// Whether pixels of `pixel_m` metres are small enough for the inner triangles to go
    /// without the discard: a pixel's centre lies at most half its diagonal from a sample
    /// the triangle covers.
    fn splits(&self, pixel_m: f32) -> bool {
        std::f32::consts::FRAC_1_SQRT_2 * pixel_m <= EDGE_MARGIN_CELLS as f32 * self.fine_cell
    }

    /// Draws the edge's triangles (`edge`) or the inner ones of the grid whose cells look
    /// at most `COARSE_GRID_PIXELS` wide for pixels of `pixel_m` metres, and no coarser
    /// than [`CAP_COARSEST`].
    fn draw(&self, gpu: &Gpu, cmd: vk::CommandBuffer, pixel_m: f32, edge: bool) {
        let level = GridLevel::for_view(self.fine_cell, pixel_m, GridLevel::Fine).min(CAP_COARSEST);
        let (indices, edge_count, inner_count) = match level {
            GridLevel::Fine => &self.levels[0],
            GridLevel::Coarse => &self.levels[1],
            GridLevel::Coarser | GridLevel::Coarsest => &self.levels[2],
        };
        let range = match (edge, self.splits(pixel_m)) {
            (true, true) => [(0, *edge_count)],
            (false, true) => [(*edge_count, *inner_count)],
            // Pixels too wide for the margin: all of it with the discard, none after.
            (true, false) => [(0, edge_count + inner_count)],
            (false, false) => [(0, 0)],
        };
        if range[0].1 > 0 {
            self.mesh
                .draw_copies(gpu, cmd, 1, indices.as_ref(), |_| &range[..]);
        }
    }
}

/// Push constants of the cap: how the parts are laid out in scalp coordinates (32 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct CapLayout {
    /// 0: rows along u (cornrows); 1: square parts (box braids); 2: Fulani rows (a centre
    /// row `v0` either side of the middle, and side rows from `u0`, `du` apart, slanting
    /// forward by `wave` on the way down, to `reach` from the middle).
    pub squares: u32,
    /// First row (or part column) in v.
    pub v0: f32,
    /// Row spacing in v.
    pub dv: f32,
    /// Rows' sideways wave in v.
    pub wave: f32,
    /// First part row in u.
    pub u0: f32,
    /// Part spacing in u.
    pub du: f32,
    /// Parting half-width, as a fraction of a part.
    pub parting: f32,
    /// Fulani: how far from the middle, in v, the side rows run (else padding).
    pub reach: f32,
}

/// `desc` with its discard compiled out (`SPEC_DISCARDS`).
fn no_discard(desc: GraphicsDesc<'_>) -> GraphicsDesc<'_> {
    let mut spec = desc.specialization;
    spec[crate::shared::SPEC_DISCARDS as usize] = 0;
    desc.specialized(spec)
}

/// The braid and cap pipelines.
pub struct BraidPass {
    braids: Pipeline,
    /// The same for wisps that do not fray: it never discards, so hidden fragments are
    /// not shaded.
    whole: Pipeline,
    /// The cap's triangles near the hairline, whose shader discards outside it.
    cap: Pipeline<CapLayout>,
    /// The cap's inner triangles, without the discard: drawn after the wisps, the early
    /// depth test spares what the wisps hide of them.
    cap_inner: Pipeline<CapLayout>,
    light: LightPipelines,
    /// The light's ribbons, where it would draw four-sided wisps.
    light_ribbons: LightPipelines,
}

impl BraidPass {
    /// Builds both pipelines for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<BraidPass> {
        // Wisp vertices are three vec4; the cap draws the shell mesh (four, then one).
        let wisps = targets
            .desc("braids/braids.vert", "braids/braids.frag")
            .vertex_streams(&[3]);
        let whole = no_discard(wisps);
        let cap_bindings = with_frame_bindings([Binding::texels(BIND_SHELL_MASK)]);
        let cap = targets
            .desc("braids/cap/cap.vert", "braids/cap/cap.frag")
            .vertex_streams(SHELL_MESH_STREAMS)
            .bindings(&cap_bindings);
        // A ribbon's vertex reads two corners of its ring: half a four-sided ring apart.
        let ribbons = targets
            .desc("braids/braids_light.vert", "braids/braids_osm.frag")
            .vertex_streams(&[4])
            .vertex_stride(2 * BRAID_VERTEX_BYTES);
        Ok(BraidPass {
            // The far side of a wisp lies behind its near side, from the eye and from the
            // light: neither the image nor the light's depth map sees it, and the near
            // side carries both sides' opacity into the slices (braids_osm.frag).
            braids: Pipeline::graphics(gpu, "braids", &wisps.cull_back())?,
            whole: Pipeline::graphics(gpu, "braids, whole", &whole.cull_back())?,
            light: LightPipelines::new(gpu, "braid", wisps.cull_back(), "braids/braids_osm.frag")?,
            // A ribbon has no far side to cull.
            light_ribbons: LightPipelines::new(
                gpu,
                "braid ribbons",
                ribbons,
                "braids/braids_osm.frag",
            )?,
            cap_inner: Pipeline::graphics(gpu, "scalp cap, inner", &no_discard(cap))?,
            cap: Pipeline::graphics(gpu, "scalp cap", &cap)?,
        })
    }

    /// Draws the wisps into one of the light's maps, whose cells (two texels) are `texel_m`
    /// metres wide: as ribbons facing the light where it would draw them with four sides,
    /// a couple of cells across, unless the splat has put those in the map already
    /// (`splatted`, [`crate::render::forms::braids::splat`]).
    pub fn record_osm(
        &self,
        d: Draw,
        braids: &BraidBuffers,
        (target, texel_m): (LightTarget, f32),
        splatted: bool,
    ) {
        let Draw { gpu, cmd, frame } = d;
        let picked = braids.pick(Detail::FULL, texel_m, false);
        let cells = braids.wisp_width_m / texel_m;
        match picked.ribbons(texel_m) {
            Some(_) if splatted => {}
            Some(r) => {
                self.light_ribbons.get(target).bind(cmd, &frame.bound());
                log::trace!(
                    "braids for the light: ribbons, {} indices over one ring in {}, wisps up to {cells:.1} light-map cells of two texels",
                    r.count,
                    r.along
                );
                Self::draw_indexed(gpu, cmd, picked.mesh, (r.indices.raw, r.count));
            }
            None => {
                self.light.get(target).bind(cmd, &frame.bound());
                log::trace!(
                    "braids for the light: {} sides, {} indices, wisps up to {cells:.1} light-map cells of two texels",
                    picked.mesh.ring,
                    picked.count
                );
                Self::draw_indexed(gpu, cmd, picked.mesh, (picked.indices, picked.count));
            }
        }
    }

    /// Draws `count` indices of `indices` over `mesh`'s vertices, whose pipeline is bound.
    fn draw_indexed(
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        mesh: &BraidBuffers,
        (indices, count): (vk::Buffer, u32),
    ) {
        let d = &gpu.device;
        unsafe {
            d.cmd_bind_vertex_buffers(cmd, 0, &[mesh.vertices.raw], &[0]);
            d.cmd_bind_index_buffer(cmd, indices, 0, vk::IndexType::UINT32);
            d.cmd_draw_indexed(cmd, count, 1, 0, 0, 0);
        }
    }

    /// Draws the cap's edge, the braids at `detail`, then the cap's inner triangles, for
    /// pixels of `pixel_m` metres.
    pub fn record(
        &self,
        d: Draw,
        braids: &BraidBuffers,
        cap: Option<(&CapBuffers, &CapLayout)>,
        detail: Detail,
        pixel_m: f32,
    ) {
        let Draw { gpu, cmd, frame } = d;
        let draw_cap = |pipeline: &Pipeline<CapLayout>, edge: bool| {
            if let Some((buffers, layout)) = cap {
                let own = [Bound::Texels(BIND_SHELL_MASK, buffers.masks.view)];
                pipeline.bind(cmd, &frame.bound_with(own));
                pipeline.push(cmd, layout);
                buffers.draw(gpu, cmd, pixel_m, edge);
            }
        };
        draw_cap(&self.cap, true);
        let wisps = match braids.frays() {
            true => &self.braids,
            false => &self.whole,
        };
        wisps.bind(cmd, &frame.bound());
        let picked = braids.pick(detail, pixel_m, true);
        log::trace!(
            "braids for the camera: {} sides, {} indices, wisps up to {:.1} px",
            picked.mesh.ring,
            picked.count,
            braids.wisp_width_m / pixel_m
        );
        Self::draw_indexed(gpu, cmd, picked.mesh, (picked.indices, picked.count));
        draw_cap(&self.cap_inner, false);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two triangles a cell over an `n` × `n` grid, cell by cell.
    fn grid_triangles(n: usize) -> Vec<u32> {
        let at = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .flat_map(|(i, j)| {
                [
                    at(i, j),
                    at(i + 1, j),
                    at(i, j + 1),
                    at(i + 1, j),
                    at(i + 1, j + 1),
                    at(i, j + 1),
                ]
            })
            .collect()
    }

    #[test]
    fn the_cap_draws_without_its_discard_only_well_inside_the_hairline() {
        let n = 12;
        // Inside the hairline everywhere but one corner at the edge's value exactly (the
        // shader keeps it, but bilinear rounding may not) and one vertex outside.
        let mut masks = vec![1.0; (n + 1) * (n + 1)];
        masks[0] = CAP_MASK_EDGE;
        masks[6 * (n + 1) + 9] = 0.1;
        let mut indices = grid_triangles(n);
        // A triangle reaching past the grid (a skirt vertex, whose mask says nothing of
        // the grid) is the edge's, though it lies far from both.
        let off_grid = masks.len() as u32;
        masks.push(1.0);
        let far = (10 * (n + 1) + 3) as u32;
        indices.extend([far, far + 1, off_grid]);
        let (ordered, edge) = edge_first(&indices, &masks, n);

        // The same triangles, reordered whole.
        let sorted = |v: &[u32]| {
            let mut t: Vec<Vec<u32>> = v.chunks(3).map(<[u32]>::to_vec).collect();
            t.sort();
            t
        };
        assert_eq!(sorted(&ordered), sorted(&indices));
        let (edge_part, inner_part) = ordered.split_at(edge as usize);
        let cell = |t: &[u32]| {
            let k = *t.iter().min().unwrap() as usize;
            (k % (n + 1), k / (n + 1))
        };
        // Inner: no vertex within two cells of its own is under the edge, so no fragment,
        // even a pixel's centre half a pixel outside it, can be discarded.
        for t in inner_part.chunks(3) {
            assert!(!t.contains(&off_grid));
            let (i, j) = cell(t);
            assert!(
                i >= 3 || j >= 3,
                "inner triangle at cell ({i}, {j}) by the corner"
            );
            assert!(
                !(7..=11).contains(&i) || !(4..=8).contains(&j),
                "inner triangle at cell ({i}, {j}) by the vertex outside"
            );
        }
        // Edge: what lies within reach of either, and the triangle off the grid.
        assert!(edge_part.chunks(3).any(|t| t.contains(&off_grid)));
        assert!(edge_part.chunks(3).any(|t| cell(t) == (0, 0)));
        assert!(edge_part.chunks(3).any(|t| cell(t) == (9, 6)));
        assert!(edge_part.chunks(3).any(|t| cell(t) == (6, 4)));
        // The middle of the grid's left half is far from both: inner.
        assert!(inner_part.chunks(3).any(|t| cell(t) == (3, 9)));
        assert_eq!(edge as usize % 3, 0);
    }
}
