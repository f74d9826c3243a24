//! The one pass recorder: every pass gets a debug-utils label, a timestamp pair and, where
//! the device has them, pipeline-statistics counters.

use super::Gpu;
use crate::error::{Result, VkContext};
use ash::vk;
use std::ffi::CString;

/// GPU time of one pass in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PassTime {
    /// Pass name, as in the label.
    pub name: String,
    /// Microseconds from the previous pass's end (the first: its own start) to its end.
    pub micros: f64,
    /// Microseconds from the frame's first timestamp to where `micros` starts.
    pub start_micros: f64,
    /// What the pass made the pipeline do, where the device counts it.
    pub statistics: Option<PipelineStatistics>,
}

/// Pipeline-statistics counters of one pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PipelineStatistics {
    /// Primitives the input assembler read.
    pub input_primitives: u64,
    /// Vertex shader invocations.
    pub vertex_invocations: u64,
    /// Primitives that reached the clipper.
    pub clipping_primitives: u64,
    /// Fragment shader invocations.
    pub fragment_invocations: u64,
    /// Compute shader invocations.
    pub compute_invocations: u64,
}

/// The counters asked for, in the order the query writes them (bit order).
const STATISTICS: vk::QueryPipelineStatisticFlags = vk::QueryPipelineStatisticFlags::from_raw(
    vk::QueryPipelineStatisticFlags::INPUT_ASSEMBLY_PRIMITIVES.as_raw()
        | vk::QueryPipelineStatisticFlags::VERTEX_SHADER_INVOCATIONS.as_raw()
        | vk::QueryPipelineStatisticFlags::CLIPPING_PRIMITIVES.as_raw()
        | vk::QueryPipelineStatisticFlags::FRAGMENT_SHADER_INVOCATIONS.as_raw()
        | vk::QueryPipelineStatisticFlags::COMPUTE_SHADER_INVOCATIONS.as_raw(),
);
const STATISTIC_COUNT: usize = 5;

/// Records passes into a command buffer and reads their timestamps back.
pub struct Profiler {
    gpu: Gpu,
    pool: vk::QueryPool,
    statistics: vk::QueryPool,
    capacity: u32,
    names: Vec<String>,
}

impl Profiler {
    /// Waits for and reads every query of `pool` into `out` (one element a query).
    fn read_queries<T: bytemuck::Pod>(
        &self,
        pool: vk::QueryPool,
        out: &mut [T],
    ) -> ash::prelude::VkResult<()> {
        let flags = vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT;
        unsafe { self.gpu.device.get_query_pool_results(pool, 0, out, flags) }
    }

    /// A profiler for up to `max_passes` passes per frame.
    pub fn new(gpu: &Gpu, max_passes: u32) -> Result<Profiler> {
        let pool = if gpu.timestamp_period.is_some() {
            let info = vk::QueryPoolCreateInfo::default()
                .query_type(vk::QueryType::TIMESTAMP)
                .query_count(max_passes * 2);
            let p = unsafe { gpu.device.create_query_pool(&info, None) }
                .vk("creating a timestamp pool")?;
            gpu.name(p, "pass timestamps");
            p
        } else {
            vk::QueryPool::null()
        };
        // lavapipe (Mesa 22.3) advertises pipeline-statistics queries but crashes in its
        // execution thread on our hair passes (any mix of counters), so CPU devices go
        // without them; the head-only frame works, which is how far that was narrowed.
        // AFROHAIR_PIPELINE_STATISTICS=1 or 0 overrides the choice.
        let counts_work = match std::env::var("AFROHAIR_PIPELINE_STATISTICS").as_deref() {
            Ok("1") => true,
            Ok("0") => false,
            _ => gpu.info.device_type != vk::PhysicalDeviceType::CPU,
        };
        let statistics = if gpu.pipeline_statistics && counts_work {
            let info = vk::QueryPoolCreateInfo::default()
                .query_type(vk::QueryType::PIPELINE_STATISTICS)
                .pipeline_statistics(STATISTICS)
                .query_count(max_passes);
            let p = unsafe { gpu.device.create_query_pool(&info, None) }
                .vk("creating a pipeline-statistics pool")?;
            gpu.name(p, "pass pipeline statistics");
            p
        } else {
            vk::QueryPool::null()
        };
        Ok(Profiler {
            gpu: gpu.clone(),
            pool,
            statistics,
            capacity: max_passes,
            names: Vec::new(),
        })
    }

