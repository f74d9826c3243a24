//! The frame's uniforms, as the shaders read them, and each light's view of the hair.

use super::camera::Camera;
use crate::render::scene::look::Look;
use crate::render::scene::shadows::Shadows;
use crate::shared::{self, MAX_LIGHTS};
use glam::{Mat4, Vec4};

/// Per-frame uniforms; mirrors `glsl/common/frame.glsl` (std140).
#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FrameUniforms {
    pub(super) view_proj: Mat4,
    pub(super) eye: Vec4,
    pub(super) light_dir: [Vec4; MAX_LIGHTS as usize],
    pub(super) light_color: [Vec4; MAX_LIGHTS as usize],
    pub(super) ambient: Vec4,
    pub(super) hair_color: Vec4,
    pub(super) spec_color: Vec4,
    pub(super) material0: Vec4,
    pub(super) material1: Vec4,
    pub(super) skin_color: Vec4,
    pub(super) viewport: Vec4,
    pub(super) options: Vec4,
    pub(super) light_view_proj: [Mat4; MAX_LIGHTS as usize],
    pub(super) osm: Vec4,
    pub(super) shadow: Vec4,
}

impl FrameUniforms {
    /// Its size in RGBA32F texels: the shaders fetch it as a `samplerBuffer`
    /// (`glsl/common/frame.glsl`), each field at the texel `shared.glsl` gives it.
    pub const TEXELS: u64 = shared::FRAME_TEXELS as u64;
}

// Each field at the texel where the shaders fetch it.
macro_rules! at_texel {
    ($($field:ident: $texel:ident),* $(,)?) => {
        $(const _: () = assert!(
            std::mem::offset_of!(FrameUniforms, $field) == 16 * shared::$texel as usize
        );)*
    };
}
at_texel!(
    view_proj: FRAME_VIEW_PROJ,
    eye: FRAME_EYE,
    light_dir: FRAME_LIGHT_DIR,
    light_color: FRAME_LIGHT_COLOR,
    ambient: FRAME_AMBIENT,
    hair_color: FRAME_HAIR_COLOR,
    spec_color: FRAME_SPEC_COLOR,
    material0: FRAME_MATERIAL0,
    material1: FRAME_MATERIAL1,
    skin_color: FRAME_SKIN_COLOR,
    viewport: FRAME_VIEWPORT,
    options: FRAME_OPTIONS,
    light_view_proj: FRAME_LIGHT_VIEW_PROJ,
    osm: FRAME_OSM,
    shadow: FRAME_SHADOW,
);
const _: () = assert!(std::mem::size_of::<FrameUniforms>() == 16 * shared::FRAME_TEXELS as usize);

const _: () = assert!(
    std::mem::size_of::<FrameUniforms>()
        == 64 * (1 + MAX_LIGHTS as usize) + 16 * (1 + 2 * MAX_LIGHTS as usize + 10)
);

/// What a scene's frames are lit with: its look, its shadows and its head's size (the
/// lights' maps span a sphere about the head). `Scene::lit` gives it.
#[derive(Clone, Copy)]
pub struct Lit<'a> {
    /// Colours, materials and lights.
    pub look: &'a Look,
    /// Hair shadows.
    pub shadows: &'a Shadows,
    /// The head's scale.
    pub scale: f32,
}

impl FrameUniforms {
    /// Uniforms for a scene lit by `lit`, seen through `camera` at `width`×`height` with
    /// `samples` MSAA.
    pub fn new(
        style: Lit,
        camera: &Camera,
        width: u32,
        height: u32,
        samples: u32,
    ) -> FrameUniforms {
        let look = style.look;
        let mut light_dir = [Vec4::ZERO; MAX_LIGHTS as usize];
        let mut light_color = [Vec4::ZERO; MAX_LIGHTS as usize];
        for (i, l) in look.lights.iter().take(MAX_LIGHTS as usize).enumerate() {
            light_dir[i] = l.direction.extend(if l.point { 1.0 } else { 0.0 });
            light_color[i] = l.color.extend(0.0);
        }
        let m = &look.illumination;
        let s = style.shadows;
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
            hair_color: look.hair_color.extend(m.multiple as f32),
            spec_color: look.spec_color.extend(look.scalp_tint),
            material0: Vec4::new(m.ka as f32, m.kd as f32, m.ks as f32, m.n as f32),
            material1: Vec4::new(m.k as f32, m.rho_reflect as f32, m.rho_transmit as f32, 0.0),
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
                0.0,
            ),
        }
    }

    /// The uniforms of light `light`'s opacity accumulation pass `pass`: seen from that
    /// light, for its slices starting at `pass` × 16, with ribbons one map texel wide. The
    /// depth-map pipelines take the same uniforms (they are specialized by SPEC_LIGHT_PASS).
    pub fn for_light(
        &self,
        style: Lit,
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
            ..*self
        }
    }
}

/// Depth bias of the classic shadow map, m: a few texels of 0.3 mm, so that a strand does
/// not shadow itself.
const SHADOW_BIAS_M: f32 = 0.002;

/// Radius (m) of the sphere around the head that the lights' maps cover.
pub const LIGHT_RADIUS: f32 = 0.32;

/// What a light's map `resolution` texels wide resolves, m: two texels (the maps span
/// the sphere of LIGHT_RADIUS around the head), as they are looked up filtered and their
/// slices are centimetres deep.
pub fn light_cell_m(resolution: u32) -> f32 {
    LIGHT_CELLS_M / resolution.max(1) as f32
}

/// Texels in a light's map whose cells ([`light_cell_m`]) are `cell_m` wide.
pub fn light_map_texels(cell_m: f32) -> f32 {
    (LIGHT_CELLS_M / cell_m).powi(2)
}

/// A light map's cell width times its resolution, m: two texels a cell, over the sphere's
/// diameter.
const LIGHT_CELLS_M: f32 = 2.0 * 2.0 * LIGHT_RADIUS;

/// Light `i`'s orthographic view of the hair: depth 0..1 spans the sphere of LIGHT_RADIUS
/// around the head, so the K slices lie between the hair's near and far bounds. Returns
/// the matrix, an eye point on the light side, and its distance.
pub fn light_space(style: Lit, i: usize) -> (Mat4, glam::Vec3, f32) {
    let centre = glam::Vec3::new(0.0, -0.07, -0.01) * style.scale;
    let to_light = style.look.lights.get(i).map_or(glam::Vec3::Y, |l| {
        if l.point {
            (l.direction - centre).normalize_or(glam::Vec3::Y)
        } else {
            l.direction.normalize_or(glam::Vec3::Y)
        }
    });
    let r = LIGHT_RADIUS * style.scale;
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

/// How many of a scene's lights cast hair shadows: the first `shadows.lights` of them.
pub fn shadowed_lights(style: Lit) -> u32 {
    shadowed_of(style.shadows, style.look.lights.len())
}

/// How many of `lights` lights cast hair shadows under `shadows`.
pub fn shadowed_of(shadows: &Shadows, lights: usize) -> u32 {
    shadows.lights.min(lights as u32).clamp(1, MAX_LIGHTS)
}
