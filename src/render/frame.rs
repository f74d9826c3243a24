//! The frame: orders the passes, owns the targets, and reads the image back.
//!
//! expand strands → head → strands → resolve → readback

use super::braid_extrude::{BraidBuffers, BraidExtrudePass};
use super::braid_pass::{BraidPass, CapLayout};
use super::camera::Camera;
use super::coil_expand::{CoilExpandPass, CoilStrands};
use super::head_pass::{HeadBuffers, HeadPass};
use super::osm_pass::{LightTarget, OsmTargets, ShadowDepth};
use super::scene::{self, HeadModel, StraightModel};
use super::shell_gen::{ShellGenPass, ShellTextures};
use super::shell_pass::ShellMeshBuffers;
use super::shell_pass::{ShellBuffers, ShellPass};
use super::strand_expand::{StrandBuffers, StrandExpandPass};
use super::strand_pass::{StrandGeometry, StrandPass};
use crate::error::{Error, Result};
use crate::gpu::{
    self, Access, Buffer, Gpu, Image, ImageDesc, MemoryLocation, PassTime, Profiler, Sampler,
};
use crate::shared::{MAX_LIGHTS, STRAND_POINTS};
use crate::style::{Hair, IlluminationMode, ShadowMode, Shadows, Style};
use ash::vk;
use glam::{Mat4, Vec4};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Colour format of every target (linear shading, sRGB storage).
pub const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;
/// Depth format.
pub const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;
/// Largest image side accepted.
pub const MAX_SIDE: u32 = 8192;

/// Per-frame uniforms; mirrors `glsl/common/frame.glsl` (std140).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct FrameUniforms {
    view_proj: Mat4,
    eye: Vec4,
    light_dir: [Vec4; MAX_LIGHTS as usize],
    light_color: [Vec4; MAX_LIGHTS as usize],
    ambient: Vec4,
    hair_color: Vec4,
    spec_color: Vec4,
    material0: Vec4,
    material1: Vec4,
    skin_color: Vec4,
    viewport: Vec4,
    options: Vec4,
    light_view_proj: [Mat4; MAX_LIGHTS as usize],
    osm: Vec4,
    shadow: Vec4,
}

const _: () = assert!(
    std::mem::size_of::<FrameUniforms>()
        == 64 * (1 + MAX_LIGHTS as usize) + 16 * (1 + 2 * MAX_LIGHTS as usize + 10)
);

impl FrameUniforms {
    /// Uniforms for `style` seen through `camera` at `width`×`height` with `samples` MSAA.
    pub fn new(
        style: &Style,
        camera: &Camera,
        width: u32,
        height: u32,
        samples: u32,
    ) -> FrameUniforms {
        let look = &style.look;
        let mut light_dir = [Vec4::ZERO; MAX_LIGHTS as usize];
        let mut light_color = [Vec4::ZERO; MAX_LIGHTS as usize];
        for (i, l) in look.lights.iter().take(MAX_LIGHTS as usize).enumerate() {
            light_dir[i] = l.direction.extend(if l.point { 1.0 } else { 0.0 });
            light_color[i] = l.color.extend(0.0);
        }
        let m = &look.illumination;
        let s = &style.shadows;
        let depth_span = light_space(style, 0).2;
        let light_view_proj = std::array::from_fn(|i| light_space(style, i).0);
        FrameUniforms {
            view_proj: camera.view_proj(width as f32 / height as f32),
            eye: camera.eye().extend(camera.pixel_angle(height)),
            light_dir,
            light_color,
            ambient: look
                .ambient
                .extend(look.lights.len().min(MAX_LIGHTS as usize) as f32),
            hair_color: look.hair_color.extend(0.0),
            spec_color: look.spec_color.extend(look.scalp_tint),
            material0: Vec4::new(m.ka as f32, m.kd as f32, m.ks as f32, m.n as f32),
            material1: Vec4::new(
                m.k as f32,
                m.rho_reflect as f32,
                m.rho_transmit as f32,
                look.mode.shader_value() as f32,
            ),
            skin_color: look.skin_color.extend(0.0),
            viewport: Vec4::new(
                width as f32,
                height as f32,
                1.0 / width as f32,
                1.0 / height as f32,
            ),
            options: Vec4::new(samples as f32, 0.0, 0.0, 0.0),
            light_view_proj,
            osm: Vec4::new(
                s.slices_used() as f32,
                s.sigma,
                s.layers_per_light() as f32,
                0.0,
            ),
            shadow: Vec4::new(
                0.0,
                s.deep_layer_mm / 1000.0 / depth_span,
                SHADOW_BIAS_M / depth_span,
                shadowed_lights(style) as f32,
            ),
        }
    }

    /// The uniforms of light `light`'s opacity accumulation pass `pass`: seen from that
    /// light, for its slices starting at `pass` × 16, with ribbons one map texel wide. The
    /// depth-map pipelines take the same uniforms (they are specialized by SPEC_LIGHT_PASS).
    pub fn for_light(
        &self,
        style: &Style,
        (light, pass): (u32, u32),
        resolution: u32,
    ) -> FrameUniforms {
        let (view_proj, eye, distance) = light_space(style, light as usize);
        let per_pass = (crate::shared::OSM_PER_TARGET * crate::shared::OSM_TARGETS_PER_PASS) as f32;
        let r = resolution as f32;
        FrameUniforms {
            view_proj,
            eye: eye.extend(2.0 * LIGHT_RADIUS / r / distance),
            viewport: Vec4::new(r, r, 1.0 / r, 1.0 / r),
            options: Vec4::new(1.0, light as f32, 0.0, 0.0),
            osm: self.osm.with_w(pass as f32 * per_pass),
            // No light looks up its own maps while they are drawn.
            shadow: self.shadow.with_w(0.0),
            ..*self
        }
    }
}

/// Depth bias of the classic shadow map, m: a few texels of 0.3 mm, so that a strand does
/// not shadow itself.
const SHADOW_BIAS_M: f32 = 0.002;

