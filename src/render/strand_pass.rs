//! Pass: strands as lit ribbons, or as tubes for Lambert/Phong (`glsl/strands/`).

use super::detail::CHORD_ERROR_PIXELS;
use super::osm_pass::{osm_desc, LightPipelines, LightTarget};
use super::targets::{with_frame_bindings, Draw, RasterTargets};
use crate::error::Result;
use crate::gpu::{Binding, Bound, Buffer, Gpu, GraphicsDesc, Pipeline};
use crate::shared::{BIND_STRANDS, STRAND_POINTS, TUBE_SIDES};
use ash::vk;
use glam::{Vec3, Vec4};

/// How strands are turned into triangles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrandGeometry {
    /// Camera-facing ribbons: the paper's line primitives (Fig. 6b).
    Ribbons,
    /// Cylinders with real normals (Fig. 6a).
    Tubes,
    /// Ribbons into the opacity shadow maps.
    Opacity,
    /// Ribbons into the light's depth map.
    ShadowDepth,
    /// Ribbons into this many array layers of the opacity maps at once, one instance per
    /// layer writing gl_Layer (the layered alternative to four render targets).
    OpacityLayers(u32),
}

/// Strands a form draws: STRAND_POINTS vec4 each in `buffer`, as the expansion writes them.
#[derive(Clone, Copy)]
pub struct Strands<'a> {
    /// The strand points.
    pub buffer: &'a Buffer,
    /// How many strands.
    pub count: u32,
    /// Strand width, m.
    pub width: f32,
    /// The longest segment between two of a strand's points, m, for strands smooth enough
    /// to be drawn over every second point where two segments look short
    /// ([`COARSE_SEGMENT_PIXELS`]); `None` for coils and strays, whose curls a coarser line
    /// would lose, and imported hair, whose shape is not known.
    pub smooth_segment_m: Option<f32>,
    /// For curled strands: how far one drawn over every second point strays from its
    /// points, at most, m ([`skip_error_m`]); they are drawn so where that is at most
    /// [`CHORD_ERROR_PIXELS`] of a pixel (or light-map texel). `None` keeps every point.
    pub skip_error_m: Option<f32>,
    /// Most strands one drawn into the opacity maps stands for
    /// ([`light_strand_stride`](crate::render::forms::strands::light_strand_stride)).
    pub light_stride: u32,
}

impl<'a> Strands<'a> {
    /// Strands drawn over every point whatever the view (`smooth_segment_m` `None`).
    pub fn every_point(buffer: &'a Buffer, count: u32, width: f32) -> Strands<'a> {
        Strands {
            buffer,
            count,
            width,
            smooth_segment_m: None,
            skip_error_m: None,
            light_stride: LIGHT_STRAND_STRIDE,
        }
    }
}

/// Most strands one drawn into the opacity maps stands for
/// ([`light_strand_stride`](crate::render::forms::strands::light_strand_stride)).
pub const LIGHT_STRAND_STRIDE: u32 = 4;

/// A camera's ribbon (or tube) is drawn over every second point of its strand where two of
/// its segments look at most this many pixels long. lavapipe pays for every triangle
/// in whole blocks of pixels, and a ribbon a pixel wide fills little of each: at 640×360
/// the `straight` preset's segments are about 8 px, and over every second point its
/// strands pass costs a fifth as much (measured at d43cdef, 2026-12-20).
pub const COARSE_SEGMENT_PIXELS: f32 = 16.0;

/// Push constants of a strand draw (`StrandDraw` in `glsl/strands/strand_common.glsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct StrandDraw {
    /// Strand width, m.
    width: f32,
    /// One strand in this many is drawn, as wide as the ones it stands for.
    stride: u32,
    /// Tubes join every this-many-th point of a strand (and its last).
    point_step: u32,
}

