//! A braided layer on the GPU: its wisps extruded along their spines, the scalp cap with
//! the partings of their layout, their accessories and their stray hairs.

use super::accessory_pass::AccessoryBuffers;
use super::braid_pass::{CapBuffers, CapLayout};
use super::extrude::{BraidBuffers, ALL_SETS};
use super::BraidHair;
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::scalp::Scalp;
use crate::render::forms::pipelines::ComputePasses;
use crate::render::forms::{Drawn, Form, Pass, Strays};
use crate::render::head_model::HeadModel;
use crate::render::light_splat::Splat;
use crate::render::osm_pass::LightTarget;
use crate::render::strand_pass::{StrandGeometry, Strands};
use ash::vk;
use std::sync::atomic::{AtomicU32, Ordering};

/// A braided layer: its wisps, and the cap with partings laid out like them.
pub struct BraidLayer {
    /// The extrusion's inputs and output.
    pub buffers: BraidBuffers,
    /// The scalp cap and its partings, where the style has one.
    pub cap: Option<(CapBuffers, CapLayout)>,
    /// Fuzz: stray hairs standing out of the wisps; `None` without.
    pub strays: Option<Strays>,
    /// Beads, cuffs and bands on the braids, where it has any.
    pub accessories: Option<AccessoryBuffers>,
    /// The same, on the CPU (for export).
    pub accessory_mesh: crate::model::accessories::AccessoryMesh,
    /// Whether its wisps rest on the head or body outside the scalp
    /// ([`rests_off_scalp`](crate::model::braids::rests_off_scalp)).
    rests_off_scalp: bool,
    /// The meshes (BRAID_SET_* bits) extruded since the scene last generated from scratch:
    /// a frame extrudes only those it draws, as each ring size costs its own stores (box
    /// braids at 640×360: about 100 ms of all three sizes, 30 of the four-sided rings).
    written: AtomicU32,
}

impl BraidLayer {
    /// Spines, extrusion buffers and the cap for `b` over `scalp`.
    pub fn new(gpu: &Gpu, b: &BraidHair, head: &HeadModel, scalp: &Scalp) -> Result<BraidLayer> {
        use crate::model::braids::{Hanging, Knots, Layout, RowPattern};
        let spines = crate::model::braids::spines(&*head.body, scalp, &b.layout, &b.curve);
        let buffers = BraidBuffers::new(gpu, &spines, &b.curve)?;
        let layout = match (&b.layout, b.cap) {
            (Layout::Cornrows(c), true) if c.pattern == RowPattern::Fulani => {
                use crate::model::braids::{FULANI_CENTRE, FULANI_REACH, FULANI_SLANT, FULANI_U};
                let du = (FULANI_U[1] - FULANI_U[0]) / c.rows as f32;
                Some(CapLayout {
                    squares: 2,
                    v0: FULANI_CENTRE,
                    wave: FULANI_SLANT,
                    u0: FULANI_U[0] + 0.5 * du,
                    du,
                    parting: 0.1,
                    reach: FULANI_REACH,
                    ..Default::default()
                })
            }
            (Layout::Cornrows(c), true) => {
                let dv = 0.68 / c.rows as f32;
                Some(CapLayout {
                    squares: 0,
                    v0: 0.16 + 0.5 * dv,
                    dv,
                    wave: c.wave,
                    parting: 0.1,
                    ..Default::default()
                })
            }
            (Layout::Hanging(Hanging { rows, columns, .. }), true)
            | (Layout::Knots(Knots { rows, columns, .. }), true) => {
                let (du, dv) = (1.0 / *rows as f32, 1.0 / *columns as f32);
                Some(CapLayout {
                    squares: 1,
                    v0: 0.5 * dv,
                    dv,
                    u0: 0.5 * du,
                    du,
                    parting: 0.08,
                    ..Default::default()
                })
            }
            _ => None,
        };
        let cap = match layout {
            Some(layout) => {
                let grid = crate::model::curly::shell_mesh(
                    scalp,
                    &crate::model::curly::CoilType::T4c.params(),
                );
                Some((CapBuffers::new(gpu, &grid)?, layout))
            }
            None => None,
        };
        let fuzz = match &b.layout {
            Layout::Hanging(h) if h.fuzz > 0.0 => h.fuzz,
            _ => 0.0,
        };
        let radius = b.curve.r + b.curve.wisp_radius;
        let rests_off_scalp =
            crate::model::braids::rests_off_scalp(&*head.body, scalp, &spines, radius);
        let points = crate::model::frizz::loc_strays(&spines, radius, fuzz, 0x10c5);
        // A stray is a few hairs together.
        let strays = Strays::new(gpu, "loc fuzz", &points, 0.00012)?;
        let rings = crate::model::braids::gather_rings(scalp, &b.layout, &b.curve);
        let mesh = crate::model::accessories::mesh(&spines, &b.curve, &b.accessories, &rings);
        Ok(BraidLayer {
            buffers,
            cap,
            strays,
            accessories: AccessoryBuffers::new(gpu, &mesh)?,
            accessory_mesh: mesh,
            rests_off_scalp,
            written: AtomicU32::new(0),
        })
    }