/// How many of `style`'s lights cast hair shadows: the first `shadows.lights` of them.
pub fn shadowed_lights(style: &Style) -> u32 {
    style
        .shadows
        .lights
        .min(style.look.lights.len() as u32)
        .clamp(1, MAX_LIGHTS)
}

/// The shadowed lights' maps, as the shadow mode needs them, and one uniform buffer per
/// light pass. Kept across frames while the shadow settings stay the same.
pub struct LightShadows {
    /// The settings the maps were made for.
    pub settings: Shadows,
    /// Lights with maps.
    pub lights: u32,
    /// Depth map (classic shadow maps and deep opacity maps).
    pub depth: Option<ShadowDepth>,
    /// Opacity slices (OSM and deep opacity maps).
    pub slices: Option<OsmTargets>,
    frames: Vec<Buffer>,
}

impl LightShadows {
    /// Allocates the maps of shadow settings `s` for `lights` lights and the light
    /// passes' uniform buffers.
    pub fn new(gpu: &Gpu, s: Shadows, lights: u32) -> Result<LightShadows> {
        let (depth, slices) = match s.mode {
            ShadowMode::None => (None, None),
            ShadowMode::Osm => (
                None,
                Some(OsmTargets::new(gpu, s.slices, s.resolution, lights)?),
            ),
            ShadowMode::ShadowMap => (
                Some(ShadowDepth::new(
                    gpu,
                    crate::shared::SHADOW_MAP_RES,
                    lights,
                )?),
                None,
            ),
            ShadowMode::DeepOpacity => (
                Some(ShadowDepth::new(gpu, s.resolution, lights)?),
                Some(OsmTargets::new(gpu, s.slices_used(), s.resolution, lights)?),
            ),
        };
        let mut shadows = LightShadows {
            settings: s,
            lights,
            depth,
            slices,
            frames: Vec::new(),
        };
        shadows.frames = (0..shadows.light_passes().len())
            .map(|_| {
                Buffer::new(
                    gpu,
                    "light uniforms",
                    std::mem::size_of::<FrameUniforms>() as u64,
                    vk::BufferUsageFlags::STORAGE_BUFFER,
                    MemoryLocation::CpuToGpu,
                )
            })
            .collect::<Result<_>>()?;
        Ok(shadows)
    }

    /// Opacity accumulation passes of each light: layered rendering fills a light's
    /// layers in one.
    fn passes_per_light(&self, t: &OsmTargets) -> u32 {
        if self.settings.layered {
            1
        } else {
            t.passes() / t.lights
        }
    }

    /// The light passes in recording order: every light's depth map (if any) first, then
    /// each light's opacity accumulation passes, as ((light, pass), resolution, target).
    fn light_passes(&self) -> Vec<((u32, u32), u32, LightTarget)> {
        let depth = self.depth.iter().flat_map(|d| {
            (0..d.lights()).map(|light| ((light, 0), d.resolution, LightTarget::Depth))
        });
        let slices = self.slices.iter().flat_map(|t| {
            let per_light = self.passes_per_light(t);
            let passes = per_light * t.lights;
            (0..passes).map(move |p| {
                (
                    (p / per_light, p % per_light),
                    t.resolution,
                    LightTarget::Slices,
                )
            })
        });
        depth.chain(slices).collect()
    }

    /// Writes the light passes' uniforms for a frame of `style` with `uniforms`.
    fn write(&mut self, style: &Style, uniforms: &FrameUniforms) {
        for ((pass, resolution, _), b) in self.light_passes().into_iter().zip(&mut self.frames) {
            b.write(std::slice::from_ref(
                &uniforms.for_light(style, pass, resolution),
            ));
        }
    }

    /// Whether the mode draws anything.
    pub fn any(&self) -> bool {
        self.depth.is_some() || self.slices.is_some()
    }

    /// Records the depth map, then the opacity slices; leaves the slices as colour
    /// attachments (see `OsmTargets::to_sampled`) and the depth map ready for sampling.
    fn record(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        passes: (&StrandPass, &BraidPass, &ShellPass),
        scene: &PreparedScene,
        blank: &FrameMaps,
    ) {
        let mut frames = self.frames.iter();
        let blank_inputs = |frame| FrameInputs {
            frame,
            osm: blank.osm,
            shadow_depth: blank.depth,
        };
        if let Some(d) = &self.depth {
            let depth_frames: Vec<&Buffer> = frames.by_ref().take(d.lights() as usize).collect();
            d.record(gpu, cmd, |light| {
                let inputs = blank_inputs(depth_frames[light as usize]);
                record_hair(gpu, cmd, passes, scene, &inputs, LightTarget::Depth)
            });
        }
        if let Some(t) = &self.slices {
            t.to_attachment(gpu, cmd);
            let layered = self.settings.layered;
            let per_light = self.passes_per_light(t);
            for (pass, frame) in frames.enumerate() {
                let inputs = FrameInputs {
                    frame,
                    osm: blank.osm,
                    shadow_depth: self
                        .depth
                        .as_ref()
                        .map_or(blank.depth, |d| d.descriptor(blank.depth_sampler)),
                };
                if layered {
                    let layers = StrandGeometry::OpacityLayers(t.layers_per_light());
                    t.record_layered(gpu, cmd, pass as u32 / per_light, || {
                        for strands in scene.drawn_strands() {
                            passes.0.record(gpu, cmd, &inputs, strands, layers);
                        }
                    });
                    continue;
                }
                t.record_pass(gpu, cmd, pass as u32, || {
                    record_hair(gpu, cmd, passes, scene, &inputs, LightTarget::Slices)
                });
            }
        }
    }

    /// The maps as the main passes bind them.
    fn inputs<'a>(&self, frame: &'a Buffer, blank: &FrameMaps) -> FrameInputs<'a> {
        FrameInputs {
            frame,
            osm: self
                .slices
                .as_ref()
                .map_or(blank.osm, |t| t.descriptor(blank.osm_sampler)),
            shadow_depth: self
                .depth
                .as_ref()
                .map_or(blank.depth, |d| d.descriptor(blank.depth_sampler)),
        }
    }
}

