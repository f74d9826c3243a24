//! Reading the generation passes' results back (tests, export, `afrohair textures`).

use super::forms::pipelines::Pipelines;
use super::forms::{BraidLayer, CoilLayer, Form, ShellLayer, StraightLayer};
use super::frame::Renderer;
use super::light_shadows::LightShadows;
use super::prepared::PreparedScene;
use super::strand_pass::Strands;
use super::uniforms::shadowed_lights;
use super::uniforms::FrameUniforms;
use crate::error::Result;
use crate::gpu::{self, Access, Buffer, Image};
use crate::render::forms::braids::extrude::{BraidBuffers, ALL_SETS};
use crate::render::scene::ShadowMode;
use crate::shared::STRAND_POINTS;
use ash::vk;
use glam::Vec4;

/// IEEE half to f32 (for reading opacity maps back).
pub(super) fn half_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = ((h >> 10) & 0x1f) as i32;
    let frac = (h & 0x3ff) as f32;
    sign * match exp {
        0 => frac * 2f32.powi(-24),
        31 => f32::INFINITY,
        _ => (1.0 + frac / 1024.0) * 2f32.powi(exp - 15),
    }
}

/// Braid vertices as read back (position + arc length, normal + ring, tangent + wisp) and
/// triangle indices.
pub type BraidMesh = (Vec<[f32; 12]>, Vec<u32>);

impl Renderer {
    /// Runs only the expansion pass and reads every straight layer's strands back, layer
    /// after layer, [`STRAND_POINTS`] points each (for tests and export).
    pub fn expand_and_read(&self, scene: &PreparedScene) -> Result<Vec<Vec4>> {
        scene.check_device(&self.gpu)?;
        self.generate_and_read::<StraightLayer>(scene)
    }

    /// Runs the coil expansion of every curly layer drawn as strands and reads the coiled
    /// strands back, [`STRAND_POINTS`] points each.
    pub fn coils_and_read(&self, scene: &PreparedScene) -> Result<Vec<Vec4>> {
        scene.check_device(&self.gpu)?;
        self.generate_and_read::<CoilLayer>(scene)
    }

    /// Runs the generation pass of every layer of form `T` and reads its strands back,
    /// layer after layer.
    fn generate_and_read<T: Form>(&self, scene: &PreparedScene) -> Result<Vec<Vec4>> {
        let mut out = Vec::new();
        for layer in scene.layers_of::<T>() {
            if let Some(strands) = layer.strands() {
                let first = |cmd| layer.generate(&self.gpu, &self.compute, cmd);
                out.extend(self.read_strands(strands, first)?);
            }
        }
        Ok(out)
    }

    /// Every layer drawn as strands (straight, coiled, imported), its strands read back
    /// after its generation pass, [`STRAND_POINTS`] points each, with the index of its
    /// style layer and their width (m).
    pub fn strands_of_layers(&self, scene: &PreparedScene) -> Result<Vec<(usize, Vec<Vec4>, f32)>> {
        scene.check_device(&self.gpu)?;
        let mut out = Vec::new();
        for (i, layer) in scene.indexed_forms() {
            let Some(strands) = layer.strands() else {
                continue;
            };
            let points =
                self.read_strands(strands, |cmd| layer.generate(&self.gpu, &self.compute, cmd))?;
            out.push((i, points, strands.width));
        }
        Ok(out)
    }

    /// The stray hairs of every layer that has them (a curly layer's frizz, locs' fuzz),
    /// [`STRAND_POINTS`] points each, with the index of the style layer and their width
    /// (m). They are made on the CPU, so nothing runs first.
    pub fn strays_of_layers(&self, scene: &PreparedScene) -> Result<Vec<(usize, Vec<Vec4>, f32)>> {
        scene.check_device(&self.gpu)?;
        let mut out = Vec::new();
        for (i, layer) in scene.indexed_forms() {
            if let Some(strays) = layer.strays() {
                out.push((i, self.read_strands(strays, |_| {})?, strays.width));
            }
        }
        Ok(out)
    }

    /// `strands`' points read back after `first` is recorded.
    fn read_strands(
        &self,
        strands: Strands,
        first: impl FnOnce(vk::CommandBuffer),
    ) -> Result<Vec<Vec4>> {
        let host = gpu::submit_once(&self.gpu, |cmd| {
            first(cmd);
            gpu::copy_buffer_to_host(&self.gpu, cmd, strands.buffer)
        })?;
        let raw: Vec<[f32; 4]> = host.read();
        let points = strands.count as usize * STRAND_POINTS as usize;
        Ok(raw.into_iter().take(points).map(Vec4::from).collect())
    }