    /// Starts a frame: forgets the last frame's passes and resets the queries.
    pub fn begin_frame(&mut self, cmd: vk::CommandBuffer) {
        self.names.clear();
        if self.pool != vk::QueryPool::null() {
            unsafe {
                self.gpu
                    .device
                    .cmd_reset_query_pool(cmd, self.pool, 0, self.capacity * 2)
            };
        }
        if self.statistics != vk::QueryPool::null() {
            unsafe {
                self.gpu
                    .device
                    .cmd_reset_query_pool(cmd, self.statistics, 0, self.capacity)
            };
        }
    }

    /// Records `body` as the pass `name`, inside a label and a timestamp pair.
    pub fn pass<R>(
        &mut self,
        cmd: vk::CommandBuffer,
        name: &str,
        body: impl FnOnce(vk::CommandBuffer) -> R,
    ) -> R {
        let index = self.names.len() as u32;
        assert!(
            index < self.capacity,
            "profiler capacity {} exceeded by pass {name}",
            self.capacity
        );
        self.names.push(name.to_string());
        let label_name = CString::new(name).unwrap_or_default();
        let device = &self.gpu.device;
        unsafe {
            if let Some(debug) = &self.gpu.debug {
                let label = vk::DebugUtilsLabelEXT::default()
                    .label_name(&label_name)
                    .color([0.8, 0.5, 0.2, 1.0]);
                debug.cmd_begin_debug_utils_label(cmd, &label);
            }
            // Only the first pass's start is read (`results`), but every start stays: on
            // lavapipe it closes the previous pass's scene, so that pass's end is stamped
            // when its drawing ends and not with this pass's.
            if self.pool != vk::QueryPool::null() {
                device.cmd_write_timestamp2(
                    cmd,
                    vk::PipelineStageFlags2::ALL_COMMANDS,
                    self.pool,
                    index * 2,
                );
            }
            // Begun and ended outside the pass's rendering, as queries must be.
            if self.statistics != vk::QueryPool::null() {
                device.cmd_begin_query(cmd, self.statistics, index, vk::QueryControlFlags::empty());
            }
        }
        let out = body(cmd);
        unsafe {
            if self.statistics != vk::QueryPool::null() {
                device.cmd_end_query(cmd, self.statistics, index);
            }
            if self.pool != vk::QueryPool::null() {
                device.cmd_write_timestamp2(
                    cmd,
                    vk::PipelineStageFlags2::ALL_COMMANDS,
                    self.pool,
                    index * 2 + 1,
                );
            }
            if let Some(debug) = &self.gpu.debug {
                debug.cmd_end_debug_utils_label(cmd);
            }
        }
        out
    }

    /// The passes of the last finished frame, in order. Empty without timestamp support.
    pub fn results(&self) -> Result<Vec<PassTime>> {
        let Some(period) = self.gpu.timestamp_period else {
            return Ok(Vec::new());
        };
        if self.names.is_empty() {
            return Ok(Vec::new());
        }
        let mut ticks = vec![0u64; self.names.len() * 2];
        self.read_queries(self.pool, &mut ticks)
            .vk("reading timestamps")?;
        let statistics = if self.statistics != vk::QueryPool::null() {
            // One element per query: ash takes the query count and stride from the slice.
            let mut counts = vec![[0u64; STATISTIC_COUNT]; self.names.len()];
            self.read_queries(self.statistics, &mut counts)
                .vk("reading pipeline statistics")?;
            counts
                .iter()
                .map(|c| {
                    Some(PipelineStatistics {
                        input_primitives: c[0],
                        vertex_invocations: c[1],
                        clipping_primitives: c[2],
                        fragment_invocations: c[3],
                        compute_invocations: c[4],
                    })
                })
                .collect()
        } else {
            vec![None; self.names.len()]
        };
        Ok(self
            .names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                let us = |t: u64| t as f64 * period as f64 / 1000.0;
                // From the previous pass's end: lavapipe bins a timestamp into every tile
                // and keeps the time each raster thread reached it in its last tile. A pass
                // that draws on the targets of the one before shares its first stamp's
                // scene, so the stamp lands near the end of its drawing and most of the
                // pass lies before it (a braided frame's wisps: 124 ms there, 73 after). On
                // a GPU the two stamps all but coincide.
                let start = match i {
                    0 => ticks[0],
                    _ => ticks[2 * i - 1],
                };
                PassTime {
                    name: n.clone(),
                    micros: us(ticks[2 * i + 1].saturating_sub(start)),
                    start_micros: us(start.saturating_sub(ticks[0])),
                    statistics: statistics[i],
                }
            })
            .collect())
    }
}

impl Drop for Profiler {
    fn drop(&mut self) {
        for pool in [self.pool, self.statistics] {
            if pool != vk::QueryPool::null() {
                unsafe { self.gpu.device.destroy_query_pool(pool, None) };
            }
        }
    }
}