/// Samplers, and the blank maps bound where a mode has none, so every pipeline always has
/// both of its shadow inputs.
struct FrameMaps {
    osm: vk::DescriptorImageInfo,
    depth: vk::DescriptorImageInfo,
    osm_sampler: vk::Sampler,
    depth_sampler: vk::Sampler,
}

/// Every form of hair in `scene` drawn into one of the light's maps.
fn record_hair(
    gpu: &Gpu,
    cmd: vk::CommandBuffer,
    (strand_pass, braid_pass, shell_pass): (&StrandPass, &BraidPass, &ShellPass),
    scene: &PreparedScene,
    inputs: &FrameInputs,
    target: LightTarget,
) {
    let geometry = match target {
        LightTarget::Slices => StrandGeometry::Opacity,
        LightTarget::Depth => StrandGeometry::ShadowDepth,
    };
    for strands in scene.drawn_strands() {
        strand_pass.record(gpu, cmd, inputs, strands, geometry);
    }
    for (c, width) in scene.coils() {
        strand_pass.record(gpu, cmd, inputs, (&c.strands, c.count, width), geometry);
    }
    for (b, _) in scene.braids() {
        braid_pass.record_osm(gpu, cmd, inputs, b, target);
    }
    for (buffers, textures) in scene.shells() {
        shell_pass.record_osm(gpu, cmd, inputs, buffers, textures, target);
    }
}

/// The hair mask of every head vertex: the hairline, limited to the union of the layers'
/// regions, so the scalp takes the hair colour only where some layer grows.
fn scalp_mask(style: &Style, head: &HeadModel) -> Vec<f32> {
    if style.layers.is_empty() || style.layers.iter().any(|l| l.region.is_all()) {
        return head.mask.clone();
    }
    let centre = head.head.scalp_center();
    head.mesh
        .positions
        .iter()
        .zip(&head.mask)
        .map(|(&p, &m)| {
            let inside = crate::model::scalp::coordinates(p - centre).map_or(0.0, |uv| {
                style
                    .layers
                    .iter()
                    .map(|l| l.region.weight(uv))
                    .fold(0.0, f32::max)
            });
            m * inside
        })
        .collect()
}

/// IEEE half to f32 (for reading opacity maps back).
fn half_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = ((h >> 10) & 0x1f) as i32;
    let frac = (h & 0x3ff) as f32;
    sign * match exp {
        0 => frac * 2f32.powi(-24),
        31 => f32::INFINITY,
        _ => (1.0 + frac / 1024.0) * 2f32.powi(exp - 15),
    }
}

/// Radius (m) of the sphere around the head that the lights' maps cover.
pub const LIGHT_RADIUS: f32 = 0.32;

/// Light `i`'s orthographic view of the hair: depth 0..1 spans the sphere of LIGHT_RADIUS
/// around the head, so the K slices lie between the hair's near and far bounds. Returns
/// the matrix, an eye point on the light side, and its distance.
pub fn light_space(style: &Style, i: usize) -> (Mat4, glam::Vec3, f32) {
    let centre = glam::Vec3::new(0.0, -0.07, -0.01) * style.head.scale;
    let to_light = style.look.lights.get(i).map_or(glam::Vec3::Y, |l| {
        if l.point {
            (l.direction - centre).normalize_or(glam::Vec3::Y)
        } else {
            l.direction.normalize_or(glam::Vec3::Y)
        }
    });
    let r = LIGHT_RADIUS * style.head.scale;
    let eye = centre + to_light * (2.0 * r);
    let up = if to_light.y.abs() > 0.95 {
        glam::Vec3::Z
    } else {
        glam::Vec3::Y
    };
    let view = Mat4::look_at_rh(eye, centre, up);
    let proj = Mat4::orthographic_rh(-r, r, -r, r, r, 3.0 * r);
    (proj * view, eye, 2.0 * r)
}

/// One layer made ready for the GPU.
enum LayerGpu {
    /// Straightened hair: its control hairs and expansion buffers, and the strand width.
    Straight(Box<StraightModel>, StrandBuffers, f32),
    /// Curly hair drawn as explicit coiled strands, and their width.
    Coils(CoilStrands, f32),
    /// Curly hair drawn as shells.
    Shells(Box<ShellBuffers>, ShellTextures),
    /// Braids or twists, and the cap with partings laid out like them.
    Braids(BraidBuffers, Option<(ShellMeshBuffers, CapLayout)>),
    /// Strands from a `.hair` file: the strand buffer, strand count and width.
    Imported(Buffer, u32, f32),
}

/// The cap of a braided layer, as the braid pass draws it.
type Cap = (ShellMeshBuffers, CapLayout);

/// A style made ready for the GPU.
pub struct PreparedScene {
    /// The style.
    pub style: Style,
    /// Its head model.
    pub head: Arc<HeadModel>,
    head_buffers: HeadBuffers,
    layers: Vec<LayerGpu>,
    /// Whether a render has run the generation passes into the buffers above.
    generated: AtomicBool,
}

impl PreparedScene {
    /// Makes the next render run the generation passes again (their shaders changed).
    pub fn regenerate(&self) {
        self.generated.store(false, Ordering::Release);
    }

    /// The control hairs of the first straight layer, if there is one.
    pub fn straight(&self) -> Option<&StraightModel> {
        self.layers.iter().find_map(|l| match l {
            LayerGpu::Straight(m, _, _) => Some(&**m),
            _ => None,
        })
    }