/// The strand pipelines.
pub struct StrandPass {
    /// One strand's ribbon: the indices of its triangles over two vertices per point, over
    /// every point and over every second one (and the last), with their counts.
    ribbon_indices: [(Buffer, u32); 2],
    ribbons: Pipeline<StrandDraw>,
    tubes: Pipeline<StrandDraw>,
    light: LightPipelines<StrandDraw>,
    /// Only where the device lets vertex shaders write gl_Layer.
    osm_layered: Option<Pipeline<StrandDraw>>,
}

impl StrandPass {
    /// Builds the pipelines for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<StrandPass> {
        let bindings = with_frame_bindings([Binding::storage(BIND_STRANDS)]);
        let desc = |vertex| {
            targets
                .desc(vertex, "strands/strands.frag")
                .bindings(&bindings)
        };
        let ribbons = desc("strands/ribbons.vert");
        let indices = |step| -> Result<(Buffer, u32)> {
            let ribbon = ribbon_indices(step);
            let buffer = Buffer::with_data(
                gpu,
                "ribbon indices",
                &ribbon,
                vk::BufferUsageFlags::INDEX_BUFFER,
            )?;
            Ok((buffer, ribbon.len() as u32))
        };
        Ok(StrandPass {
            ribbon_indices: [indices(1)?, indices(2)?],
            ribbons: Pipeline::graphics(gpu, "strand ribbons", &ribbons)?,
            // A tube's far half hides behind its near half, so it is culled: its quads wind
            // counter-clockwise seen from outside (the fig6a golden shows it if not).
            tubes: Pipeline::graphics(
                gpu,
                "strand tubes",
                &desc("strands/tubes.vert").cull_back(),
            )?,
            light: LightPipelines::new(gpu, "strand", ribbons, "strands/strands_osm.frag")?,
            osm_layered: match gpu.output_layer {
                true => Some(Pipeline::graphics(
                    gpu,
                    "strand opacity (layered)",
                    &GraphicsDesc {
                        color_count: 1,
                        ..osm_desc(
                            desc("strands/ribbons_layered.vert"),
                            "strands/strands_osm_layered.frag",
                        )
                    },
                )?),
                false => None,
            },
        })
    }

    /// Draws one in `stride` of `strands`: per segment one ribbon quad or TUBE_SIDES tube
    /// quads; the camera's ribbons and tubes over every second point where pixels of
    /// `pixel_m` metres make two segments short.
    pub fn record(
        &self,
        d: Draw,
        strands: Strands,
        geometry: StrandGeometry,
        stride: u32,
        pixel_m: f32,
    ) {
        let Strands {
            buffer: strands,
            count,
            width,
            smooth_segment_m,
            skip_error_m,
            ..
        } = strands;
        let Draw { gpu, cmd, frame } = d;
        // Ribbons are indexed and instanced (ribbon_vertex_indexed); tubes and layered
        // ribbons are plain draws of six vertices per quad, an instance a strand (and a
        // layer), so that no vertex index grows with the strand count.
        let (pipeline, quads, layers, indexed) = match geometry {
            StrandGeometry::Ribbons => (&self.ribbons, 1, 1, true),
            StrandGeometry::Tubes => (&self.tubes, TUBE_SIDES, 1, false),
            StrandGeometry::Opacity => (self.light.get(LightTarget::Slices), 1, 1, true),
            StrandGeometry::ShadowDepth => (self.light.get(LightTarget::Depth), 1, 1, true),
            StrandGeometry::OpacityLayers(n) => match &self.osm_layered {
                Some(p) => (p, 1, n, false),
                None => return,
            },
        };
        let own = [Bound::Buffer(BIND_STRANDS, strands.descriptor())];
        pipeline.bind(cmd, &frame.bound_with(own));
        let stride = stride.max(1);
        // Smooth strands skip every second point where two segments look short, in the
        // camera's pixels or the light map's texels (`pixel_m` is either); curled ones
        // where that moves them by a fraction of a pixel.
        let short = |seg: f32| 2.0 * seg <= COARSE_SEGMENT_PIXELS * pixel_m;
        let close = |err: f32| err <= CHORD_ERROR_PIXELS * pixel_m;
        let step = match smooth_segment_m.is_some_and(short) || skip_error_m.is_some_and(close) {
            true => 2,
            false => 1,
        };
        let push = StrandDraw {
            width,
            stride,
            point_step: step,
        };
        pipeline.push(cmd, &push);
        let drawn = count.div_ceil(stride);
        let per_strand = (STRAND_POINTS - 1).div_ceil(step) * quads * 6;
        let d = &gpu.device;
        unsafe {
            if indexed {
                let (indices, count) = &self.ribbon_indices[step as usize - 1];
                d.cmd_bind_index_buffer(cmd, indices.raw, 0, vk::IndexType::UINT32);
                d.cmd_draw_indexed(cmd, *count, drawn, 0, 0, 0);
            } else {
                // Cannot wrap: a strand is 512 bytes of a binding of at most u32::MAX
                // bytes (maxStorageBufferRange is a u32), so drawn < 2^23, times 4 layers.
                d.cmd_draw(cmd, per_strand, drawn * layers, 0, 0);
            }
        }
    }
}

