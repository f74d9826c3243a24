//! GPU memory: every allocation, refused before it is made when it would not fit the
//! context's `memory_limit` (see `device::memory_limit`).

use super::context::GpuShared;
use crate::error::{Error, Result};
use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme, Allocator};
use gpu_allocator::MemoryLocation;
use std::sync::MutexGuard;

impl GpuShared {
    /// The allocator; every allocation goes through here.
    pub fn allocator(&self) -> MutexGuard<'_, Option<Allocator>> {
        self.allocator.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Bytes currently allocated from the device, for reports and leak checks.
    pub fn allocated_bytes(&self) -> u64 {
        self.allocator()
            .as_ref()
            .map_or(0, |a| a.generate_report().total_allocated_bytes)
    }

    /// Memory for `name` with `requirements` in `location` (`linear` for buffers),
    /// refused by [`GpuShared::check_fits`] first. On an error the caller still owns, and
    /// must destroy, the object it was for.
    pub(super) fn allocate(
        &self,
        name: &str,
        requirements: vk::MemoryRequirements,
        location: MemoryLocation,
        linear: bool,
    ) -> Result<Allocation> {
        self.check_fits(name, requirements.size)?;
        self.allocator()
            .as_mut()
            .expect("allocator alive while the context is")
            .allocate(&AllocationCreateDesc {
                name,
                requirements,
                location,
                linear,
                allocation_scheme: AllocationScheme::GpuAllocatorManaged,
            })
            .map_err(|e| Error::Allocation {
                name: name.into(),
                message: e.to_string(),
            })
    }

    /// Refuses an allocation of `bytes` for `name` that would take GPU memory in use past
    /// `memory_limit`, before anything is allocated, with the estimate and the limit.
    pub fn check_fits(&self, name: &str, bytes: u64) -> Result<()> {
        let used = self.allocated_bytes();
        if used.saturating_add(bytes) <= self.memory_limit {
            return Ok(());
        }
        let mb = |b: u64| b as f64 / (1u64 << 20) as f64;
        Err(Error::OutOfMemory(format!(
            "'{name}' needs {:.1} MB of GPU memory; with {:.1} MB already in use that exceeds \
             the limit of {:.1} MB on {} (its memory budget, or \
             AFROHAIR_GPU_MEMORY_MB); lower the counts (strands, shells, curl density, braid length, \
             shadow-map resolution or image size)",
            mb(bytes),
            mb(used),
            mb(self.memory_limit),
            self.info.name
        )))
    }
}