    /// Every straight layer's strands, with their width.
    fn strands(&self) -> impl Iterator<Item = (&StrandBuffers, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Straight(_, s, w) => Some((s, *w)),
            _ => None,
        })
    }

    /// Every strand the strand pass draws as hair of its own layer: straight layers' and
    /// imported ones, as (buffer, strands, width).
    fn drawn_strands(&self) -> impl Iterator<Item = (&Buffer, u32, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Straight(_, s, w) => Some((&s.strands, s.count, *w)),
            LayerGpu::Imported(b, n, w) => Some((b, *n, *w)),
            _ => None,
        })
    }

    /// Every curly layer drawn as coiled strands, with their width.
    fn coils(&self) -> impl Iterator<Item = (&CoilStrands, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Coils(c, w) => Some((c, *w)),
            _ => None,
        })
    }

    /// Every curly layer drawn as shells.
    fn shells(&self) -> impl Iterator<Item = (&ShellBuffers, &ShellTextures)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Shells(b, t) => Some((&**b, t)),
            _ => None,
        })
    }

    /// Every braided layer, with its cap.
    fn braids(&self) -> impl Iterator<Item = (&BraidBuffers, Option<&Cap>)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Braids(b, c) => Some((b, c.as_ref())),
            _ => None,
        })
    }

    /// Number of explicit coiled strands, when curly hair is drawn as strands.
    pub fn coiled_strands(&self) -> Option<u32> {
        self.coils().map(|(c, _)| c.count).reduce(|a, b| a + b)
    }

    /// Triangles of the braid and twist wisps, if any.
    pub fn braid_triangles(&self) -> Option<u64> {
        self.braids().map(|(b, _)| b.triangles).reduce(|a, b| a + b)
    }

    /// Number of shells of the first curly layer drawn as shells.
    pub fn shell_count(&self) -> Option<u32> {
        self.shells().next().map(|(_, t)| t.params.shells)
    }

    /// Bytes each compute pass writes per frame, by pass name: what the copy floor is for.
    pub fn bytes_written(&self) -> Vec<(&'static str, u64)> {
        let strand_bytes = |n: u32| n as u64 * STRAND_POINTS as u64 * 16;
        let mut out: Vec<(&'static str, u64)> = Vec::new();
        let mut add = |name: &'static str, bytes: u64| match out.iter_mut().find(|o| o.0 == name) {
            Some(o) => o.1 += bytes,
            None => out.push((name, bytes)),
        };
        for (s, _) in self.strands() {
            add("strand expansion", strand_bytes(s.count));
        }
        for (_, t) in self.shells() {
            // Two RGBA8 maps per shell, plus a third more for their mips.
            let texels = (crate::shared::SHELL_TEXELS as u64).pow(2) * t.params.shells as u64;
            add("shell generation", texels * 4 * 2 * 4 / 3);
        }
        for (c, _) in self.coils() {
            add("coil expansion", strand_bytes(c.count));
        }
        for (b, _) in self.braids() {
            add("braid extrusion", b.bytes_written());
        }
        out
    }
}

/// Braid vertices as read back (position + arc length, normal + ring, tangent + wisp) and
/// triangle indices.
pub type BraidMesh = (Vec<[f32; 12]>, Vec<u32>);

/// What every raster pass binds: the frame's uniforms and the key light's opacity maps.
pub struct FrameInputs<'a> {
    /// Per-frame uniforms.
    pub frame: &'a Buffer,
    /// The opacity shadow maps (a 1×1 blank array when the mode has none).
    pub osm: vk::DescriptorImageInfo,
    /// The light's depth map (a 1×1 blank when the mode has none).
    pub shadow_depth: vk::DescriptorImageInfo,
}

impl FrameInputs<'_> {
    /// The three bindings, for pipelines that need nothing else.
    pub fn bound(&self) -> [crate::gpu::Bound; 3] {
        [
            crate::gpu::Bound::Buffer(crate::shared::BIND_FRAME, self.frame.descriptor()),
            crate::gpu::Bound::Image(crate::shared::BIND_OSM, self.osm),
            crate::gpu::Bound::Image(crate::shared::BIND_SHADOW_DEPTH, self.shadow_depth),
        ]
    }
}

/// Size and view of one render. `Default` is 1280×720 from the default camera.
#[derive(Debug, Clone, Copy)]
pub struct RenderSettings {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Camera.
    pub camera: Camera,
    /// Run the generation passes (strand expansion, shell generation, coil expansion, braid
    /// extrusion) even when this scene already has their output: benchmarks measure them
    /// every frame, a viewer only once per scene.
    pub regenerate: bool,
}

impl RenderSettings {
    /// A `width`×`height` render from `camera` (the style's own is `style.camera`).
    pub fn new(width: u32, height: u32, camera: Camera) -> RenderSettings {
        RenderSettings {
            width,
            height,
            camera,
            regenerate: false,
        }
    }
}

impl Default for RenderSettings {
    fn default() -> RenderSettings {
        RenderSettings::new(1280, 720, Camera::default())
    }
}

/// A finished render.
pub struct Rendered {
    /// The picture.
    pub image: image::RgbaImage,
    /// GPU time per pass.
    pub passes: Vec<PassTime>,
    /// Bytes allocated on the device while the frame's targets existed.
    pub gpu_bytes: u64,
}

/// What a raster pass's pipelines are built for: the frame's targets and its shadow mode.
#[derive(Debug, Clone, Copy)]
pub struct RasterTargets {
    /// Colour target format.
    pub color: vk::Format,
    /// Depth target format.
    pub depth: vk::Format,
    /// MSAA samples.
    pub samples: vk::SampleCountFlags,
    /// Shadow mode the shading code is specialized for (see `glsl/common/osm.glsl`).
    pub shadow: ShadowMode,
}

impl RasterTargets {
    /// The pipelines' specialization constants: SPEC_SHADOW_MODE, and SPEC_LIGHT_PASS for
    /// the camera's view (`osm_desc` and `shadow_depth_desc` set the light's).
    pub fn specialization(&self) -> [u32; 2] {
        [self.shadow.shader_value(), crate::shared::LIGHT_PASS_NONE]
    }
}

/// The raster pipelines, built for one shadow mode.
struct RasterPasses {
    head: HeadPass,
    strands: StrandPass,
    shells: ShellPass,
    braid_pass: BraidPass,
}