/// The points a strand is drawn over at every `step`-th point: those, and the last.
fn kept_points(step: u32) -> Vec<u32> {
    let mut kept: Vec<u32> = (0..STRAND_POINTS).step_by(step as usize).collect();
    if kept.last() != Some(&(STRAND_POINTS - 1)) {
        kept.push(STRAND_POINTS - 1);
    }
    kept
}

/// How far (m), at most, any of `strands` (STRAND_POINTS points each) drawn over every
/// second point passes from a point it leaves out: the point's distance from the segment
/// between the kept points either side of it.
pub fn skip_error_m(strands: &[Vec4]) -> f32 {
    let kept = kept_points(2);
    strands
        .chunks_exact(STRAND_POINTS as usize)
        .flat_map(|s| {
            kept.windows(2).flat_map(move |w| {
                let (a, b) = (s[w[0] as usize].truncate(), s[w[1] as usize].truncate());
                (w[0] + 1..w[1]).map(move |i| segment_distance(s[i as usize].truncate(), a, b))
            })
        })
        .fold(0.0, f32::max)
}

/// The distance from `p` to the segment from `a` to `b`.
fn segment_distance(p: Vec3, a: Vec3, b: Vec3) -> f32 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared().max(1e-20)).clamp(0.0, 1.0);
    p.distance(a + ab * t)
}

/// One strand's ribbon over every `step`-th point (and the last): quad by quad, from one
/// kept point to the next, two vertices (the ribbon's sides) per point, in the corner
/// order of CORNERS in strand_common.glsl.
pub fn ribbon_indices(step: u32) -> Vec<u32> {
    kept_points(step)
        .windows(2)
        .flat_map(|w| {
            let v = |point: u32, side: u32| 2 * point + side;
            [
                v(w[0], 0),
                v(w[0], 1),
                v(w[1], 0),
                v(w[1], 0),
                v(w[0], 1),
                v(w[1], 1),
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A strand along x whose odd points stand `d` off the line, and a straight one.
    fn zigzag(d: f32) -> Vec<Vec4> {
        (0..STRAND_POINTS)
            .map(|i| Vec4::new(i as f32 * 0.001, (i % 2) as f32 * d, 0.0, 1.0))
            .collect()
    }

    #[test]
    fn skip_error_is_the_farthest_left_out_point() {
        assert_eq!(skip_error_m(&zigzag(0.0)), 0.0);
        // The kept points (even, and the last) lie on the x axis but for the last, which is
        // odd: every left-out point stands 0.4 mm off the segment under it.
        let mut two = zigzag(0.0);
        two.extend(zigzag(0.0004));
        let e = skip_error_m(&two);
        assert!((e - 0.0004).abs() < 1e-7, "{e}");
        // A point left out of a kept pair's segment past its end is measured to the end.
        let mut hook = zigzag(0.0);
        hook[1] = Vec4::new(-0.003, 0.004, 0.0, 1.0);
        assert!((skip_error_m(&hook) - 0.005).abs() < 1e-6);
    }
}
