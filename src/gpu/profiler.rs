//! The one pass recorder: every pass gets a debug-utils label and a timestamp pair.

use super::Gpu;
use crate::error::{Result, VkContext};
use ash::vk;
use std::ffi::CString;

/// GPU time of one pass in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PassTime {
    /// Pass name, as in the label.
    pub name: String,
    /// Microseconds between the pass's two timestamps.
    pub micros: f64,
    /// Microseconds from the frame's first timestamp to this pass's start.
    pub start_micros: f64,
}

/// Records passes into a command buffer and reads their timestamps back.
pub struct Profiler {
    gpu: Gpu,
    pool: vk::QueryPool,
    capacity: u32,
    names: Vec<String>,
}

impl Profiler {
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
        Ok(Profiler {
            gpu: gpu.clone(),
            pool,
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
            if self.pool != vk::QueryPool::null() {
                device.cmd_write_timestamp2(
                    cmd,
                    vk::PipelineStageFlags2::ALL_COMMANDS,
                    self.pool,
                    index * 2,
                );
            }
        }
        let out = body(cmd);
        unsafe {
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
        unsafe {
            self.gpu.device.get_query_pool_results(
                self.pool,
                0,
                &mut ticks,
                vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
            )
        }
        .vk("reading timestamps")?;
        Ok(self
            .names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                let us = |t: u64| t as f64 * period as f64 / 1000.0;
                PassTime {
                    name: n.clone(),
                    micros: us(ticks[2 * i + 1].saturating_sub(ticks[2 * i])),
                    start_micros: us(ticks[2 * i].saturating_sub(ticks[0])),
                }
            })
            .collect())
    }
}

impl Drop for Profiler {
    fn drop(&mut self) {
        if self.pool != vk::QueryPool::null() {
            unsafe { self.gpu.device.destroy_query_pool(self.pool, None) };
        }
    }
}
