//! The lights' shadow maps: which lights have them, their targets and uniform buffers, and
//! the recording of every form of hair into them.

use super::detail::Detail;
use super::forms::pipelines::Pipelines;
use super::forms::{self, Pass};
use super::light_splat::{Splat, SplatTarget};
use super::osm_pass::{LightTarget, OsmTargets, ShadowDepth};
use super::prepared::PreparedScene;
use super::targets::FrameInputs;
use super::uniforms::{light_cell_m, FrameUniforms};
use crate::error::Result;
use crate::gpu::{Gpu, TexelBuffer};
use crate::render::scene::{Scene, ShadowMode, Shadows};
use ash::vk;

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
    /// The braid splat's slices, where the scene's braids go into the maps by it (shadow
    /// mode `osm`, one light pass at a time).
    pub splat: Option<SplatTarget>,
    pub(super) frames: Vec<TexelBuffer>,
}

impl LightShadows {
    /// Allocates the maps of shadow settings `s` for `lights` lights and the light
    /// passes' uniform buffers, with the splat's slices where `scene` needs them.
    pub fn new(gpu: &Gpu, s: Shadows, lights: u32, scene: &PreparedScene) -> Result<LightShadows> {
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
        let splat = match Self::splats(s, scene) {
            true => SplatTarget::new(gpu, s.resolution)?,
            false => None,
        };
        let mut shadows = LightShadows {
            settings: s,
            lights,
            depth,
            slices,
            splat,
            frames: Vec::new(),
        };
        shadows.frames = (0..shadows.light_passes().len())
            .map(|_| {
                TexelBuffer::host(
                    gpu,
                    "light uniforms",
                    FrameUniforms::TEXELS,
                    vk::BufferUsageFlags::STORAGE_BUFFER,
                )
            })
            .collect::<Result<_>>()?;
        Ok(shadows)
    }

    /// Whether maps of settings `s` splat some of `scene`'s hair ([`Form::splats_light`]):
    /// in shadow mode `osm`, one accumulation pass at a time.
    fn splats(s: Shadows, scene: &PreparedScene) -> bool {
        let texel = light_cell_m(s.resolution);
        s.mode == ShadowMode::Osm && !s.layered && scene.forms().any(|f| f.splats_light(texel))
    }

    /// Whether these maps serve `scene` as well as new ones would: they have the splat's
    /// slices where it needs them.
    pub fn serve(&self, scene: &PreparedScene) -> bool {
        self.splat.is_some() || !Self::splats(self.settings, scene)
    }

    /// Opacity accumulation passes of each light: layered rendering fills a light's
    /// layers in one.
    pub(super) fn passes_per_light(&self, t: &OsmTargets) -> u32 {
        if self.settings.layered {
            1
        } else {
            t.passes() / t.lights
        }
    }

