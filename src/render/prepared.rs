//! A style made ready for the GPU: the head and one [`Form`] per hair layer, built by
//! [`PreparedScene::new`] (or [`Renderer::prepare`](super::Renderer::prepare)).

use super::forms::StraightModel;
use super::forms::{self, BraidLayer, CoilLayer, Form, Layer, ShellLayer, StraightLayer};
use super::head_model::HeadModel;
use super::head_pass::{HeadBuffers, CAP_HIDES_MASK};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::render::scene::{HairLayer, Scene, ShadowMode};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

/// A style made ready for the GPU.
pub struct PreparedScene {
    /// The device its buffers live on: a renderer of another refuses it.
    gpu: Gpu,
    /// The style.
    pub style: Scene,
    /// Its head model.
    pub head: Arc<HeadModel>,
    pub(super) head_buffers: HeadBuffers,
    layers: Vec<Box<dyn Form>>,
    /// The style layer each of `layers` was made from (a layer may make none).
    layer_of: Vec<usize>,
    /// Whether a render has run the generation passes into the buffers above.
    pub(super) generated: AtomicBool,
    /// Names what this scene's generation passes and light maps hold: unique to this
    /// scene, and new at each [`PreparedScene::regenerate`]. A renderer whose light maps
    /// were drawn for the same epoch need not draw them again.
    epoch: AtomicU64,
}

/// The next scene epoch, process-wide, so that no two scenes share one.
static EPOCHS: AtomicU64 = AtomicU64::new(1);

fn next_epoch() -> u64 {
    EPOCHS.fetch_add(1, Ordering::Relaxed)
}

impl PreparedScene {
    /// Validates `style`, computes its CPU model and uploads it, layer by layer.
    pub fn new(gpu: &Gpu, style: &Scene) -> Result<PreparedScene> {
        style.validate()?;
        let head = style.head_model()?;
        let bald = style.layers.is_empty();
        let (mut layers, mut layer_of) = (Vec::new(), Vec::new());
        // Head vertices under an opaque cap.
        let mut hidden = vec![false; head.mesh.positions.len()];
        for (i, layer) in style.layers.iter().enumerate() {
            let scalp = if layer.region.is_all() {
                std::borrow::Cow::Borrowed(&head.scalp)
            } else {
                std::borrow::Cow::Owned(head.scalp.restricted(|uv| layer.region.weight(uv)))
            };
            let made = layer.hair.as_form().prepare(&Layer {
                gpu,
                head: &head,
                scalp: &scalp,
                region: &layer.region,
                seed: style.seed,
            })?;
            if made.as_ref().is_some_and(|f| f.caps_scalp()) {
                for (h, &p) in hidden.iter_mut().zip(&head.mesh.positions) {
                    *h |= scalp.mask_at(p) >= CAP_HIDES_MASK;
                }
            }
            layer_of.extend(made.iter().map(|_| i));
            layers.extend(made);
        }
        let contact = layers.iter().any(|l| l.lies_on_head());
        let mask = scalp_mask(style, &head);
        let head_buffers = HeadBuffers::new(gpu, &head, &mask, &hidden, !bald, contact)?;
        let mut style = style.clone();
        // The light maps hold hair only: with none, there is nothing to draw into them or
        // to look up in them.
        if bald {
            style.shadows.mode = ShadowMode::None;
        }
        Ok(PreparedScene {
            gpu: gpu.clone(),
            style,
            head,
            head_buffers,
            layers,
            layer_of,
            generated: AtomicBool::new(false),
            epoch: AtomicU64::new(next_epoch()),
        })
    }

    /// `Ok` where `gpu` is the device this scene was prepared on; an error naming both
    /// devices where it is another (its buffers would be used on a device that does not
    /// own them).
    pub fn check_device(&self, gpu: &Gpu) -> Result<()> {
        if std::sync::Arc::ptr_eq(&self.gpu, gpu) {
            return Ok(());
        }
        Err(crate::error::Error::Input(format!(
            "scene '{}' was prepared on {} (context {:p}) and cannot be drawn by a renderer of another context ({}, {:p}); prepare it with this renderer",
            self.style.name,
            self.gpu.info.name,
            std::sync::Arc::as_ptr(&self.gpu),
            gpu.info.name,
            std::sync::Arc::as_ptr(gpu),
        )))
    }

