//! Floors measured on the device itself, in the same run as the benchmark
//! (docs/ARCHITECTURE.md, "Performance method"): buffer-copy bandwidth for the passes that write geometry or textures, the bandwidth of a
//! compute shader that only stores (what any compute pass can reach at best), and a
//! full-screen alpha-blended quad for each shell layer.

use crate::error::Result;
use crate::gpu::{
    self, Access, Binding, Blend, Bound, Buffer, Gpu, GraphicsDesc, Image, ImageDesc,
    MemoryLocation, Pipeline, Profiler,
};
use crate::shared::{BIND_FLOOR_STORE, EXPAND_LOCAL_SIZE};
use ash::vk;

/// What the device can do at best, as measured.
#[derive(Debug, Clone, Copy)]
pub struct Floors {
    /// Bytes per microsecond that `vkCmdCopyBuffer` moves (read + write counted once).
    pub copy_bytes_per_us: f64,
    /// Bytes per microsecond that a compute shader writes when it does nothing but store
    /// one vec4 per invocation (`glsl/floors/store.comp`).
    pub store_bytes_per_us: f64,
    /// Microseconds for one full-screen alpha-blended quad at the benchmark's size and MSAA.
    pub blend_quad_us: f64,
}

/// Bytes copied per measurement.
const COPY_BYTES: u64 = 64 << 20;
/// Quads drawn per measurement.
const QUADS: u32 = 8;

impl Floors {
    /// Measures both floors `runs` times and keeps the medians.
    pub fn measure(
        gpu: &Gpu,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
        color: vk::Format,
        runs: usize,
    ) -> Result<Floors> {
        let kit = Kit::new(gpu, width, height, samples, color)?;
        let mut profiler = Profiler::new(gpu, 3)?;
        let (mut copies, mut quads, mut stores) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..runs.max(1) {
            gpu::submit_once(gpu, |cmd| {
                kit.record(gpu, cmd, &mut profiler);
                Ok(())
            })?;
            let t = profiler.results()?;
            if t.len() == 3 {
                copies.push(t[0].micros);
                stores.push(t[1].micros);
                quads.push(t[2].micros / QUADS as f64);
            }
        }
        let copy_us = median(&mut copies).max(kit.wall_copy_us(gpu, runs)?);
        Ok(Floors {
            copy_bytes_per_us: COPY_BYTES as f64 / copy_us,
            store_bytes_per_us: COPY_BYTES as f64 / median(&mut stores),
            blend_quad_us: median(&mut quads),
        })
    }
}

/// The median of `v` (NaN for none).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// What the floors are measured with: two buffers to copy between and store into, and a
/// target to blend quads onto.
struct Kit {
    src: Buffer,
    dst: Buffer,
    target: Image,
    quad: Pipeline,
    store: Pipeline,
    width: u32,
    height: u32,
}

impl Kit {
    fn new(
        gpu: &Gpu,
        width: u32,
        height: u32,
        samples: vk::SampleCountFlags,
        color: vk::Format,
    ) -> Result<Kit> {
        let usage = vk::BufferUsageFlags::TRANSFER_SRC
            | vk::BufferUsageFlags::TRANSFER_DST
            | vk::BufferUsageFlags::STORAGE_BUFFER;
        let src = Buffer::new(
            gpu,
            "floor copy source",
            COPY_BYTES,
            usage,
            MemoryLocation::GpuOnly,
        )?;
        let dst = Buffer::new(
            gpu,
            "floor copy destination",
            COPY_BYTES,
            usage,
            MemoryLocation::GpuOnly,
        )?;
        let target = Image::new(
            gpu,
            "floor target",
            ImageDesc {
                width,
                height,
                layers: 1,
                mips: 1,
                format: color,
                usage: vk::ImageUsageFlags::COLOR_ATTACHMENT,
                samples,
            },
        )?;
        let quad = Pipeline::graphics(
            gpu,
            "floor blend quad",
            &GraphicsDesc::new(
                "common/fullscreen.vert",
                "floors/blend_quad.frag",
                color,
                samples,
            )
            .blend(Blend::PremultipliedOver, false),
        )?;
        let store = Pipeline::compute::<()>(
            gpu,
            "floor compute store",
            "floors/store.comp",
            &[Binding::storage(BIND_FLOOR_STORE)],
        )?;
        Ok(Kit {
            src,
            dst,
            target,
            quad,
            store,
            width,
            height,
        })
    }