    /// The meshes a frame drawing `drawn` draws.
    fn sets_drawn(&self, drawn: &Drawn) -> u32 {
        self.buffers.sets_drawn(drawn.camera, &drawn.light_texels_m)
    }

    /// Records the extrusion of the meshes in `sets`: all of them (`fresh`, and those alone
    /// are written from then on), or those of them not written yet.
    fn extrude(
        &self,
        gpu: &Gpu,
        compute: &ComputePasses,
        cmd: vk::CommandBuffer,
        sets: u32,
        fresh: bool,
    ) {
        let missing = match fresh {
            true => {
                self.written.store(sets, Ordering::Release);
                sets
            }
            false => sets & !self.written.fetch_or(sets, Ordering::AcqRel),
        };
        compute
            .forms
            .braids
            .extrude
            .record(gpu, cmd, &self.buffers, missing);
    }
}

impl Form for BraidLayer {
    fn strays(&self) -> Option<Strands<'_>> {
        self.strays.as_ref().map(Strays::strands)
    }
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("braid extrusion"), "braids")
    }
    fn caps_scalp(&self) -> bool {
        self.cap.is_some()
    }
    fn lies_on_head(&self) -> bool {
        self.rests_off_scalp
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        self.extrude(gpu, compute, cmd, ALL_SETS, true);
    }
    fn generate_for(
        &self,
        gpu: &Gpu,
        compute: &ComputePasses,
        cmd: vk::CommandBuffer,
        drawn: &Drawn,
        fresh: bool,
    ) {
        self.extrude(gpu, compute, cmd, self.sets_drawn(drawn), fresh);
    }
    fn lacks(&self, drawn: &Drawn) -> bool {
        self.sets_drawn(drawn) & !self.written.load(Ordering::Acquire) != 0
    }
    fn splats_light(&self, texel_m: f32) -> bool {
        super::splat::splats(&self.buffers, texel_m)
    }
    fn splat_light(&self, s: &Splat, compute: &ComputePasses) {
        compute.forms.braids.splat.record(s, &self.buffers);
    }
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        let strays = self.strays.as_ref().map(Strays::strands);
        crate::render::forms::draw_light_strands(pass, strays, target);
        let braids = &pass.p.raster.forms.braids.wisps;
        let splatted = pass.splatted && self.splats_light(pass.pixel_m);
        let light = (target, pass.pixel_m);
        braids.record_osm(pass.draw(), &self.buffers, light, splatted);
    }
    fn draw(&self, pass: &Pass) {
        if pass.detail.lod < crate::render::forms::strands::NO_STRAYS_LOD {
            let strays = self.strays.as_ref().map(Strays::strands);
            crate::render::forms::draw_strands(pass, strays, StrandGeometry::Ribbons);
        }
        let cap = self.cap.as_ref().map(|(m, l)| (m, l));
        let braids = &pass.p.raster.forms.braids.wisps;
        braids.record(pass.draw(), &self.buffers, cap, pass.detail, pass.pixel_m);
        if let Some(a) = &self.accessories {
            pass.p
                .raster
                .forms
                .braids
                .accessories
                .record(pass.draw(), a);
        }
    }
    fn bytes_written(&self) -> u64 {
        self.buffers
            .bytes_written(self.written.load(Ordering::Acquire))
    }
}