    /// Makes the next render run the generation passes, and draw the light maps, again
    /// (their shaders changed).
    pub fn regenerate(&self) {
        self.epoch.store(next_epoch(), Ordering::Release);
        self.generated.store(false, Ordering::Release);
    }

    /// What its generated buffers hold now (see the field).
    pub(super) fn epoch(&self) -> u64 {
        self.epoch.load(Ordering::Acquire)
    }

    /// Every layer's hair, in the style's order.
    pub fn forms(&self) -> impl Iterator<Item = &dyn Form> {
        self.layers.iter().map(|l| &**l)
    }

    /// Every layer's hair with the index of the style layer it was made from (into
    /// `style.layers`).
    pub fn indexed_forms(&self) -> impl Iterator<Item = (usize, &dyn Form)> {
        self.layer_of.iter().copied().zip(self.forms())
    }

    /// The layers of one form.
    pub fn layers_of<T: 'static>(&self) -> impl Iterator<Item = &T> {
        self.forms()
            .filter_map(|f| (f as &dyn std::any::Any).downcast_ref::<T>())
    }

    /// The layers of one form, each with the index of the style layer it was made from
    /// (into `style.layers`).
    pub fn indexed_layers_of<T: 'static>(&self) -> impl Iterator<Item = (usize, &T)> {
        self.layer_of
            .iter()
            .zip(&self.layers)
            .filter_map(|(&i, f)| {
                (&**f as &dyn std::any::Any)
                    .downcast_ref::<T>()
                    .map(|t| (i, t))
            })
    }

    /// The control hairs of the first straight layer, if there is one.
    pub fn straight(&self) -> Option<&StraightModel> {
        self.layers_of::<StraightLayer>().next().map(|l| &l.model)
    }

    /// Number of explicit coiled strands, when curly hair is drawn as strands.
    pub fn coiled_strands(&self) -> Option<u32> {
        self.layers_of::<CoilLayer>()
            .map(|c| c.coils.count)
            .reduce(|a, b| a + b)
    }

    /// Triangles of the braid and twist wisps, if any.
    pub fn braid_triangles(&self) -> Option<u64> {
        self.layers_of::<BraidLayer>()
            .map(|b| b.buffers.triangles)
            .reduce(|a, b| a + b)
    }

    /// Number of shells of the first curly layer drawn as shells.
    pub fn shell_count(&self) -> Option<u32> {
        self.layers_of::<ShellLayer>()
            .next()
            .map(|s| s.textures.params.shells)
    }

    /// Bytes each generation pass writes per frame, by pass name: what the copy floor is
    /// for.
    pub fn bytes_written(&self) -> Vec<(&'static str, u64)> {
        let mut out: Vec<(&'static str, u64)> = Vec::new();
        for f in self.forms() {
            let Some(name) = f.generation() else { continue };
            match out.iter_mut().find(|o| o.0 == name) {
                Some(o) => o.1 += f.bytes_written(),
                None => out.push((name, f.bytes_written())),
            }
        }
        // In the order the frame runs the passes.
        let order = forms::generation_scopes();
        out.sort_by_key(|(name, _)| order.iter().position(|g| g == name));
        out
    }
}

/// The hair mask of every head vertex: the hairline, limited to the union of the layers'
/// regions (and to what each layer's hair covers of them), so the scalp takes the hair
/// colour only where some layer grows.
pub(super) fn scalp_mask(style: &Scene, head: &HeadModel) -> Vec<f32> {
    let whole = |l: &HairLayer| {
        l.region.is_all()
            && l.hair
                .as_form()
                .scalp_cover(&head.scalp, glam::Vec2::ZERO)
                .is_none()
    };
    if style.layers.is_empty() || style.layers.iter().any(whole) {
        return head.mask.clone();
    }
    let centre = head.head.scalp_center();
    let cover = |l: &HairLayer, uv| {
        let hair = l.hair.as_form().scalp_cover(&head.scalp, uv).unwrap_or(1.0);
        l.region.weight(uv) * hair
    };
    head.mesh
        .positions
        .iter()
        .zip(&head.mask)
        .map(|(&p, &m)| {
            let inside = crate::model::scalp::coordinates(p - centre).map_or(0.0, |uv| {
                style
                    .layers
                    .iter()
                    .map(|l| cover(l, uv))
                    .fold(0.0, f32::max)
            });
            m * inside
        })
        .collect()
}