    /// Records the three timed floors: a buffer copy, a compute store, blended quads.
    fn record(&self, gpu: &Gpu, cmd: vk::CommandBuffer, profiler: &mut Profiler) {
        let (src, dst, target) = (&self.src, &self.dst, &self.target);
        let (quad, store) = (&self.quad, &self.store);
        let (width, height) = (self.width, self.height);
        profiler.begin_frame(cmd);
        // Touch both buffers first, so the copy does not race fresh, untouched memory.
        unsafe {
            gpu.device
                .cmd_fill_buffer(cmd, src.raw, 0, vk::WHOLE_SIZE, 0x3f80_0000);
            gpu.device
                .cmd_fill_buffer(cmd, dst.raw, 0, vk::WHOLE_SIZE, 0);
        }
        gpu::memory_barrier(
            gpu,
            cmd,
            Access::TRANSFER_WRITE,
            Access {
                stage: vk::PipelineStageFlags2::COPY,
                access: vk::AccessFlags2::TRANSFER_READ | vk::AccessFlags2::TRANSFER_WRITE,
            },
        );
        profiler.pass(cmd, "floor: buffer copy", |cmd| unsafe {
            gpu.device.cmd_copy_buffer(
                cmd,
                src.raw,
                dst.raw,
                &[vk::BufferCopy {
                    src_offset: 0,
                    dst_offset: 0,
                    size: COPY_BYTES,
                }],
            );
        });
        gpu::memory_barrier(gpu, cmd, Access::TRANSFER_WRITE, Access::COMPUTE_WRITE);
        profiler.pass(cmd, "floor: compute store", |cmd| unsafe {
            store.bind(cmd, &[Bound::Buffer(BIND_FLOOR_STORE, dst.descriptor())]);
            let groups = (COPY_BYTES / 16) as u32 / EXPAND_LOCAL_SIZE;
            gpu.device.cmd_dispatch(cmd, 1024, groups / 1024, 1);
        });
        gpu::image_barrier(gpu, cmd, target, gpu::UNUSED, gpu::COLOR_TARGET);
        profiler.pass(cmd, "floor: blended quads", |cmd| unsafe {
            let att = [vk::RenderingAttachmentInfo::default()
                .image_view(target.view)
                .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .load_op(vk::AttachmentLoadOp::DONT_CARE)
                .store_op(vk::AttachmentStoreOp::STORE)];
            let extent = vk::Extent2D { width, height };
            let info = vk::RenderingInfo::default()
                .render_area(vk::Rect2D {
                    offset: vk::Offset2D::default(),
                    extent,
                })
                .layer_count(1)
                .color_attachments(&att);
            gpu::begin_rendering(gpu, cmd, &info);
            quad.bind(cmd, &[]);
            gpu.device.cmd_draw(cmd, 3, QUADS, 0, 0);
            gpu.device.cmd_end_rendering(cmd);
        });
    }

    /// Microseconds of a lone copy by the wall clock, less an empty submission: lavapipe's
    /// timestamps do not bracket vkCmdCopyBuffer (they give terabytes per second), so the
    /// slower of this and the timestamps is kept; a floor must not be faster than the
    /// device.
    fn wall_copy_us(&self, gpu: &Gpu, runs: usize) -> Result<f64> {
        let (src, dst) = (&self.src, &self.dst);
        let (mut walls, mut empties) = (Vec::new(), Vec::new());
        for _ in 0..runs.max(1) {
            let t = std::time::Instant::now();
            gpu::submit_once(gpu, |_| Ok(()))?;
            empties.push(t.elapsed().as_secs_f64() * 1e6);
            let t = std::time::Instant::now();
            gpu::submit_once(gpu, |cmd| {
                unsafe {
                    let region = [vk::BufferCopy {
                        src_offset: 0,
                        dst_offset: 0,
                        size: COPY_BYTES,
                    }];
                    gpu.device.cmd_copy_buffer(cmd, src.raw, dst.raw, &region);
                }
                Ok(())
            })?;
            walls.push(t.elapsed().as_secs_f64() * 1e6);
        }
        Ok((median(&mut walls) - median(&mut empties)).max(1e-3))
    }
}