    /// Runs the shell generation pass and reads mip 0 of every shell back: (opacity,
    /// tangent) images per shell, or `None` for a style without curly hair.
    pub fn shell_maps(
        &self,
        scene: &PreparedScene,
    ) -> Result<Option<Vec<(image::RgbaImage, image::RgbaImage)>>> {
        scene.check_device(&self.gpu)?;
        let Some(ShellLayer { textures, .. }) = scene.layers_of::<ShellLayer>().next() else {
            return Ok(None);
        };
        let gpu = &self.gpu;
        let (o, t) = gpu::submit_once(gpu, |cmd| {
            self.compute
                .forms
                .curly
                .shell_gen
                .record(gpu, cmd, textures);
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
        scene.check_device(&self.gpu)?;
        self.opacity_slices_by(scene, true)
    }

    /// [`opacity_slices`](Self::opacity_slices), with the braid splat where it applies
    /// (`splat`) or every form rasterized, to hold the two together.
    pub fn opacity_slices_by(&self, scene: &PreparedScene, splat: bool) -> Result<Vec<Vec<f32>>> {
        scene.check_device(&self.gpu)?;
        let mut style = scene.style.clone();
        if style.shadows.slices_used() == 0 {
            style.shadows.mode = ShadowMode::Osm;
        }
        let s = style.shadows;
        let uniforms = FrameUniforms::new(style.lit(), &style.camera, 1, 1, 1);
        let gpu = &self.gpu;
        let mut shadows = LightShadows::new(gpu, s, shadowed_lights(style.lit()), scene)?;
        if !splat {
            shadows.splat = None;
        }
        shadows.write(&style, &uniforms);
        let t = shadows.slices.as_ref().expect("a mode with slices");
        let raster = self.raster(&style)?;
        let blank = self.blank_maps();
        let host = gpu::submit_once(gpu, |cmd| {
            let p = Pipelines {
                gpu,
                compute: &self.compute,
                raster: &raster,
            };
            for f in scene.forms() {
                f.generate(gpu, &self.compute, cmd);
            }
            shadows.record(gpu, cmd, &p, scene, &blank);
            gpu::image_barrier(
                gpu,
                cmd,
                &t.image,
                gpu::COLOR_TARGET,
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
        scene.check_device(&self.gpu)?;
        let mut mesh: Option<BraidMesh> = None;
        for (_, (verts, idx)) in self.braid_meshes(scene)? {
            let m = mesh.get_or_insert_with(Default::default);
            let base = m.0.len() as u32;
            m.0.extend(verts);
            m.1.extend(idx.into_iter().map(|k| k + base));
        }
        Ok(mesh)
    }

    /// The first braided layer's wisps with `ring` vertices a ring (`BRAID_RING_SMALL` or
    /// `BRAID_RING_TINY`: what the camera and the light maps draw where they are small),
    /// extruded and read back, or `None` without braids or such rings.
    pub fn small_braid_mesh(&self, scene: &PreparedScene, ring: u32) -> Result<Option<BraidMesh>> {
        scene.check_device(&self.gpu)?;
        let Some((_, layer)) = scene.indexed_layers_of::<BraidLayer>().next() else {
            return Ok(None);
        };
        match layer.buffers.with_ring(ring) {
            Some(mesh) => self.extruded(&layer.buffers, mesh).map(Some),
            None => Ok(None),
        }
    }

    /// Every braided layer's wisps, extruded and read back, with the index of its style
    /// layer.
    pub fn braid_meshes(&self, scene: &PreparedScene) -> Result<Vec<(usize, BraidMesh)>> {
        scene.check_device(&self.gpu)?;
        scene
            .indexed_layers_of::<BraidLayer>()
            .map(|(layer, l)| Ok((layer, self.extruded(&l.buffers, &l.buffers)?)))
            .collect()
    }

    /// Runs the extrusion of `braids` and reads back `mesh`, one of the meshes it writes.
    fn extruded(&self, braids: &BraidBuffers, mesh: &BraidBuffers) -> Result<BraidMesh> {
        let gpu = &self.gpu;
        let (v, i) = gpu::submit_once(gpu, |cmd| {
            self.compute
                .forms
                .braids
                .extrude
                .record(gpu, cmd, braids, ALL_SETS);
            Ok((
                gpu::copy_buffer_to_host(gpu, cmd, &mesh.vertices)?,
                gpu::copy_buffer_to_host(gpu, cmd, &mesh.indices)?,
            ))
        })?;
        Ok((v.read(), i.read()))
    }
}
