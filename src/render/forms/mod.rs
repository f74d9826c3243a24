//! The forms of hair, each one module behind one interface, [`Form`]: what the frame asks
//! of a layer (generation, the light passes, the camera pass, the bytes it writes).
//!
//! A new form is a module here, its passes and `glsl/` folders as any pass's, and one arm
//! in [`prepare`]; it names its profiler scopes in [`GENERATION`] and [`CAMERA`].

mod braids;
mod coils;
mod imported;
mod shells;
mod straight;
mod strays;

pub use braids::BraidLayer;
pub use coils::CoilLayer;
pub use imported::ImportedLayer;
pub use shells::ShellLayer;
pub use straight::StraightLayer;
pub use strays::Strays;

use super::braid_splat::Splat;
use super::detail::Detail;
use super::head_model::HeadModel;
use super::osm_pass::LightTarget;
use super::pipelines::{ComputePasses, Pipelines};
use super::strand_pass::{StrandGeometry, Strands};
use super::targets::{Draw, FrameInputs};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::scalp::Scalp;
use crate::render::scene::{Hair, HairLayer, IlluminationMode, Scene};
use ash::vk;
use std::any::Any;

/// The generation passes' profiler scopes, in the order the frame runs them.
pub const GENERATION: &[&str] = &[
    "strand expansion",
    "shell generation",
    "coil expansion",
    "braid extrusion",
];

/// The camera passes' profiler scopes after the head, in drawing order: shells last, as
/// they blend over everything. The light passes draw in the same order.
pub const CAMERA: &[&str] = &["strands", "coiled strands", "braids", "shells"];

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
    /// Its profiler scopes: its generation pass (one of [`GENERATION`]), if it has one,
    /// and its camera pass (one of [`CAMERA`]).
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
    /// Whether it goes into light maps of cells `texel_m` wide (two texels) by the splat
    /// ([`crate::render::braid_splat`]) in shadow mode `osm`, not by its `draw_light`.
    fn splats_light(&self, _texel_m: f32) -> bool {
        false
    }
    /// Records its splat into a light pass's slices, where it [`splats_light`](Form::splats_light).
    fn splat_light(&self, _s: &Splat) {}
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
    /// Draws it from the camera, lit, for `style`: strands as tubes for Lambert/Phong
    /// (Fig. 6a) at full detail, else as ribbons.
    fn draw(&self, pass: &Pass, style: &Scene) {
        // Tubes cost TUBE_SIDES ribbons each: below full detail, ribbons stand in.
        let geometry = match style.look.mode {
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

/// From this level of detail on, the stray hairs standing out of shells and locs are not
/// drawn: millimetres long, they are under a pixel there, and each costs a strand.
pub const NO_STRAYS_LOD: u32 = 2;

pub use super::strand_pass::LIGHT_STRAND_STRIDE;

/// The same for stray hairs (loc fuzz, frizz): a few millimetres of hair a hair wide each,
/// scattered about the surface they stand out of, they add a faint even haze to the maps,
/// gathered into fewer, wider lines as well as into many (locs' images against none at
/// all in the maps: FLIP 0.0003–0.0008). They were 28 of locs' 48 ms of light maps at
/// 640×360 at four strays a line (thirty-first session).
pub const LIGHT_STRAY_STRIDE: u32 = 16;

/// Fewest strands the opacity maps draw of a form, so that a sparse one (control hairs, a
/// few locks) keeps each strand's own shadow.
pub const LIGHT_MIN_STRANDS: u32 = 512;

/// One strand in how many of `count` the opacity maps draw. Each drawn is widened by the
/// stride (ribbon width times coverage is what a strand adds to a slice), so the maps hold
/// the same opacity, gathered into fewer lines: the camera reads them filtered, over
/// texels about as wide as a strand (0.625 mm at 1024 texels; straight strands are 0.6 mm),
/// and cannot tell the difference (FLIP mean 0.003–0.005 for `straight`, 640×360 and
/// 1920×1080, front, side and back), while the maps' vertex work falls by the stride.
pub fn light_strand_stride(count: u32, most: u32) -> u32 {
    let mut stride = most;
    while stride > 1 && count / stride < LIGHT_MIN_STRANDS {
        stride /= 2;
    }
    stride
}

/// Draws `strands`, where there are any, as `geometry` in `pass`.
fn draw_strands(pass: &Pass, strands: Option<Strands>, geometry: StrandGeometry) {
    if let Some(strands) = strands {
        let stride = pass.detail.strand_stride();
        pass.p
            .raster
            .strands
            .record(pass.draw(), strands, geometry, stride, pass.pixel_m);
    }
}

/// How strands draw into the light's maps of kind `target`.
/// Draws `strands`, where there are any, into a light's `target` map: one in
/// [`light_strand_stride`] into the opacity slices, every one into a depth map (where each
/// blocks its ray as a line would).
fn draw_light_strands(pass: &Pass, strands: Option<Strands>, target: LightTarget) {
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

/// Bytes of `count` expanded strands.
fn strand_bytes(count: u32) -> u64 {
    count as u64 * crate::shared::STRAND_POINTS as u64 * 16
}

/// Makes `layer` of `style` ready on the GPU over `scalp` (the layer's region of the
/// head's); `None` for a layer with nothing to draw.
pub fn prepare(
    gpu: &Gpu,
    layer: &HairLayer,
    style: &Scene,
    head: &HeadModel,
    scalp: &Scalp,
) -> Result<Option<Box<dyn Form>>> {
    let form: Box<dyn Form> = match &layer.hair {
        Hair::Straight(h) => match StraightLayer::new(gpu, h, style.seed, head, scalp)? {
            Some(l) => Box::new(l),
            None => return Ok(None),
        },
        Hair::Curly(c) if c.explicit => Box::new(CoilLayer::new(gpu, scalp, c, style.seed)?),
        Hair::Curly(c) => Box::new(ShellLayer::new(gpu, scalp, c, style.seed)?),
        Hair::Braids(b) => Box::new(BraidLayer::new(gpu, b, head, scalp)?),
        Hair::Imported(h) => Box::new(ImportedLayer::new(gpu, h, &layer.region, head)?),
    };
    Ok(Some(form))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_maps_keep_sparse_strands_whole() {
        // straight's 2,720 strands: one in four (680 drawn).
        let most = LIGHT_STRAND_STRIDE;
        assert_eq!(light_strand_stride(2720, most), 4);
        // 1,500 would leave 375 at four: one in two (750).
        assert_eq!(light_strand_stride(1500, most), 2);
        // Control hairs and a few locks: every one.
        assert_eq!(light_strand_stride(900, most), 1);
        assert_eq!(light_strand_stride(0, most), 1);
        // Locs' 16,000 strays: one in sixteen (1,000); 6,000 would leave 375: one in eight.
        assert_eq!(light_strand_stride(16000, LIGHT_STRAY_STRIDE), 16);
        assert_eq!(light_strand_stride(6000, LIGHT_STRAY_STRIDE), 8);
    }
}
