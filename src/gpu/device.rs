//! Creating the logical device with the features afrohair uses, where the device has them,
//! and how much of its memory afrohair lets itself use.

use crate::error::{Error, Result, VkContext};
use ash::{khr, vk};

/// The optional features the device turned out to have.
pub(super) struct Features {
    /// Pipeline-statistics queries.
    pub pipeline_statistics: bool,
    /// Vertex shaders may write gl_Layer.
    pub output_layer: bool,
}

/// The logical device on `physical` with one queue of `queue_family`, push descriptors,
/// and the swapchain extension where `swapchain`.
pub(super) fn create(
    instance: &ash::Instance,
    physical: vk::PhysicalDevice,
    queue_family: u32,
    swapchain: bool,
) -> Result<(ash::Device, Features)> {
    let mut have12 = vk::PhysicalDeviceVulkan12Features::default();
    let mut have13 = vk::PhysicalDeviceVulkan13Features::default();
    let mut have = vk::PhysicalDeviceFeatures2::default()
        .push_next(&mut have12)
        .push_next(&mut have13);
    unsafe { instance.get_physical_device_features2(physical, &mut have) };
    let base = have.features;
    let core = vk::PhysicalDeviceFeatures::default()
        .geometry_shader(base.geometry_shader != 0)
        .wide_lines(base.wide_lines != 0)
        .pipeline_statistics_query(base.pipeline_statistics_query != 0)
        .sample_rate_shading(base.sample_rate_shading != 0)
        .shader_clip_distance(base.shader_clip_distance != 0);
    let mut f12 = vk::PhysicalDeviceVulkan12Features::default()
        .host_query_reset(have12.host_query_reset != 0)
        .shader_output_layer(have12.shader_output_layer != 0)
        .scalar_block_layout(have12.scalar_block_layout != 0);
    let mut f13 = vk::PhysicalDeviceVulkan13Features::default()
        .dynamic_rendering(true)
        .synchronization2(true)
        .maintenance4(have13.maintenance4 != 0)
        // shaderc lowers `discard` to OpDemoteToHelperInvocation for Vulkan 1.3.
        .shader_demote_to_helper_invocation(have13.shader_demote_to_helper_invocation != 0);
    let priorities = [1.0];
    let qinfo = [vk::DeviceQueueCreateInfo::default()
        .queue_family_index(queue_family)
        .queue_priorities(&priorities)];
    let mut dev_exts = vec![khr::push_descriptor::NAME.as_ptr()];
    if swapchain {
        dev_exts.push(khr::swapchain::NAME.as_ptr());
    }
    let dinfo = vk::DeviceCreateInfo::default()
        .queue_create_infos(&qinfo)
        .enabled_extension_names(&dev_exts)
        .enabled_features(&core)
        .push_next(&mut f12)
        .push_next(&mut f13);
    let device =
        unsafe { instance.create_device(physical, &dinfo, None) }.vk("creating the device")?;
    let features = Features {
        pipeline_statistics: base.pipeline_statistics_query != 0,
        output_layer: have12.shader_output_layer != 0,
    };
    Ok((device, features))
}

/// The cap: what VK_EXT_memory_budget (where `has_budget`) says this process may use of
/// the largest device-local heap now, other programs' use taken out, else the heap's size;
/// lowered by `AFROHAIR_GPU_MEMORY_MB` when that is set.
pub(super) fn memory_limit(
    instance: &ash::Instance,
    physical: vk::PhysicalDevice,
    has_budget: bool,
) -> Result<u64> {
    let mut budget = vk::PhysicalDeviceMemoryBudgetPropertiesEXT::default();
    let heaps = {
        let mut props2 = vk::PhysicalDeviceMemoryProperties2::default();
        if has_budget {
            props2 = props2.push_next(&mut budget);
        }
        unsafe { instance.get_physical_device_memory_properties2(physical, &mut props2) };
        props2.memory_properties
    };
    let largest_heap = (0..heaps.memory_heap_count as usize)
        .filter(|&i| {
            heaps.memory_heaps[i]
                .flags
                .contains(vk::MemoryHeapFlags::DEVICE_LOCAL)
        })
        .map(|i| {
            let size = heaps.memory_heaps[i].size;
            let b = budget.heap_budget[i];
            if has_budget && b > 0 {
                b.min(size)
            } else {
                size
            }
        })
        .max()
        .unwrap_or(u64::MAX);
    match std::env::var("AFROHAIR_GPU_MEMORY_MB") {
        Ok(v) => match v.trim().parse::<u64>() {
            Ok(mb) if mb > 0 => Ok((mb << 20).min(largest_heap)),
            _ => Err(Error::Input(format!(
                "AFROHAIR_GPU_MEMORY_MB must be a positive whole number of MB, got '{v}'"
            ))),
        },
        Err(_) => Ok(largest_heap),
    }
}