impl RasterPasses {
    fn new(gpu: &Gpu, samples: vk::SampleCountFlags, shadow: ShadowMode) -> Result<RasterPasses> {
        let t = RasterTargets {
            color: COLOR_FORMAT,
            depth: DEPTH_FORMAT,
            samples,
            shadow,
        };
        Ok(RasterPasses {
            head: HeadPass::new(gpu, t)?,
            strands: StrandPass::new(gpu, t)?,
            shells: ShellPass::new(gpu, t)?,
            braid_pass: BraidPass::new(gpu, t)?,
        })
    }
}

/// The pipelines of every pass.
pub struct Renderer {
    gpu: Gpu,
    samples: vk::SampleCountFlags,
    expand: StrandExpandPass,
    shell_gen: ShellGenPass,
    coil_expand: CoilExpandPass,
    braid_extrude: BraidExtrudePass,
    raster: std::sync::Mutex<Vec<(ShadowMode, Arc<RasterPasses>)>>,
    osm_sampler: Sampler,
    depth_sampler: Sampler,
    blank_osm: OsmTargets,
    blank_depth: ShadowDepth,
    targets: Option<FrameTargets>,
    light: Option<LightShadows>,
    profiler: Profiler,
}

/// The render targets of one frame size and its uniform buffer, kept across frames.
struct FrameTargets {
    width: u32,
    height: u32,
    color: Image,
    depth: Image,
    resolved: Image,
    frame: Buffer,
}

impl FrameTargets {
    fn new(gpu: &Gpu, w: u32, h: u32, samples: vk::SampleCountFlags) -> Result<FrameTargets> {
        let attach = |usage| ImageDesc {
            width: w,
            height: h,
            layers: 1,
            mips: 1,
            format: COLOR_FORMAT,
            usage,
            samples,
        };
        let color_usage = if samples == vk::SampleCountFlags::TYPE_1 {
            vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC
        } else {
            vk::ImageUsageFlags::COLOR_ATTACHMENT
        };
        Ok(FrameTargets {
            width: w,
            height: h,
            color: Image::new(gpu, "msaa colour", attach(color_usage))?,
            depth: Image::new(
                gpu,
                "depth",
                ImageDesc {
                    format: DEPTH_FORMAT,
                    ..attach(vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT)
                },
            )?,
            resolved: Image::new(
                gpu,
                "resolved colour",
                ImageDesc {
                    samples: vk::SampleCountFlags::TYPE_1,
                    ..attach(
                        vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC,
                    )
                },
            )?,
            frame: Buffer::new(
                gpu,
                "frame uniforms",
                std::mem::size_of::<FrameUniforms>() as u64,
                vk::BufferUsageFlags::STORAGE_BUFFER,
                MemoryLocation::CpuToGpu,
            )?,
        })
    }
}

impl Renderer {
    /// Builds all pipelines (4× MSAA where the device has it).
    pub fn new(gpu: &Gpu) -> Result<Renderer> {
        let samples = gpu.msaa_samples(4);
        Ok(Renderer {
            gpu: gpu.clone(),
            samples,
            expand: StrandExpandPass::new(gpu)?,
            shell_gen: ShellGenPass::new(gpu)?,
            coil_expand: CoilExpandPass::new(gpu)?,
            braid_extrude: BraidExtrudePass::new(gpu)?,
            raster: std::sync::Mutex::new(vec![(
                ShadowMode::Osm,
                Arc::new(RasterPasses::new(gpu, samples, ShadowMode::Osm)?),
            )]),
            osm_sampler: Sampler::new(gpu, "opacity map sampler", false)?,
            depth_sampler: Sampler::nearest(gpu, "light depth sampler")?,
            blank_depth: {
                let blank = ShadowDepth::new(gpu, 1, 1)?;
                gpu::submit_once(gpu, |cmd| {
                    blank.record(gpu, cmd, |_| {});
                    Ok(())
                })?;
                blank
            },
            blank_osm: {
                // Bound where shadows are off, so every pipeline always has its map.
                let blank = OsmTargets::new(gpu, 4, 1, 1)?;
                gpu::submit_once(gpu, |cmd| {
                    blank.to_attachment(gpu, cmd);
                    blank.record_pass(gpu, cmd, 0, || {});
                    blank.to_sampled(gpu, cmd);
                    Ok(())
                })?;
                blank
            },
            targets: None,
            light: None,
            profiler: Profiler::new(gpu, 24)?,
        })
    }

