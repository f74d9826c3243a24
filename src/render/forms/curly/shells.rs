//! Natural curly hair as textured shells (paper §3.1): concentric layers over the scalp
//! whose opacity and tangent maps a compute pass grows from random coils, with fins at
//! the silhouette.

use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::curly::CurlyParams;
use crate::model::frizz;
use crate::model::scalp::Scalp;
use crate::render::detail::Detail;
use crate::render::forms::curly::shell_gen::ShellTextures;
use crate::render::forms::curly::shell_pass::ShellBuffers;
use crate::render::forms::pipelines::ComputePasses;
use crate::render::forms::{Form, Pass, Strays};
use crate::render::osm_pass::LightTarget;
use crate::render::strand_pass::{StrandGeometry, Strands};
use ash::vk;

/// A curly layer as shells: the mesh and its maps, and the stray coils of its frizz halo.
pub struct ShellLayer {
    /// The shell and fin meshes.
    pub buffers: ShellBuffers,
    /// Every shell's opacity and tangent maps.
    pub textures: ShellTextures,
    /// The frizz halo's strays; `None` without frizz.
    pub strays: Option<Strays>,
}

impl ShellLayer {
    /// The shells of `c` over `scalp`.
    pub fn new(gpu: &Gpu, scalp: &Scalp, c: &CurlyParams, seed: u32) -> Result<ShellLayer> {
        let mesh = crate::model::curly::shell_mesh(scalp, c);
        let count = frizz::stray_count(
            c,
            crate::render::forms::curly::coil_expand::hair_area_cm2(scalp),
        );
        let mut points = frizz::strays(&mesh, c, count, seed);
        if c.edges {
            points.extend(frizz::edges(&mesh, seed));
        }
        // Somewhat thicker than one strand: a stray is often two or three together.
        let strays = Strays::new(gpu, "frizz strays", &points, 2.0 * c.thickness / 1000.0)?;
        Ok(ShellLayer {
            buffers: ShellBuffers::new(gpu, &mesh, c, seed)?,
            textures: ShellTextures::new(gpu, c.gen_params(seed))?,
            strays,
        })
    }
}

impl Form for ShellLayer {
    fn strays(&self) -> Option<Strands<'_>> {
        self.strays.as_ref().map(Strays::strands)
    }
    fn scopes(&self) -> (Option<&'static str>, &'static str) {
        (Some("shell generation"), "shells")
    }
    fn generate(&self, gpu: &Gpu, compute: &ComputePasses, cmd: vk::CommandBuffer) {
        compute
            .forms
            .curly
            .shell_gen
            .record(gpu, cmd, &self.textures);
    }
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        crate::render::forms::draw_light_strands(pass, self.strays(), target);
        let shells = &pass.p.raster.forms.curly;
        shells.record_osm(pass.draw(), &self.buffers, &self.textures, target);
    }
    fn draw(&self, pass: &Pass) {
        // The strays first: they are opaque, and the shells blend over them.
        if pass.detail.lod < crate::render::forms::strands::NO_STRAYS_LOD {
            crate::render::forms::draw_strands(pass, self.strays(), StrandGeometry::Ribbons);
        }
        let shells = &pass.p.raster.forms.curly;
        shells.record(pass.draw(), &self.buffers, &self.textures);
    }
    fn bytes_written(&self) -> u64 {
        // Two RGBA8 maps per shell, plus a third more for their mips.
        let texels =
            (crate::shared::SHELL_TEXELS as u64).pow(2) * self.textures.params.shells as u64;
        texels * 4 * 2 * 4 / 3
    }
    fn face(&self, eye: glam::Vec3, pixel_angle: f32, detail: Detail) {
        self.buffers.face(eye, pixel_angle, detail);
    }
}
