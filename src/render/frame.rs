//! The frame: orders the passes over a prepared scene, and reads the image back.
//!
//! generation (compute) → light maps → head → strands → coils → braids → shells (the last
//! of these resolves the samples) → readback

use super::camera::Camera;
use super::detail::Detail;
use super::forms::pipelines::{ComputePasses, Pipelines, RasterPasses};
use super::forms::{self, Drawn, Form, Pass};
use super::light_shadows::{FrameMaps, LightShadows};
use super::osm_pass::{OsmTargets, ShadowDepth};
use super::prepared::PreparedScene;
use super::targets::{Draw, FrameInputs, FrameTargets, RasterKey, MAX_SIDE};
use super::uniforms::shadowed_lights;
use super::uniforms::FrameUniforms;
use crate::error::{Error, Result};
use crate::gpu::{self, Gpu, PassTime, Profiler, Sampler};
use crate::render::scene::{Scene, ShadowMode, Shadows};
use ash::vk;
use std::sync::atomic::Ordering;
use std::sync::Arc;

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
    /// every frame, a viewer only once per scene. The light maps likewise: without it they
    /// are drawn again only when the scene or its lights change, not when the view moves.
    pub regenerate: bool,
    /// How much geometry the camera passes draw: [`Detail::FULL`] but in a moving viewer.
    pub detail: Detail,
    /// The image height the light maps are sized for ([`light_resolution`]): `height`,
    /// but the window's in a viewer whose frames are smaller while it moves, so that its
    /// maps keep one size and are drawn once.
    pub light_height: u32,
}

impl RenderSettings {
    /// A `width`×`height` render from `camera` (the style's own is `style.camera`).
    pub fn new(width: u32, height: u32, camera: Camera) -> RenderSettings {
        RenderSettings {
            width,
            height,
            camera,
            regenerate: false,
            detail: Detail::FULL,
            light_height: height,
        }
    }
}

