//! Pass: braid ribbons splatted into the light's opacity slices by compute
//! (`glsl/braids/splat/`), in place of rasterizing them, in shadow mode `osm`.
//!
//! Where a light's maps draw a braided layer's wisps as ribbons facing the light (a couple
//! of map cells across, [`RIBBON_CELLS`](super::rings::RIBBON_CELLS)), box
//! braids hand the rasterizer about 270,000 small triangles, and llvmpipe sets each up on
//! one thread: 80–90 ms of light maps at 640×360 whatever the shaders do. The splat covers
//! the same triangles' texels on every core instead, adding each texel's opacity into the
//! first slice it reaches in fixed point, into a [`SplatTarget`](crate::render::light_splat::SplatTarget) that the light's own
//! pass then adds to the maps ([`crate::render::light_splat`]).

use super::extrude::BraidBuffers;
use super::rings::Ribbons;
use crate::error::Result;
use crate::gpu::Pipeline;
use crate::gpu::{Binding, Bound, BufferView, Gpu};
use crate::render::detail::Detail;
use crate::render::light_splat::Splat;
use crate::render::readers;
use crate::shared::*;

/// The splat's pipeline.
pub struct BraidSplatPass {
    splat: Pipeline<SplatParams>,
}

#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
struct SplatParams {
    run_count: u32,
    resolution: u32,
}

/// Map texels a ribbon segment may stand for at most, for the splat to pay: its fill and
/// its resolve cost every texel of the map (about 6 ms at 512² on lavapipe), and it saves
/// about 0.5 µs a segment against rasterizing (0.7 µs a segment rasterized, 0.17
/// splatted; measured at 649ca1c, 2026-12-24). At 512², 10,000 segments: cornrows' 6,400 rasterize
/// 2 ms faster, twists' 29,000 splat 10 ms faster.
pub const TEXELS_PER_SEGMENT: f32 = 26.0;

/// Whether `braids`' wisps go into light maps of cells `texel_m` wide
/// ([`light_cell_m`](crate::render::uniforms::light_cell_m)) by the splat: where the maps draw them as ribbons, enough of
/// them for the map's size ([`TEXELS_PER_SEGMENT`]), and their vertices can be read as
/// texels.
pub fn splats(braids: &BraidBuffers, texel_m: f32) -> bool {
    let texels = crate::render::uniforms::light_map_texels(texel_m);
    let enough = |r: &Ribbons| (r.count / 6) as f32 * TEXELS_PER_SEGMENT >= texels;
    source(braids, texel_m).is_some_and(|(r, _)| enough(r))
}

/// What the splat reads of `braids` in maps of cells `texel_m` wide: the ribbons the light
/// draws and the vertices they index, as texels; `None` where the light draws no ribbons
/// or the vertices cannot be read as texels.
fn source(braids: &BraidBuffers, texel_m: f32) -> Option<(&Ribbons, &BufferView)> {
    let picked = braids.pick(Detail::FULL, texel_m, false);
    Some((
        picked.ribbons(texel_m)?,
        picked.mesh.vertex_texels.as_ref()?,
    ))
}

impl BraidSplatPass {
    /// Builds the pipeline.
    pub fn new(gpu: &Gpu) -> Result<BraidSplatPass> {
        let bindings = [
            Binding::texels(BIND_SPLAT_VERTICES),
            Binding::storage(BIND_SPLAT_SEGMENTS),
            Binding::storage(BIND_SPLAT_RUNS),
            Binding::storage(BIND_SPLAT_OPACITY),
            Binding::texels(BIND_FRAME_TEXELS),
        ];
        let splat = Pipeline::compute::<SplatParams>(
            gpu,
            "braid splat",
            "braids/splat/splat.comp",
            &bindings,
        )?;
        Ok(BraidSplatPass { splat })
    }

    /// Records the splat of `braids`' ribbons into `s`' slices, where it has them
    /// ([`splats`]).
    pub fn record(&self, s: &Splat, braids: &BraidBuffers) {
        let Some((ribbons, vertices)) = source(braids, s.texel_m) else {
            return;
        };
        log::trace!(
            "braids for the light: {} ribbon segments splatted in {} runs",
            ribbons.count / 6,
            ribbons.run_count
        );
        let bound = [
            Bound::Texels(BIND_SPLAT_VERTICES, vertices.raw),
            Bound::Buffer(BIND_SPLAT_SEGMENTS, ribbons.indices.descriptor()),
            Bound::Buffer(BIND_SPLAT_RUNS, ribbons.runs.descriptor()),
            Bound::Buffer(BIND_SPLAT_OPACITY, s.target.opacity.descriptor()),
            Bound::Texels(BIND_FRAME_TEXELS, s.frame.view),
        ];
        let params = SplatParams {
            run_count: ribbons.run_count,
            resolution: s.target.resolution,
        };
        let work = (ribbons.run_count, SPLAT_LOCAL_SIZE);
        self.splat
            .dispatch(s.gpu, s.cmd, &bound, &params, work, readers::SPLAT);
    }
}
