//! What the frame asks of a layer of hair, whatever its form: [`Form`] (generation, the
//! light passes, the camera pass, the bytes it writes), and the [`Pass`] it draws in.

use super::pipelines::{ComputePasses, Pipelines};
use super::strands::light_strand_stride;
use crate::gpu::Gpu;
use crate::render::detail::Detail;
use crate::render::light_splat::Splat;
use crate::render::osm_pass::LightTarget;
use crate::render::scene::look::IlluminationMode;
use crate::render::strand_pass::{StrandGeometry, Strands};
use crate::render::targets::{Draw, FrameInputs};
use ash::vk;
use std::any::Any;

/// A light or camera pass being recorded: the pipelines, the command buffer and what the
/// pass binds.
#[derive(Clone, Copy)]
pub struct Pass<'a> {
    /// The pipelines.
    pub p: &'a Pipelines<'a>,
    /// The command buffer.
    pub cmd: vk::CommandBuffer,
    /// The frame's (or the light's) bindings.
    pub inputs: &'a FrameInputs<'a>,
    /// How much geometry to draw (light passes draw it all).
    pub detail: Detail,
    /// About how wide a pixel (or a light map's texel) is at the hair nearest the eye, m:
    /// what screen-size levels of detail go by.
    pub pixel_m: f32,
    /// A light pass only: whether the forms that [`Form::splats_light`] have been splatted
    /// into its slices already, so that `draw_light` leaves them out.
    pub splatted: bool,
    /// Which model shades the hair (the camera's passes draw tubes for Lambert/Phong).
    pub illumination: IlluminationMode,
}

/// What a frame draws, as far as generation passes ask: the camera's level of detail and
/// pixel size at the hair (m), and the texel size (m, two texels: `uniforms::light_cell_m`)
/// of each light map it draws (none where the maps are kept from an earlier frame).
#[derive(Debug, Clone, Default)]
pub struct Drawn {
    /// Detail and pixel size at the hair, m.
    pub camera: (Detail, f32),
    /// What each light map drawn resolves, m.
    pub light_texels_m: Vec<f32>,
}

impl<'a> Pass<'a> {
    /// What the raster passes record with.
    pub fn draw(&self) -> Draw<'a> {
        Draw {
            gpu: self.p.gpu,
            cmd: self.cmd,
            frame: self.inputs,
        }
    }
}