/// Texels across a light's maps for images `height` pixels tall: about one texel per pixel
/// at the hair of the default view (the maps span 2 × LIGHT_RADIUS), the nearest power of
/// two, from 256 to the style's `most` (`[shadows] resolution`). Finer maps buy nothing
/// there: the shells, the head and the strands look their shadows up per vertex, 2–5 mm
/// apart. 512 for 360 rows, 1024 for 720 and up with the default 1024.
pub fn light_resolution(most: u32, height: u32) -> u32 {
    let camera = Camera::default();
    let pixel = camera.pixel_angle(height.max(1)) * (camera.distance - NEAREST_HAIR_M);
    let texels = 2.0 * super::uniforms::LIGHT_RADIUS / pixel;
    let nearest = 1u32 << (texels.log2().round().clamp(8.0, 16.0) as u32);
    nearest.min(most)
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

/// The pipelines of every pass.
pub struct Renderer {
    pub(super) gpu: Gpu,
    pub(super) samples: vk::SampleCountFlags,
    pub(super) compute: ComputePasses,
    pub(super) raster: std::sync::Mutex<Vec<(RasterKey, Arc<RasterPasses>)>>,
    pub(super) osm_sampler: Sampler,
    pub(super) depth_sampler: Sampler,
    pub(super) blank_osm: OsmTargets,
    pub(super) blank_depth: ShadowDepth,
    /// Targets of the last few sizes drawn, most recent last (a viewer's quality rungs).
    pub(super) targets: Vec<FrameTargets>,
    pub(super) light: Option<LightShadows>,
    /// The scene epoch (see `PreparedScene::epoch`) the light maps were last drawn for.
    pub(super) lit: Option<u64>,
    pub(super) profiler: Profiler,
}

/// How many sizes of frame targets a renderer keeps.
const KEPT_TARGETS: usize = 3;

impl Renderer {
    /// Builds all pipelines (4× MSAA where the device has it).
    pub fn new(gpu: &Gpu) -> Result<Renderer> {
        Renderer::with_samples(gpu, 4)
    }

    /// Builds all pipelines for `samples` MSAA samples, or the most the device has below.
    pub fn with_samples(gpu: &Gpu, samples: u32) -> Result<Renderer> {
        let samples = gpu.msaa_samples(samples);
        Ok(Renderer {
            gpu: gpu.clone(),
            samples,
            compute: ComputePasses::new(gpu)?,
            raster: std::sync::Mutex::new(vec![(
                RasterKey::default_look(),
                Arc::new(RasterPasses::new(gpu, samples, RasterKey::default_look())?),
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
            targets: Vec::new(),
            light: None,
            lit: None,
            profiler: Profiler::new(gpu, 24)?,
        })
    }

    /// The raster pipelines `style` draws with ([`RasterKey::with`]), built on first use.
    pub(super) fn raster(&self, style: &Scene) -> Result<Arc<RasterPasses>> {
        let key = RasterKey::with(&style.shadows, &style.look);
        let mut cache = self.raster.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, r)) = cache.iter().find(|(k, _)| *k == key) {
            return Ok(r.clone());
        }
        let r = Arc::new(RasterPasses::new(&self.gpu, self.samples, key)?);
        cache.push((key, r.clone()));
        Ok(r)
    }

    pub(super) fn blank_maps(&self) -> FrameMaps {
        FrameMaps {
            osm: self.blank_osm.descriptor(self.osm_sampler.raw),
            depth: self.blank_depth.descriptor(self.depth_sampler.raw),
            osm_sampler: self.osm_sampler.raw,
            depth_sampler: self.depth_sampler.raw,
        }
    }

    /// Hands this renderer's light maps, and what they were drawn for, to `to`: renderers
    /// of the same device that take turns (a viewer's full-quality and one-sample ones)
    /// then draw them once between them. The maps do not depend on the camera's samples.
    pub fn lend_light_maps(&mut self, to: &mut Renderer) {
        if self.light.is_some() {
            to.light = self.light.take();
            to.lit = self.lit.take();
        }
    }

    /// The context.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// Validates `style`, computes its CPU model and uploads it, layer by layer.
    pub fn prepare(&self, style: &Scene) -> Result<PreparedScene> {
        PreparedScene::new(&self.gpu, style)
    }

    /// MSAA samples of the render targets.
    pub fn samples(&self) -> vk::SampleCountFlags {
        self.samples
    }

    /// Renders one frame offscreen and reads it back.
    pub fn render(&mut self, scene: &PreparedScene, settings: &RenderSettings) -> Result<Rendered> {
        scene.check_device(&self.gpu)?;
        let (w, h) = (settings.width, settings.height);
        if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE {
            return Err(Error::Input(format!(
                "image size must be 1..={MAX_SIDE} on each side, got {w}x{h}"
            )));
        }
        let gpu = self.gpu.clone();
        let mut targets = self.targets_of(w, h)?;
        let mut shadows = self.light_maps_for(scene, settings)?;
        let gpu_bytes = gpu.allocated_bytes();
        self.write_uniforms(scene, settings, &mut targets, &mut shadows);
        let raster = self.raster(&scene.style)?;
        let blank = self.blank_maps();
        let frame = shadows.inputs(&targets.frame, &blank);
        let bg = scene.style.look.background;
        let profiler = &mut self.profiler;
        let p = Pipelines {
            gpu: &gpu,
            compute: &self.compute,
            raster: &raster,
        };
        let (eye, pixel_angle) = (settings.camera.eye(), settings.camera.pixel_angle(h));
        scene
            .forms()
            .for_each(|f| f.face(eye, pixel_angle, settings.detail));
        let generate = settings.regenerate || !scene.generated.load(Ordering::Acquire);
        // The light maps depend on the hair and the lights, not the camera: drawn once per
        // scene epoch, unless every pass is asked for.
        let epoch = scene.epoch();
        let relight = shadows.any() && (settings.regenerate || generate || self.lit != Some(epoch));
        let pixel_m = pixel_at_hair(scene, settings);
        let drawn = Drawn {
            camera: (settings.detail, pixel_m),
            light_texels_m: shadows.texels_m(relight),
        };
        // What this view draws that earlier frames' generation left out (a viewer closing in
        // on braids drawn with fewer sides so far).
        let top_up = !generate && scene.forms().any(|f| f.lacks(&drawn));
        let readback = gpu::submit_once(&gpu, |cmd| {
            profiler.begin_frame(cmd);
            if generate || top_up {
                record_generation(profiler, cmd, scene, &p, (&drawn, generate));
            }
            if relight {
                record_light_maps(profiler, cmd, scene, &p, (&shadows, &blank));
            }
            targets.to_attachments(&gpu, cmd);
            // The last camera pass resolves the samples as it ends: a pass of its own would
            // load and store every sample again (lavapipe: 50 ms at 640×360).
            let last = last_camera_pass(scene);
            let view = (settings.detail, pixel_m);
            profiler.pass(cmd, "head", |_| {
                let resolve = last.is_none();
                targets.begin(&gpu, cmd, vk::AttachmentLoadOp::CLEAR, resolve, bg);
                let d = Draw {
                    gpu: &gpu,
                    cmd,
                    frame: &frame,
                };
                raster.head.record(d, &scene.head_buffers, view.0, view.1);
                unsafe { gpu.device.cmd_end_rendering(cmd) };
            });
            record_camera(profiler, cmd, scene, &p, &frame, &targets, (view, last));
            profiler.pass(cmd, "readback", |_| targets.read_back(&gpu, cmd))
        })?;
        scene.generated.store(true, Ordering::Release);
        self.lit = Some(epoch);
        self.keep(targets, shadows);
        let pixels: Vec<u8> = readback.read();
        Ok(Rendered {
            image: image::RgbaImage::from_raw(w, h, pixels[..(w * h * 4) as usize].to_vec())
                .expect("readback holds w*h texels"),
            passes: self.profiler.results()?,
            gpu_bytes,
        })
    }
}

impl Renderer {
    /// The frame's targets at `w`×`h`: kept from an earlier frame of that size, or new.
    fn targets_of(&mut self, w: u32, h: u32) -> Result<FrameTargets> {
        match self
            .targets
            .iter()
            .position(|t| (t.width, t.height) == (w, h))
        {
            Some(i) => Ok(self.targets.remove(i)),
            None => FrameTargets::new(&self.gpu, w, h, self.samples),
        }
    }

    /// The light maps for `scene` at `settings`: the last frame's, while its shadow
    /// settings, lights and scene stay the same (a new set draws anew).
    fn light_maps_for(
        &mut self,
        scene: &PreparedScene,
        settings: &RenderSettings,
    ) -> Result<LightShadows> {
        let lights = shadowed_lights(scene.style.lit());
        let light_settings = Shadows {
            resolution: light_resolution(scene.style.shadows.resolution, settings.light_height),
            ..scene.style.shadows
        };
        match self.light.take() {
            Some(l) if l.settings == light_settings && l.lights == lights && l.serve(scene) => {
                Ok(l)
            }
            _ => {
                self.lit = None;
                LightShadows::new(&self.gpu, light_settings, lights, scene)
            }
        }
    }

    /// Writes the frame's uniforms, and each light pass's.
    fn write_uniforms(
        &self,
        scene: &PreparedScene,
        settings: &RenderSettings,
        targets: &mut FrameTargets,
        shadows: &mut LightShadows,
    ) {
        let (w, h, samples) = (settings.width, settings.height, self.samples.as_raw());
        let uniforms = FrameUniforms::new(scene.style.lit(), &settings.camera, w, h, samples);
        targets.frame.buffer.write(std::slice::from_ref(&uniforms));
        shadows.write(&scene.style, &uniforms);
    }

    /// Keeps a frame's targets (the last few sizes) and light maps for the next frame.
    fn keep(&mut self, targets: FrameTargets, shadows: LightShadows) {
        self.targets.push(targets);
        if self.targets.len() > KEPT_TARGETS {
            self.targets.remove(0);
        }
        self.light = Some(shadows);
    }
}

/// The light maps' profiler scope in shadow mode `mode`.
fn light_pass(mode: ShadowMode) -> &'static str {
    match mode {
        ShadowMode::ShadowMap => "shadow map",
        ShadowMode::DeepOpacity => "deep opacity maps",
        _ => "opacity shadow maps",
    }
}

/// How far in front of the camera's target the hair nearest the eye can be, m at head
/// scale 1: the cranium's radius and a few centimetres of hair.
const NEAREST_HAIR_M: f32 = 0.15;

/// About how wide a pixel of `settings`' view is at the hair nearest the eye, m (at least
/// a tenth of a metre away).
fn pixel_at_hair(scene: &PreparedScene, settings: &RenderSettings) -> f32 {
    let c = &settings.camera;
    let nearest = (c.distance - NEAREST_HAIR_M * scene.style.head.scale).max(0.1);
    c.pixel_angle(settings.height) * nearest
}

/// One timed pass per generation pass, over all the layers that have it, for a frame that
/// draws `drawn`: from scratch (`fresh`), or only where a layer lacks what it draws.
fn record_generation(
    profiler: &mut Profiler,
    cmd: vk::CommandBuffer,
    scene: &PreparedScene,
    p: &Pipelines,
    (drawn, fresh): (&Drawn, bool),
) {
    for &name in forms::generation_scopes() {
        let of_pass = |f: &&dyn Form| f.generation() == Some(name) && (fresh || f.lacks(drawn));
        if scene.forms().any(|f| of_pass(&f)) {
            profiler.pass(cmd, name, |cmd| {
                scene
                    .forms()
                    .filter(of_pass)
                    .for_each(|f| f.generate_for(p.gpu, p.compute, cmd, drawn, fresh))
            });
        }
    }
}

/// The light maps' pass: every form into each shadowed light's maps, left ready for the
/// camera's passes to sample.
fn record_light_maps(
    profiler: &mut Profiler,
    cmd: vk::CommandBuffer,
    scene: &PreparedScene,
    p: &Pipelines,
    (shadows, blank): (&LightShadows, &FrameMaps),
) {
    profiler.pass(cmd, light_pass(scene.style.shadows.mode), |cmd| {
        shadows.record(p.gpu, cmd, p, scene, blank);
        if let Some(t) = &shadows.slices {
            t.to_sampled(p.gpu, cmd);
        }
    });
}

/// The last camera pass after the head's that draws anything in `scene` (it resolves the
/// frame's samples); `None` when only the head is drawn.
fn last_camera_pass(scene: &PreparedScene) -> Option<&'static str> {
    forms::camera_scopes()
        .iter()
        .rev()
        .find(|&&name| scene.forms().any(|f| f.camera() == name))
        .copied()
}

