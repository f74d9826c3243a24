//! A style made ready for the GPU: its layers' buffers, built by [`PreparedScene::new`]
//! (or [`Renderer::prepare`](super::Renderer::prepare)).

use super::braid_extrude::BraidBuffers;
use super::braid_pass::CapLayout;
use super::coil_expand::CoilStrands;
use super::head_pass::HeadBuffers;
use super::scene::{self, HeadModel, StraightModel};
use super::shell_gen::ShellTextures;
use super::shell_pass::ShellBuffers;
use super::shell_pass::ShellMeshBuffers;
use super::strand_expand::StrandBuffers;
use crate::error::Result;
use crate::gpu::{Buffer, Gpu};
use crate::shared::STRAND_POINTS;
use crate::style::{Hair, Style};
use ash::vk;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// One layer made ready for the GPU.
pub(super) enum LayerGpu {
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
pub(super) type Cap = (ShellMeshBuffers, CapLayout);

/// A style made ready for the GPU.
pub struct PreparedScene {
    /// The style.
    pub style: Style,
    /// Its head model.
    pub head: Arc<HeadModel>,
    pub(super) head_buffers: HeadBuffers,
    pub(super) layers: Vec<LayerGpu>,
    /// Whether a render has run the generation passes into the buffers above.
    pub(super) generated: AtomicBool,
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
    pub(super) fn strands(&self) -> impl Iterator<Item = (&StrandBuffers, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Straight(_, s, w) => Some((s, *w)),
            _ => None,
        })
    }

    /// Every strand the strand pass draws as hair of its own layer: straight layers' and
    /// imported ones, as (buffer, strands, width).
    pub(super) fn drawn_strands(&self) -> impl Iterator<Item = (&Buffer, u32, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Straight(_, s, w) => Some((&s.strands, s.count, *w)),
            LayerGpu::Imported(b, n, w) => Some((b, *n, *w)),
            _ => None,
        })
    }

    /// Every curly layer drawn as coiled strands, with their width.
    pub(super) fn coils(&self) -> impl Iterator<Item = (&CoilStrands, f32)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Coils(c, w) => Some((c, *w)),
            _ => None,
        })
    }

    /// Every curly layer drawn as shells.
    pub(super) fn shells(&self) -> impl Iterator<Item = (&ShellBuffers, &ShellTextures)> {
        self.layers.iter().filter_map(|l| match l {
            LayerGpu::Shells(b, t) => Some((&**b, t)),
            _ => None,
        })
    }

    /// Every braided layer, with its cap.
    pub(super) fn braids(&self) -> impl Iterator<Item = (&BraidBuffers, Option<&Cap>)> {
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

/// The hair mask of every head vertex: the hairline, limited to the union of the layers'
/// regions, so the scalp takes the hair colour only where some layer grows.
pub(super) fn scalp_mask(style: &Style, head: &HeadModel) -> Vec<f32> {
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

impl PreparedScene {
    /// Validates `style`, computes its CPU model and uploads it, layer by layer.
    pub fn new(gpu: &Gpu, style: &Style) -> Result<PreparedScene> {
        style.validate()?;
        let head = scene::head_model_for(style)?;
        let head_buffers = HeadBuffers::new(gpu, &head, &scalp_mask(style, &head))?;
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
                    let buffers = StrandBuffers::new(gpu, &model.inputs, &scalp)?;
                    LayerGpu::Straight(Box::new(model), buffers, h.width)
                }
                Hair::Curly(c) if c.explicit => LayerGpu::Coils(
                    CoilStrands::new(gpu, &scalp, c, style.seed)?,
                    c.thickness / 1000.0,
                ),
                Hair::Curly(c) => {
                    let mesh = crate::model::curly::shell_mesh(&scalp, c);
                    LayerGpu::Shells(
                        Box::new(ShellBuffers::new(gpu, &mesh, c)?),
                        ShellTextures::new(gpu, c.gen_params(style.seed))?,
                    )
                }
                Hair::Braids(b) => {
                    let (buffers, cap) = prepare_braids(gpu, b, &head.head, &scalp)?;
                    LayerGpu::Braids(buffers, cap)
                }
                Hair::Imported(h) => {
                    let (points, count) =
                        crate::interchange::import::gpu_strands(h, &layer.region, &head)?;
                    let buffer = Buffer::with_data(
                        gpu,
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
}

/// Spines, extrusion buffers and the cap with partings laid out like the braids.
fn prepare_braids(
    gpu: &Gpu,
    b: &crate::style::BraidHair,
    head: &crate::model::head::Head,
    scalp: &crate::model::scalp::Scalp,
) -> Result<(BraidBuffers, Option<Cap>)> {
    use crate::model::braids::Layout;
    let spines = crate::model::braids::spines(head, scalp, &b.layout, &b.curve);
    let buffers = BraidBuffers::new(gpu, &spines, &b.curve)?;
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
            Some((ShellMeshBuffers::scalp(gpu, "scalp cap", &grid)?, layout))
        }
        None => None,
    };
    Ok((buffers, cap))
}