    /// The light passes in recording order: every light's depth map (if any) first, then
    /// each light's opacity accumulation passes, as ((light, pass), resolution, target).
    pub(super) fn light_passes(&self) -> Vec<((u32, u32), u32, LightTarget)> {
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
    pub(super) fn write(&mut self, style: &Scene, uniforms: &FrameUniforms) {
        let lit = style.lit();
        for ((pass, resolution, _), b) in self.light_passes().into_iter().zip(&mut self.frames) {
            b.buffer.write(std::slice::from_ref(
                &uniforms.for_light(lit, pass, resolution),
            ));
        }
    }

    /// What each of the maps resolves, m ([`light_cell_m`]), as the hair's light passes
    /// pick their levels of detail by it, where a frame draws them (`drawn`); none else.
    pub(super) fn texels_m(&self, drawn: bool) -> Vec<f32> {
        if !drawn {
            return Vec::new();
        }
        let mut t: Vec<f32> = self
            .light_passes()
            .iter()
            .map(|p| light_cell_m(p.1))
            .collect();
        t.dedup();
        t
    }

    /// Whether the mode draws anything.
    pub fn any(&self) -> bool {
        self.depth.is_some() || self.slices.is_some()
    }

    /// Records the depth map, then the opacity slices; leaves the slices as colour
    /// attachments (see `OsmTargets::to_sampled`) and the depth map ready for sampling.
    pub(super) fn record(
        &self,
        gpu: &Gpu,
        cmd: vk::CommandBuffer,
        passes: &Pipelines,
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
            let depth_frames: Vec<&TexelBuffer> =
                frames.by_ref().take(d.lights() as usize).collect();
            d.record(gpu, cmd, |light| {
                let inputs = blank_inputs(depth_frames[light as usize]);
                let target = (LightTarget::Depth, d.resolution);
                record_hair(cmd, passes, scene, &inputs, target, false)
            });
        }
        if let Some(t) = &self.slices {
            t.to_attachment(gpu, cmd);
            let layered = self.settings.layered;
            let per_light = self.passes_per_light(t);
            let texel = light_cell_m(t.resolution);
            // The same forms splat into every accumulation pass: their maps share a size.
            let splatting: Vec<_> = match &self.splat {
                Some(_) => scene.forms().filter(|f| f.splats_light(texel)).collect(),
                None => Vec::new(),
            };
            let splat = self.splat.as_ref().filter(|_| !splatting.is_empty());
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
                    let light = pass as u32 / per_light;
                    record_layers(cmd, passes, scene, (&inputs, texel), t, light);
                    continue;
                }
                if let Some(target) = splat {
                    let s = Splat {
                        gpu,
                        cmd,
                        frame,
                        target,
                        texel_m: texel,
                    };
                    passes.compute.light_splat.clear(gpu, cmd, target);
                    for f in &splatting {
                        f.splat_light(&s, passes.compute);
                    }
                }
                t.record_pass(gpu, cmd, pass as u32, || {
                    let target = (LightTarget::Slices, t.resolution);
                    record_hair(cmd, passes, scene, &inputs, target, splat.is_some());
                    if let Some(target) = splat {
                        passes.compute.light_splat.resolve(gpu, cmd, target);
                    }
                });
            }
        }
    }

    /// The maps as the main passes bind them.
    pub(super) fn inputs<'a>(&self, frame: &'a TexelBuffer, blank: &FrameMaps) -> FrameInputs<'a> {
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
pub(super) struct FrameMaps {
    pub(super) osm: vk::DescriptorImageInfo,
    pub(super) depth: vk::DescriptorImageInfo,
    pub(super) osm_sampler: vk::Sampler,
    pub(super) depth_sampler: vk::Sampler,
}

/// Every form drawn at once into all of light `light`'s opacity layers (layered
/// accumulation), with `inputs` and maps of cells `texel` metres wide.
fn record_layers(
    cmd: vk::CommandBuffer,
    passes: &Pipelines,
    scene: &PreparedScene,
    (inputs, texel): (&FrameInputs, f32),
    slices: &OsmTargets,
    light: u32,
) {
    let layers = slices.layers_per_light();
    slices.record_layered(passes.gpu, cmd, light, || {
        let pass = Pass {
            p: passes,
            cmd,
            inputs,
            detail: Detail::FULL,
            pixel_m: texel,
            splatted: false,
            illumination: scene.style.look.mode,
        };
        for f in scene.forms() {
            f.draw_light_layers(&pass, layers);
        }
    });
}

/// Every form of hair in `scene` drawn into one of the light's maps (`target`, of
/// `resolution`²), in the camera's order of forms; those that splat left out where they
/// have been (`splatted`).
pub(super) fn record_hair(
    cmd: vk::CommandBuffer,
    passes: &Pipelines,
    scene: &PreparedScene,
    inputs: &FrameInputs,
    (target, resolution): (LightTarget, u32),
    splatted: bool,
) {
    let pass = Pass {
        p: passes,
        cmd,
        inputs,
        detail: Detail::FULL,
        pixel_m: light_cell_m(resolution),
        splatted,
        illumination: scene.style.look.mode,
    };
    for &name in forms::camera_scopes() {
        for f in scene.forms().filter(|f| f.camera() == name) {
            f.draw_light(&pass, target);
        }
    }
}