    /// The raster pipelines for shadow mode `mode`, built on first use.
    fn raster(&self, mode: ShadowMode) -> Result<Arc<RasterPasses>> {
        let mut cache = self.raster.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, r)) = cache.iter().find(|(m, _)| *m == mode) {
            return Ok(r.clone());
        }
        let r = Arc::new(RasterPasses::new(&self.gpu, self.samples, mode)?);
        cache.push((mode, r.clone()));
        Ok(r)
    }

    fn blank_maps(&self) -> FrameMaps {
        FrameMaps {
            osm: self.blank_osm.descriptor(self.osm_sampler.raw),
            depth: self.blank_depth.descriptor(self.depth_sampler.raw),
            osm_sampler: self.osm_sampler.raw,
            depth_sampler: self.depth_sampler.raw,
        }
    }

    /// The context.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// MSAA samples of the render targets.
    pub fn samples(&self) -> vk::SampleCountFlags {
        self.samples
    }

    /// Validates `style`, computes its CPU model and uploads it, layer by layer.
    pub fn prepare(&self, style: &Style) -> Result<PreparedScene> {
        style.validate()?;
        let head = scene::head_model_for(style)?;
        let head_buffers = HeadBuffers::new(&self.gpu, &head, &scalp_mask(style, &head))?;
        let mut layers = Vec::new();
        for layer in &style.layers {
            let scalp = if layer.region.is_all() {
                std::borrow::Cow::Borrowed(&head.scalp)
            } else {
                std::borrow::Cow::Owned(head.scalp.restricted(|uv| layer.region.weight(uv)))
            };
            let gpu = match &layer.hair {
                Hair::Straight(h) => {
                    let Some(model) = scene::straight_model(h, style.seed, &head.head, &scalp)
                    else {
                        continue;
                    };
                    let buffers = StrandBuffers::new(&self.gpu, &model.inputs, &scalp)?;
                    LayerGpu::Straight(Box::new(model), buffers, h.width)
                }
                Hair::Curly(c) if c.explicit => LayerGpu::Coils(
                    CoilStrands::new(&self.gpu, &scalp, c, style.seed)?,
                    c.thickness / 1000.0,
                ),
                Hair::Curly(c) => {
                    let mesh = crate::model::curly::shell_mesh(&scalp, c);
                    LayerGpu::Shells(
                        Box::new(ShellBuffers::new(&self.gpu, &mesh, c)?),
                        ShellTextures::new(&self.gpu, c.gen_params(style.seed))?,
                    )
                }
                Hair::Braids(b) => {
                    let (buffers, cap) = self.prepare_braids(b, &head.head, &scalp)?;
                    LayerGpu::Braids(buffers, cap)
                }
                Hair::Imported(h) => {
                    let (points, count) =
                        crate::interchange::import::gpu_strands(h, &layer.region, &head)?;
                    let buffer = Buffer::with_data(
                        &self.gpu,
                        "imported strands",
                        &points,
                        vk::BufferUsageFlags::STORAGE_BUFFER,
                    )?;
                    LayerGpu::Imported(buffer, count, h.width)
                }
            };
            layers.push(gpu);
        }
        Ok(PreparedScene {
            style: style.clone(),
            head,
            head_buffers,
            layers,
            generated: AtomicBool::new(false),
        })
    }

    /// Spines, extrusion buffers and the cap with partings laid out like the braids.
    fn prepare_braids(
        &self,
        b: &crate::style::BraidHair,
        head: &crate::model::head::Head,
        scalp: &crate::model::scalp::Scalp,
    ) -> Result<(BraidBuffers, Option<Cap>)> {
        use crate::model::braids::Layout;
        let spines = crate::model::braids::spines(head, scalp, &b.layout, &b.curve);
        let buffers = BraidBuffers::new(&self.gpu, &spines, &b.curve)?;
        let layout = match (&b.layout, b.cap) {
            (Layout::Cornrows { rows, wave, .. }, true) => {
                let dv = 0.68 / *rows as f32;
                Some(CapLayout {
                    squares: 0,
                    v0: 0.16 + 0.5 * dv,
                    dv,
                    wave: *wave,
                    parting: 0.1,
                    ..Default::default()
                })
            }
            (Layout::Hanging { rows, columns, .. }, true) => {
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
                Some((
                    ShellMeshBuffers::scalp(&self.gpu, "scalp cap", &grid)?,
                    layout,
                ))
            }
            None => None,
        };
        Ok((buffers, cap))
    }

    /// Runs only the expansion pass and reads every straight layer's strands back, layer
    /// after layer, [`STRAND_POINTS`] points each (for tests and export).
    pub fn expand_and_read(&self, scene: &PreparedScene) -> Result<Vec<Vec4>> {
        let mut out = Vec::new();
        for (strands, _) in scene.strands() {
            let host = gpu::submit_once(&self.gpu, |cmd| {
                self.expand.record(&self.gpu, cmd, strands);
                gpu::copy_buffer_to_host(&self.gpu, cmd, &strands.strands)
            })?;
            let raw: Vec<[f32; 4]> = host.read();
            out.extend(
                raw.into_iter()
                    .take(strands.count as usize * STRAND_POINTS as usize)
                    .map(Vec4::from),
            );
        }
        Ok(out)
    }

    /// Runs the coil expansion of every curly layer drawn as strands and reads the coiled
    /// strands back, [`STRAND_POINTS`] points each.
    pub fn coils_and_read(&self, scene: &PreparedScene) -> Result<Vec<Vec4>> {
        let mut out = Vec::new();
        for (coils, _) in scene.coils() {
            let host = gpu::submit_once(&self.gpu, |cmd| {
                self.coil_expand.record(&self.gpu, cmd, coils);
                gpu::copy_buffer_to_host(&self.gpu, cmd, &coils.strands)
            })?;
            let raw: Vec<[f32; 4]> = host.read();
            out.extend(
                raw.into_iter()
                    .take(coils.count as usize * STRAND_POINTS as usize)
                    .map(Vec4::from),
            );
        }
        Ok(out)
    }

    /// Runs the shell generation pass and reads mip 0 of every shell back: (opacity,
    /// tangent) images per shell, or `None` for a style without curly hair.
    pub fn shell_maps(
        &self,
        scene: &PreparedScene,
    ) -> Result<Option<Vec<(image::RgbaImage, image::RgbaImage)>>> {
        let Some((_, textures)) = scene.shells().next() else {
            return Ok(None);
        };
        let gpu = &self.gpu;
        let (o, t) = gpu::submit_once(gpu, |cmd| {
            self.shell_gen.record(gpu, cmd, textures);
            let read = |img: &Image| {
                gpu::image_barrier(
                    gpu,
                    cmd,
                    img,
                    (
                        super::readers::SHELL_MAPS,
                        vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
                    ),
                    (Access::TRANSFER_READ, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
                );
                gpu::copy_image_to_buffer(gpu, cmd, img, 4)
            };
            Ok((read(&textures.opacity)?, read(&textures.tangent)?))
        })?;
        let (w, layers) = (crate::shared::SHELL_TEXELS, textures.params.shells);
        let split = |b: &Buffer| -> Vec<image::RgbaImage> {
            let bytes: Vec<u8> = b.read();
            (0..layers as usize)
                .map(|l| {
                    let n = (w * w * 4) as usize;
                    image::RgbaImage::from_raw(w, w, bytes[l * n..(l + 1) * n].to_vec())
                        .expect("a full layer")
                })
                .collect()
        };
        Ok(Some(split(&o).into_iter().zip(split(&t)).collect()))
    }

    /// Builds the key light's opacity maps alone and reads them back: one Vec of
    /// accumulated opacity per slice, texels row by row.
    pub fn opacity_slices(&self, scene: &PreparedScene) -> Result<Vec<Vec<f32>>> {
        let mut style = scene.style.clone();
        if style.shadows.slices_used() == 0 {
            style.shadows.mode = ShadowMode::Osm;
        }
        let s = style.shadows;
        let uniforms = FrameUniforms::new(&style, &style.camera, 1, 1, 1);
        let gpu = &self.gpu;
        let mut shadows = LightShadows::new(gpu, s, shadowed_lights(&style))?;
        shadows.write(&style, &uniforms);
        let t = shadows.slices.as_ref().expect("a mode with slices");
        let raster = self.raster(style.shadows.mode)?;
        let blank = self.blank_maps();
        let host = gpu::submit_once(gpu, |cmd| {
            for (st, _) in scene.strands() {
                self.expand.record(gpu, cmd, st);
            }
            for (c, _) in scene.coils() {
                self.coil_expand.record(gpu, cmd, c);
            }
            let passes = (&raster.strands, &raster.braid_pass, &raster.shells);
            shadows.record(gpu, cmd, passes, scene, &blank);
            gpu::image_barrier(
                gpu,
                cmd,
                &t.image,
                (
                    Access::COLOR_ATTACHMENT,
                    vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
                ),
                (Access::TRANSFER_READ, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
            );
            gpu::copy_image_to_buffer(gpu, cmd, &t.image, 8)
        })?;
        let halves: Vec<u16> = host.read();
        let texels = (t.resolution * t.resolution) as usize;
        let per = crate::shared::OSM_PER_TARGET as usize;
        Ok((0..s.slices_used() as usize)
            .map(|k| {
                let (layer, channel) = (k / per, k % per);
                (0..texels)
                    .map(|i| half_to_f32(halves[(layer * texels + i) * 4 + channel]))
                    .collect()
            })
            .collect())
    }

    /// Runs the braid extrusion of every braided layer and reads the vertices (12 floats
    /// each) and indices back as one mesh, or `None` without braids.
    pub fn braid_mesh(&self, scene: &PreparedScene) -> Result<Option<BraidMesh>> {
        let gpu = &self.gpu;
        let mut mesh: Option<BraidMesh> = None;
        for (braids, _) in scene.braids() {
            let (v, i) = gpu::submit_once(gpu, |cmd| {
                self.braid_extrude.record(gpu, cmd, braids);
                Ok((
                    gpu::copy_buffer_to_host(gpu, cmd, &braids.vertices)?,
                    gpu::copy_buffer_to_host(gpu, cmd, &braids.indices)?,
                ))
            })?;
            let (verts, idx): (Vec<[f32; 12]>, Vec<u32>) = (v.read(), i.read());
            let m = mesh.get_or_insert_with(Default::default);
            let base = m.0.len() as u32;
            m.0.extend(verts);
            m.1.extend(idx.into_iter().map(|k| k + base));
        }
        Ok(mesh)
    }

    /// Renders one frame offscreen and reads it back.
    pub fn render(&mut self, scene: &PreparedScene, settings: &RenderSettings) -> Result<Rendered> {
        let (w, h) = (settings.width, settings.height);
        if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE {
            return Err(Error::Input(format!(
                "image size must be 1..={MAX_SIDE} on each side, got {w}x{h}"
            )));
        }
        let gpu = self.gpu.clone();
        // Targets and light maps are kept while the size and shadow settings stay the same.
        let mut targets = match self.targets.take() {
            Some(t) if (t.width, t.height) == (w, h) => t,
            _ => FrameTargets::new(&gpu, w, h, self.samples)?,
        };
        let lights = shadowed_lights(&scene.style);
        let mut shadows = match self.light.take() {
            Some(l) if l.settings == scene.style.shadows && l.lights == lights => l,
            _ => LightShadows::new(&gpu, scene.style.shadows, lights)?,
        };
        let gpu_bytes = gpu.allocated_bytes();
        let uniforms =
            FrameUniforms::new(&scene.style, &settings.camera, w, h, self.samples.as_raw());
        targets.frame.write(std::slice::from_ref(&uniforms));
        shadows.write(&scene.style, &uniforms);
        let (color, depth, resolved) = (&targets.color, &targets.depth, &targets.resolved);
        let raster = self.raster(scene.style.shadows.mode)?;
        let blank = self.blank_maps();
        let main_inputs = shadows.inputs(&targets.frame, &blank);
        let frame = &main_inputs;
        let bg = scene.style.look.background;
        let clear = vk::ClearValue {
            color: vk::ClearColorValue {
                float32: [bg.x, bg.y, bg.z, 1.0],
            },
        };
        let clear_depth = vk::ClearValue {
            depth_stencil: vk::ClearDepthStencilValue {
                depth: 1.0,
                stencil: 0,
            },
        };
        let extent = vk::Extent2D {
            width: w,
            height: h,
        };
        let profiler = &mut self.profiler;
        let (shell_gen, shell_pass, coil_expand) =
            (&self.shell_gen, &raster.shells, &self.coil_expand);
        let (braid_extrude, braid_pass) = (&self.braid_extrude, &raster.braid_pass);
        let (expand, head_pass, strand_pass, resolve_mode) = (
            &self.expand,
            &raster.head,
            &raster.strands,
            self.samples != vk::SampleCountFlags::TYPE_1,
        );

        for (b, _) in scene.shells() {
            b.face(settings.camera.eye());
        }
        let generate = settings.regenerate || !scene.generated.load(Ordering::Acquire);
        let readback = gpu::submit_once(&gpu, |cmd| {
            profiler.begin_frame(cmd);
            // One timed pass per form, over all of its layers.
            if generate && scene.strands().next().is_some() {
                profiler.pass(cmd, "strand expansion", |cmd| {
                    scene
                        .strands()
                        .for_each(|(s, _)| expand.record(&gpu, cmd, s))
                });
            }
            if generate && scene.shells().next().is_some() {
                profiler.pass(cmd, "shell generation", |cmd| {
                    scene
                        .shells()
                        .for_each(|(_, t)| shell_gen.record(&gpu, cmd, t))
                });
            }
            if generate && scene.coils().next().is_some() {
                profiler.pass(cmd, "coil expansion", |cmd| {
                    scene
                        .coils()
                        .for_each(|(c, _)| coil_expand.record(&gpu, cmd, c))
                });
            }
            if generate && scene.braids().next().is_some() {
                profiler.pass(cmd, "braid extrusion", |cmd| {
                    scene
                        .braids()
                        .for_each(|(b, _)| braid_extrude.record(&gpu, cmd, b))
                });
            }
            if shadows.any() {
                let name = match scene.style.shadows.mode {
                    ShadowMode::ShadowMap => "shadow map",
                    ShadowMode::DeepOpacity => "deep opacity maps",
                    _ => "opacity shadow maps",
                };
                profiler.pass(cmd, name, |cmd| {
                    let passes = (strand_pass, braid_pass, shell_pass);
                    shadows.record(&gpu, cmd, passes, scene, &blank);
                    if let Some(t) = &shadows.slices {
                        t.to_sampled(&gpu, cmd);
                    }
                });
            }
            let to_attachment = |img: &Image, access| {
                let layout = if gpu::aspect_of(img.desc.format) == vk::ImageAspectFlags::COLOR {
                    vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL
                } else {
                    vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL
                };
                gpu::image_barrier(
                    &gpu,
                    cmd,
                    img,
                    (Access::NONE, vk::ImageLayout::UNDEFINED),
                    (access, layout),
                );
            };
            to_attachment(color, Access::COLOR_ATTACHMENT);
            to_attachment(depth, Access::DEPTH_ATTACHMENT);
            to_attachment(resolved, Access::COLOR_ATTACHMENT);
            let begin = |load: vk::AttachmentLoadOp, resolve: bool| {
                let mut c = vk::RenderingAttachmentInfo::default()
                    .image_view(color.view)
                    .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                    .load_op(load)
                    .store_op(vk::AttachmentStoreOp::STORE)
                    .clear_value(clear);
                if resolve {
                    c = c
                        .resolve_mode(if resolve_mode {
                            vk::ResolveModeFlags::AVERAGE
                        } else {
                            vk::ResolveModeFlags::NONE
                        })
                        .resolve_image_view(resolved.view)
                        .resolve_image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL);
                }
                let d = vk::RenderingAttachmentInfo::default()
                    .image_view(depth.view)
                    .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
                    .load_op(load)
                    .store_op(vk::AttachmentStoreOp::STORE)
                    .clear_value(clear_depth);
                let cs = [c];
                let info = vk::RenderingInfo::default()
                    .render_area(vk::Rect2D {
                        offset: vk::Offset2D::default(),
                        extent,
                    })
                    .layer_count(1)
                    .color_attachments(&cs)
                    .depth_attachment(&d);
                gpu::begin_rendering(&gpu, cmd, &info);
            };
            let end = || unsafe { gpu.device.cmd_end_rendering(cmd) };
            profiler.pass(cmd, "head", |_| {
                begin(vk::AttachmentLoadOp::CLEAR, false);
                head_pass.record(&gpu, cmd, frame, &scene.head_buffers);
                end();
            });
            if scene.drawn_strands().next().is_some() {
                let geometry = if scene.style.look.mode == IlluminationMode::LambertPhong {
                    StrandGeometry::Tubes
                } else {
                    StrandGeometry::Ribbons
                };
                profiler.pass(cmd, "strands", |_| {
                    begin(vk::AttachmentLoadOp::LOAD, false);
                    for strands in scene.drawn_strands() {
                        strand_pass.record(&gpu, cmd, frame, strands, geometry);
                    }
                    end();
                });
            }
            if scene.coils().next().is_some() {
                profiler.pass(cmd, "coiled strands", |_| {
                    begin(vk::AttachmentLoadOp::LOAD, false);
                    for (c, width) in scene.coils() {
                        strand_pass.record(
                            &gpu,
                            cmd,
                            frame,
                            (&c.strands, c.count, width),
                            StrandGeometry::Ribbons,
                        );
                    }
                    end();
                });
            }
            if scene.braids().next().is_some() {
                profiler.pass(cmd, "braids", |_| {
                    begin(vk::AttachmentLoadOp::LOAD, false);
                    for (b, cap) in scene.braids() {
                        braid_pass.record(&gpu, cmd, frame, b, cap.map(|(m, l)| (m, l)));
                    }
                    end();
                });
            }
            if scene.shells().next().is_some() {
                profiler.pass(cmd, "shells", |_| {
                    begin(vk::AttachmentLoadOp::LOAD, false);
                    for (buffers, textures) in scene.shells() {
                        shell_pass.record(&gpu, cmd, frame, buffers, textures);
                    }
                    end();
                });
            }
            profiler.pass(cmd, "resolve", |_| {
                if resolve_mode {
                    begin(vk::AttachmentLoadOp::LOAD, true);
                    end();
                }
            });
            profiler.pass(cmd, "readback", |_| {
                let src = if resolve_mode { resolved } else { color };
                gpu::image_barrier(
                    &gpu,
                    cmd,
                    src,
                    (
                        Access::COLOR_ATTACHMENT,
                        vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL,
                    ),
                    (Access::TRANSFER_READ, vk::ImageLayout::TRANSFER_SRC_OPTIMAL),
                );
                gpu::copy_image_to_buffer(&gpu, cmd, src, 4)
            })
        })?;
        scene.generated.store(true, Ordering::Release);
        self.targets = Some(targets);
        self.light = Some(shadows);
        let passes = self.profiler.results()?;
        let pixels: Vec<u8> = readback.read();
        let image = image::RgbaImage::from_raw(w, h, pixels[..(w * h * 4) as usize].to_vec())
            .expect("readback holds w*h texels");
        Ok(Rendered {
            image,
            passes,
            gpu_bytes,
        })
    }
}
