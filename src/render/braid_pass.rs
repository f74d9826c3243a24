//! Pass: braid and twist wisps (`glsl/braids/`) and the parted-hair scalp cap (`glsl/cap/`).

use super::braid_extrude::BraidBuffers;
use super::detail::Detail;
use super::osm_pass::{LightPipelines, LightTarget};
use super::shell_pass::{hairline_masks, ShellMeshBuffers};
use super::targets::{with_frame_bindings, Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, Pipeline, TexelBuffer};
use crate::model::curly::{GridLevel, ShellMesh};
use crate::shared::BIND_SHELL_MASK;
use ash::vk;

/// The scalp cap on the GPU: the scalp grid, its coarser grids' triangles over the same
/// vertices, and the hairline mask at every vertex, which the cap looks up per fragment
/// (so its edge stays put whichever grid is drawn).
pub struct CapBuffers {
    mesh: ShellMeshBuffers,
    /// Every second and every fourth grid line's triangles, and their index counts.
    coarser: [(Buffer, u32); 2],
    masks: TexelBuffer,
    /// The side of a fine grid cell (m).
    fine_cell: f32,
}

/// The coarsest grid the cap is drawn over: every fourth line, cells of about 8 mm, whose
/// chords sink under 0.1 mm into the curve of the skull, against the cap's 0.8 mm lift.
const CAP_COARSEST: GridLevel = GridLevel::Coarser;

impl CapBuffers {
    /// Uploads the scalp grid `grid`.
    pub fn new(gpu: &Gpu, grid: &ShellMesh) -> Result<CapBuffers> {
        let index = |name, indices: &[u32]| -> Result<(Buffer, u32)> {
            let b = Buffer::with_data(gpu, name, indices, vk::BufferUsageFlags::INDEX_BUFFER)?;
            Ok((b, indices.len() as u32))
        };
        Ok(CapBuffers {
            mesh: ShellMeshBuffers::scalp(gpu, "scalp cap", grid)?,
            coarser: [
                index("scalp cap, every second line", &grid.light_indices)?,
                index("scalp cap, every fourth line", &grid.coarser_indices)?,
            ],
            masks: hairline_masks(gpu, "scalp cap hairline masks", grid)?,
            fine_cell: grid.fine_cell(),
        })
    }

    /// Draws the grid whose cells look at most `COARSE_GRID_PIXELS` wide for pixels of
    /// `pixel_m` metres, and no coarser than [`CAP_COARSEST`].
    fn draw(&self, gpu: &Gpu, cmd: vk::CommandBuffer, pixel_m: f32) {
        let level = GridLevel::for_view(self.fine_cell, pixel_m, GridLevel::Fine).min(CAP_COARSEST);
        let (indices, count) = match level {
            GridLevel::Fine => return self.mesh.draw(gpu, cmd, 1),
            GridLevel::Coarse => &self.coarser[0],
            GridLevel::Coarser | GridLevel::Coarsest => &self.coarser[1],
        };
        let whole = [(0, *count)];
        self.mesh
            .draw_copies(gpu, cmd, 1, Some(indices), |_| &whole[..]);
    }
}

/// Push constants of the cap: how the parts are laid out in scalp coordinates (32 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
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

/// The braid and cap pipelines.
pub struct BraidPass {
    braids: Pipeline,
    /// The same for wisps that do not fray: it never discards, so hidden fragments are
    /// not shaded.
    whole: Pipeline,
    cap: Pipeline,
    light: LightPipelines,
}

impl BraidPass {
    /// Builds both pipelines for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<BraidPass> {
        // Wisp vertices are three vec4; the cap draws the shell mesh (four, then one).
        let wisps = targets
            .desc("braids/braids.vert", "braids/braids.frag")
            .vertex_streams(&[3]);
        let mut spec = wisps.specialization;
        spec[crate::shared::SPEC_FRAYS as usize] = 0;
        let whole = wisps.specialized(spec);
        let cap_bindings = with_frame_bindings([Binding::texels(BIND_SHELL_MASK)]);
        let cap = targets
            .desc("cap/cap.vert", "cap/cap.frag")
            .vertex_streams(super::shell_pass::SHELL_MESH_STREAMS)
            .bindings(&cap_bindings)
            .push::<CapLayout>();
        Ok(BraidPass {
            // The far side of a wisp lies behind its near side, from the eye and from the
            // light: neither the image nor the light's depth map sees it, and the near
            // side carries both sides' opacity into the slices (braids_osm.frag).
            braids: Pipeline::graphics(gpu, "braids", &wisps.cull_back())?,
            whole: Pipeline::graphics(gpu, "braids, whole", &whole.cull_back())?,
            light: LightPipelines::new(gpu, "braid", wisps.cull_back(), "braids/braids_osm.frag")?,
            cap: Pipeline::graphics(gpu, "scalp cap", &cap)?,
        })
    }

    /// Draws the wisps into one of the light's maps, of texels `texel_m` metres wide.
    pub fn record_osm(&self, d: Draw, braids: &BraidBuffers, target: LightTarget, texel_m: f32) {
        let Draw { gpu, cmd, frame } = d;
        self.light.get(target).bind(cmd, &frame.bound());
        Self::draw_wisps(gpu, cmd, braids, (Detail::FULL, texel_m), false);
    }

    /// Draws the wisps, as [`BraidBuffers::pick`] picks for `detail` and pixels of
    /// `pixel_m` metres, for the `camera` or a light.
    fn draw_wisps(
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        braids: &BraidBuffers,
        (detail, pixel_m): (Detail, f32),
        camera: bool,
    ) {
        let d = &gpu.device;
        let (mesh, indices, count) = braids.pick(detail, pixel_m, camera);
        unsafe {
            d.cmd_bind_vertex_buffers(cmd, 0, &[mesh.vertices.raw], &[0]);
            d.cmd_bind_index_buffer(cmd, indices, 0, vk::IndexType::UINT32);
            d.cmd_draw_indexed(cmd, count, 1, 0, 0, 0);
        }
    }

    /// Draws the cap, then the braids at `detail`, for pixels of `pixel_m` metres.
    pub fn record(
        &self,
        d: Draw,
        braids: &BraidBuffers,
        cap: Option<(&CapBuffers, &CapLayout)>,
        detail: Detail,
        pixel_m: f32,
    ) {
        let Draw { gpu, cmd, frame } = d;
        if let Some((buffers, layout)) = cap {
            let [a, b, c] = frame.bound();
            self.cap.bind(
                cmd,
                &[a, b, c, Bound::Texels(BIND_SHELL_MASK, buffers.masks.view)],
            );
            self.cap.push(cmd, layout);
            buffers.draw(gpu, cmd, pixel_m);
        }
        let wisps = match braids.frays() {
            true => &self.braids,
            false => &self.whole,
        };
        wisps.bind(cmd, &frame.bound());
        Self::draw_wisps(gpu, cmd, braids, (detail, pixel_m), true);
    }
}