/// One layer's hair on the GPU, whatever its form. A form drawn as strands only says
/// which (`strands`); the drawing methods' defaults draw them.
pub trait Form: Any + Send + Sync {
    /// Its profiler scopes: its generation pass, if it has one, and its camera pass (among
    /// its form's [`Scopes`](super::Scopes)).
    fn scopes(&self) -> (Option<&'static str>, &'static str);
    /// Records its generation pass: all it can draw.
    fn generate(&self, _gpu: &Gpu, _compute: &ComputePasses, _cmd: vk::CommandBuffer) {}
    /// Records its generation pass for a frame that draws `drawn`: from scratch (`fresh`),
    /// or only what its buffers lack ([`Form::lacks`]). Forms whose every frame draws the
    /// same buffers generate all of it.
    fn generate_for(
        &self,
        gpu: &Gpu,
        compute: &ComputePasses,
        cmd: vk::CommandBuffer,
        _drawn: &Drawn,
        _fresh: bool,
    ) {
        self.generate(gpu, compute, cmd)
    }
    /// Whether a frame that draws `drawn` needs generated buffers it does not have yet
    /// (a braided layer writes only the meshes that its frames draw).
    fn lacks(&self, _drawn: &Drawn) -> bool {
        false
    }
    /// Whether it lies along the head's surface, so that the head's levels of detail must
    /// keep that contact to a fraction of a millimetre (`HAIR_CONTACT_ERROR_M`): shells on
    /// the scalp, braids on their cap and the shoulders, coils and imported hair.
    /// Straightened strands run close to the head only near their roots, inside the hairline,
    /// whose vertices every level keeps; elsewhere a surface moved by under a pixel moves
    /// what shows by under a pixel.
    fn lies_on_head(&self) -> bool {
        true
    }
    /// Whether it draws an opaque cap over its layer's scalp (braids' parted-hair cap), so
    /// that the head's triangles well inside that scalp never show.
    fn caps_scalp(&self) -> bool {
        false
    }
    /// Its strands, for a form drawn as strands.
    fn strands(&self) -> Option<Strands<'_>> {
        None
    }
    /// The stray hairs standing out of it (a curly layer's frizz, locs' fuzz), if any:
    /// made on the CPU, drawn through the strand pass.
    fn strays(&self) -> Option<Strands<'_>> {
        None
    }
    /// Whether it goes into light maps of cells `texel_m` wide (two texels) by the splat
    /// ([`crate::render::forms::braids::splat`]) in shadow mode `osm`, not by its `draw_light`.
    fn splats_light(&self, _texel_m: f32) -> bool {
        false
    }
    /// Records its splat into a light pass's slices, where it [`splats_light`](Form::splats_light).
    fn splat_light(&self, _s: &Splat, _compute: &ComputePasses) {}
    /// Draws it into one of a light's maps.
    fn draw_light(&self, pass: &Pass, target: LightTarget) {
        draw_light_strands(pass, self.strands(), target);
    }
    /// Draws it into every opacity layer of a light at once (layered accumulation), where
    /// the form can; strands can.
    fn draw_light_layers(&self, pass: &Pass, layers: u32) {
        if let Some(strands) = self.strands() {
            let geometry = StrandGeometry::OpacityLayers(layers);
            let stride = light_strand_stride(strands.count, strands.light_stride);
            pass.p
                .raster
                .strands
                .record(pass.draw(), strands, geometry, stride, pass.pixel_m);
        }
    }
    /// Draws it from the camera, lit: strands as tubes for Lambert/Phong (Fig. 6a) at full
    /// detail, else as ribbons.
    fn draw(&self, pass: &Pass) {
        // Tubes cost TUBE_SIDES ribbons each: below full detail, ribbons stand in.
        let geometry = match pass.illumination {
            IlluminationMode::LambertPhong if pass.detail == Detail::FULL => StrandGeometry::Tubes,
            _ => StrandGeometry::Ribbons,
        };
        draw_strands(pass, self.strands(), geometry);
    }
    /// Bytes its generation pass writes per frame (what the copy floor compares with).
    fn bytes_written(&self) -> u64 {
        0
    }
    /// Picks what it draws for an eye at `eye` whose pixels span `pixel_angle` radians, at
    /// `detail` (back-facing shells are skipped, distant ones drawn with fewer shells).
    fn face(&self, _eye: glam::Vec3, _pixel_angle: f32, _detail: Detail) {}
    /// Its generation pass's scope, if any.
    fn generation(&self) -> Option<&'static str> {
        self.scopes().0
    }
    /// Its camera pass's scope.
    fn camera(&self) -> &'static str {
        self.scopes().1
    }
}

/// Draws `strands`, where there are any, as `geometry` in `pass`.
pub fn draw_strands(pass: &Pass, strands: Option<Strands>, geometry: StrandGeometry) {
    if let Some(strands) = strands {
        let stride = pass.detail.strand_stride();
        pass.p
            .raster
            .strands
            .record(pass.draw(), strands, geometry, stride, pass.pixel_m);
    }
}

/// Draws `strands`, where there are any, into a light's `target` map: one in
/// [`light_strand_stride`] into the opacity slices, every one into a depth map (where each
/// blocks its ray as a line would).
pub fn draw_light_strands(pass: &Pass, strands: Option<Strands>, target: LightTarget) {
    if let Some(strands) = strands {
        let (geometry, stride) = match target {
            LightTarget::Slices => {
                let stride = light_strand_stride(strands.count, strands.light_stride);
                (StrandGeometry::Opacity, stride)
            }
            LightTarget::Depth => (StrandGeometry::ShadowDepth, 1),
        };
        pass.p
            .raster
            .strands
            .record(pass.draw(), strands, geometry, stride, pass.pixel_m);
    }
}