/// One timed pass per camera pass, over all the layers drawn in it, onto what the head's
/// pass drew; pass `last` resolves the samples.
fn record_camera(
    profiler: &mut Profiler,
    cmd: vk::CommandBuffer,
    scene: &PreparedScene,
    p: &Pipelines,
    inputs: &FrameInputs,
    targets: &FrameTargets,
    ((detail, pixel_m), last): ((Detail, f32), Option<&str>),
) {
    let bg = scene.style.look.background;
    for &name in forms::camera_scopes() {
        let of_pass = |f: &&dyn Form| f.camera() == name;
        if !scene.forms().any(|f| of_pass(&f)) {
            continue;
        }
        profiler.pass(cmd, name, |_| {
            let resolve = last == Some(name);
            targets.begin(p.gpu, cmd, vk::AttachmentLoadOp::LOAD, resolve, bg);
            let pass = Pass {
                p,
                cmd,
                inputs,
                detail,
                pixel_m,
                splatted: false,
                illumination: scene.style.look.mode,
            };
            for f in scene.forms().filter(of_pass) {
                f.draw(&pass);
            }
            unsafe { p.gpu.device.cmd_end_rendering(cmd) };
        });
    }
}

#[cfg(test)]
mod tests {
    use super::light_resolution;

    #[test]
    fn light_maps_match_the_image_they_shade() {
        // About a texel per pixel at the hair of the default view, in powers of two.
        assert_eq!(light_resolution(1024, 360), 512);
        assert_eq!(light_resolution(1024, 720), 1024);
        assert_eq!(light_resolution(1024, 1080), 1024);
        assert_eq!(light_resolution(4096, 1080), 2048);
        // Never under 256, never over the style's.
        assert_eq!(light_resolution(1024, 48), 256);
        assert_eq!(light_resolution(128, 720), 128);
    }
}
