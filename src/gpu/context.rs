//! The Vulkan context: instance, debug messenger, device, queue and allocator.
//!
//! Ownership style: every resource frees itself on `Drop` and holds a [`Gpu`] (an `Arc`),
//! so the device outlives everything made from it and the allocator is dropped before it.

use super::select::{self, DeviceInfo};
use crate::error::{Error, Result, VkContext};
use ash::{ext, khr, vk};
use gpu_allocator::vulkan::{Allocator, AllocatorCreateDesc};
use std::ffi::{c_void, CStr, CString};
use std::sync::{Arc, Mutex, MutexGuard};

const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

/// How to create the context.
#[derive(Debug, Clone, Default)]
pub struct GpuOptions {
    /// Load `VK_LAYER_KHRONOS_validation`, with synchronization validation, and record
    /// its errors.
    pub validation: bool,
    /// Device index or name substring; `None` picks the best-scored device.
    pub device: Option<String>,
    /// Enable the window-system surface extensions (the viewer). Offscreen work leaves
    /// them off: asking for VK_KHR_wayland_surface makes Mesa's device-select layer
    /// connect to Wayland, which prints an "error:" line on a headless machine.
    pub window: bool,
}

impl GpuOptions {
    /// Options from the environment: `AFROHAIR_VALIDATION=1` and `AFROHAIR_DEVICE`.
    pub fn from_env() -> Self {
        GpuOptions {
            validation: std::env::var("AFROHAIR_VALIDATION").is_ok_and(|v| v == "1"),
            device: std::env::var("AFROHAIR_DEVICE")
                .ok()
                .filter(|s| !s.is_empty()),
            window: false,
        }
    }
}

/// Collects every validation error so that a test can fail on it.
#[derive(Default)]
pub struct Canary {
    errors: Mutex<Vec<String>>,
}

/// The shared context. Clone [`Gpu`] to share it.
pub struct GpuShared {
    /// Keeps the loader alive.
    pub entry: ash::Entry,
    /// The instance.
    pub instance: ash::Instance,
    debug_instance: Option<ext::debug_utils::Instance>,
    messenger: vk::DebugUtilsMessengerEXT,
    canary: Box<Canary>,
    /// The chosen physical device.
    pub physical: vk::PhysicalDevice,
    /// What we know of it.
    pub info: DeviceInfo,
    /// Its limits.
    pub limits: vk::PhysicalDeviceLimits,
    /// The logical device.
    pub device: ash::Device,
    /// Debug-utils device functions, when the extension is present.
    pub debug: Option<ext::debug_utils::Device>,
    /// `VK_KHR_push_descriptor`.
    pub push_descriptor: khr::push_descriptor::Device,
    /// One queue that does graphics, compute and transfer.
    pub queue: Mutex<vk::Queue>,
    /// Its family.
    pub queue_family: u32,
    /// Nanoseconds per timestamp tick, or `None` when the queue has no timestamps.
    pub timestamp_period: Option<f32>,
    /// Whether pipeline-statistics queries are available.
    pub pipeline_statistics: bool,
    /// Vertex shaders may write gl_Layer (layered opacity-map accumulation).
    pub output_layer: bool,
    /// Bytes of GPU memory afrohair lets itself use: the budget VK_EXT_memory_budget gives
    /// for the largest device-local heap (its size where the device lacks the extension),
    /// or `AFROHAIR_GPU_MEMORY_MB` when set (to try a smaller card's limit).
    pub memory_limit: u64,
    /// Whether VK_KHR_swapchain is on (the viewer needs it; offscreen work does not).
    pub swapchain: bool,
    pub(super) allocator: Mutex<Option<Allocator>>,
    pool: Mutex<vk::CommandPool>,
}

/// The context handle everything takes.
pub type Gpu = Arc<GpuShared>;

/// The device `options` ask for (or the best one), and what we know of it.
fn choose(
    instance: &ash::Instance,
    options: &GpuOptions,
) -> Result<(vk::PhysicalDevice, DeviceInfo)> {
    let pds = unsafe { instance.enumerate_physical_devices() }.vk("listing devices")?;
    let infos: Vec<DeviceInfo> = pds
        .iter()
        .enumerate()
        .map(|(i, &pd)| describe(instance, i, pd))
        .collect();
    let chosen = select::choose(&infos, options.device.as_deref()).map_err(Error::NoDevice)?;
    Ok((pds[chosen], infos[chosen].clone()))
}

/// The first queue family that does graphics and compute, and nanoseconds per timestamp
/// tick where it has timestamps.
fn queue_family(
    instance: &ash::Instance,
    physical: vk::PhysicalDevice,
    props: &vk::PhysicalDeviceProperties,
) -> (u32, Option<f32>) {
    let queues = unsafe { instance.get_physical_device_queue_family_properties(physical) };
    let queue_family = queues
        .iter()
        .position(|q| {
            q.queue_flags
                .contains(vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE)
        })
        .unwrap() as u32;
    let timestamp_period = (queues[queue_family as usize].timestamp_valid_bits > 0
        && props.limits.timestamp_compute_and_graphics != 0)
        .then_some(props.limits.timestamp_period);
    (queue_family, timestamp_period)
}

/// The allocator and the command pool of a new device.
fn allocator_and_pool(
    instance: &ash::Instance,
    device: &ash::Device,
    physical: vk::PhysicalDevice,
    queue_family: u32,
) -> Result<(Allocator, vk::CommandPool)> {
    let allocator = Allocator::new(&AllocatorCreateDesc {
        instance: instance.clone(),
        device: device.clone(),
        physical_device: physical,
        debug_settings: Default::default(),
        buffer_device_address: false,
        allocation_sizes: Default::default(),
    })
    .map_err(|e| Error::Allocation {
        name: "allocator".into(),
        message: e.to_string(),
    })?;
    let pool = unsafe {
        device.create_command_pool(
            &vk::CommandPoolCreateInfo::default()
                .queue_family_index(queue_family)
                .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER),
            None,
        )
    }
    .vk("creating the command pool")?;
    Ok((allocator, pool))
}

/// The debug messenger that sends validation messages to `canary`.
fn messenger(
    entry: &ash::Entry,
    instance: &ash::Instance,
    canary: &Canary,
) -> Result<(ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)> {
    let di = ext::debug_utils::Instance::new(entry, instance);
    let info = vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(
            vk::DebugUtilsMessageSeverityFlagsEXT::ERROR
                | vk::DebugUtilsMessageSeverityFlagsEXT::WARNING,
        )
        .message_type(
            vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
        )
        .pfn_user_callback(Some(on_message))
        .user_data(canary as *const Canary as *mut c_void);
    let m = unsafe { di.create_debug_utils_messenger(&info, None) }
        .vk("creating the debug messenger")?;
    Ok((di, m))
}

unsafe extern "system" fn on_message(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    kind: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user: *mut c_void,
) -> vk::Bool32 {
    let canary = &*(user as *const Canary);
    let data = &*data;
    let msg = if data.p_message.is_null() {
        String::new()
    } else {
        CStr::from_ptr(data.p_message)
            .to_string_lossy()
            .into_owned()
    };
    if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
        log::error!(target: "vulkan", "{msg}");
        canary
            .errors
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(msg);
    } else if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING)
        && kind != vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
    {
        log::warn!(target: "vulkan", "{msg}");
    }
    vk::FALSE
}

fn cstr(bytes: &[std::ffi::c_char]) -> String {
    unsafe { CStr::from_ptr(bytes.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// Reads what afrohair needs to know of each device, and whether it can run.
fn describe(instance: &ash::Instance, index: usize, pd: vk::PhysicalDevice) -> DeviceInfo {
    let mut driver = vk::PhysicalDeviceDriverProperties::default();
    let mut props2 = vk::PhysicalDeviceProperties2::default().push_next(&mut driver);
    unsafe { instance.get_physical_device_properties2(pd, &mut props2) };
    let props = props2.properties;
    let driver_text = format!(
        "{} {}",
        cstr(&driver.driver_name),
        cstr(&driver.driver_info)
    );
    let mut f13 = vk::PhysicalDeviceVulkan13Features::default();
    let mut f2 = vk::PhysicalDeviceFeatures2::default().push_next(&mut f13);
    let mut unusable = None;
    if props.api_version < vk::API_VERSION_1_3 {
        unusable = Some(format!(
            "supports Vulkan {}.{} only; afrohair needs 1.3",
            vk::api_version_major(props.api_version),
            vk::api_version_minor(props.api_version)
        ));
    } else {
        unsafe { instance.get_physical_device_features2(pd, &mut f2) };
        let exts =
            unsafe { instance.enumerate_device_extension_properties(pd) }.unwrap_or_default();
        let has_push = exts
            .iter()
            .any(|e| cstr(&e.extension_name) == "VK_KHR_push_descriptor");
        let queues = unsafe { instance.get_physical_device_queue_family_properties(pd) };
        let has_queue = queues.iter().any(|q| {
            q.queue_flags
                .contains(vk::QueueFlags::GRAPHICS | vk::QueueFlags::COMPUTE)
        });
        if f13.dynamic_rendering == 0 || f13.synchronization2 == 0 {
            unusable = Some("lacks dynamic rendering or synchronization2".into());
        } else if !has_push {
            unusable = Some("lacks VK_KHR_push_descriptor".into());
        } else if !has_queue {
            unusable = Some("has no graphics+compute queue".into());
        }
    }
    DeviceInfo {
        index,
        name: cstr(&props.device_name),
        device_type: props.device_type,
        driver: driver_text.trim().to_string(),
        api_version: props.api_version,
        unusable,
    }
}

// Long: create-info structs that borrow each other (layers, extensions, validation
// features) down to the one call.
fn make_instance(
    entry: &ash::Entry,
    validation: bool,
    window: bool,
) -> Result<(ash::Instance, bool)> {
    let layers = unsafe { entry.enumerate_instance_layer_properties() }.vk("listing layers")?;
    let has_validation = layers
        .iter()
        .any(|l| cstr(&l.layer_name) == "VK_LAYER_KHRONOS_validation");
    if validation && !has_validation {
        return Err(Error::NoDevice(
            "validation was requested (AFROHAIR_VALIDATION=1) but VK_LAYER_KHRONOS_validation is \
             not installed; run tools/bootstrap (Debian package vulkan-validationlayers)"
                .into(),
        ));
    }
    let exts = unsafe { entry.enumerate_instance_extension_properties(None) }
        .vk("listing instance extensions")?;
    let has = |n: &CStr| {
        exts.iter()
            .any(|e| cstr(&e.extension_name) == n.to_string_lossy())
    };
    let debug = has(ext::debug_utils::NAME);
    let mut ext_names = Vec::new();
    if debug {
        ext_names.push(ext::debug_utils::NAME.as_ptr());
    }
    // Surface extensions for the viewer: only those of a display that is there, as winit
    // picks Wayland when WAYLAND_DISPLAY is set and X11 when DISPLAY is.
    if window {
        let set = |v: &str| std::env::var_os(v).is_some_and(|s| !s.is_empty());
        let surfaces = [
            (khr::surface::NAME, true),
            (khr::xlib_surface::NAME, set("DISPLAY")),
            (khr::xcb_surface::NAME, set("DISPLAY")),
            (khr::wayland_surface::NAME, set("WAYLAND_DISPLAY")),
        ];
        for (e, wanted) in surfaces {
            if wanted && has(e) {
                ext_names.push(e.as_ptr());
            }
        }
    }
    let layer_names = if validation {
        vec![VALIDATION_LAYER.as_ptr()]
    } else {
        vec![]
    };
    // Synchronization validation is switched on here, by the program, so that no run with
    // validation can miss a hazard for want of an environment variable. The layer itself
    // provides VK_EXT_validation_features.
    if validation {
        let layer_exts =
            unsafe { entry.enumerate_instance_extension_properties(Some(VALIDATION_LAYER)) }
                .vk("listing the validation layer's extensions")?;
        let has_features = layer_exts
            .iter()
            .any(|e| cstr(&e.extension_name) == ext::validation_features::NAME.to_string_lossy());
        if !has_features {
            return Err(Error::NoDevice(
                "the installed VK_LAYER_KHRONOS_validation lacks VK_EXT_validation_features, so \
                 synchronization validation cannot be turned on; install vulkan-validationlayers \
                 1.3.239 or newer (tools/bootstrap)"
                    .into(),
            ));
        }
        ext_names.push(ext::validation_features::NAME.as_ptr());
    }
    let enables = [vk::ValidationFeatureEnableEXT::SYNCHRONIZATION_VALIDATION];
    let mut features = vk::ValidationFeaturesEXT::default().enabled_validation_features(&enables);
    let app_name = CString::new("afrohair").unwrap();
    let app = vk::ApplicationInfo::default()
        .application_name(&app_name)
        .engine_name(&app_name)
        .api_version(vk::API_VERSION_1_3);
    let mut info = vk::InstanceCreateInfo::default()
        .application_info(&app)
        .enabled_layer_names(&layer_names)
        .enabled_extension_names(&ext_names);
    if validation {
        info = info.push_next(&mut features);
    }
    let instance = match unsafe { entry.create_instance(&info, None) } {
        Err(vk::Result::ERROR_INCOMPATIBLE_DRIVER) => {
            return Err(Error::NoDevice(
                "the Vulkan loader found no driver (no ICD); run tools/bootstrap, which \
                 installs lavapipe (Debian package mesa-vulkan-drivers)"
                    .into(),
            ))
        }
        r => r.vk("creating the instance")?,
    };
    Ok((instance, debug))
}

fn load_entry() -> Result<ash::Entry> {
    unsafe { ash::Entry::load() }.map_err(|e| {
        Error::NoDevice(format!(
            "cannot load the Vulkan loader (libvulkan.so.1): {e}; run tools/bootstrap"
        ))
    })
}

/// Lists every device the loader reports, usable or not.
pub fn list_devices() -> Result<Vec<DeviceInfo>> {
    let entry = load_entry()?;
    let (instance, _) = make_instance(&entry, false, false)?;
    let pds = unsafe { instance.enumerate_physical_devices() }.vk("listing devices");
    let out = pds.map(|pds| {
        pds.iter()
            .enumerate()
            .map(|(i, &pd)| describe(&instance, i, pd))
            .collect()
    });
    unsafe { instance.destroy_instance(None) };
    out
}

impl GpuShared {
    /// Creates the context and picks a device, logging the choice to stderr.
    pub fn new(options: &GpuOptions) -> Result<Gpu> {
        let entry = load_entry()?;
        let (instance, has_debug) = make_instance(&entry, options.validation, options.window)?;
        let canary = Box::<Canary>::default();
        let (debug_instance, messenger) = match has_debug {
            true => {
                let (di, m) = messenger(&entry, &instance, &canary)?;
                (Some(di), m)
            }
            false => (None, vk::DebugUtilsMessengerEXT::null()),
        };
        let (physical, info) = match choose(&instance, options) {
            Ok(c) => c,
            Err(e) => {
                unsafe {
                    if let Some(di) = &debug_instance {
                        di.destroy_debug_utils_messenger(messenger, None);
                    }
                    instance.destroy_instance(None);
                }
                return Err(e);
            }
        };
        log::info!(
            "device [{}] {} ({}, {}){}",
            info.index,
            info.name,
            info.type_name(),
            info.driver,
            if options.validation {
                ", validation on"
            } else {
                ""
            }
        );
        let props = unsafe { instance.get_physical_device_properties(physical) };
        let (queue_family, timestamp_period) = queue_family(&instance, physical, &props);

        let dev_ext_props = unsafe { instance.enumerate_device_extension_properties(physical) }
            .vk("listing device extensions")?;
        let has_dev_ext = |n: &CStr| {
            dev_ext_props
                .iter()
                .any(|e| cstr(&e.extension_name) == n.to_string_lossy())
        };
        let memory_limit = super::device::memory_limit(
            &instance,
            physical,
            has_dev_ext(ext::memory_budget::NAME),
        )?;
        let swapchain = options.window && has_dev_ext(khr::swapchain::NAME);
        let (device, features) =
            super::device::create(&instance, physical, queue_family, swapchain)?;
        let queue = unsafe { device.get_device_queue(queue_family, 0) };
        let debug = has_debug.then(|| ext::debug_utils::Device::new(&instance, &device));
        let push_descriptor = khr::push_descriptor::Device::new(&instance, &device);
        let (allocator, pool) = allocator_and_pool(&instance, &device, physical, queue_family)?;
        Ok(Arc::new(GpuShared {
            entry,
            instance,
            debug_instance,
            messenger,
            canary,
            physical,
            info,
            limits: props.limits,
            device,
            debug,
            push_descriptor,
            queue: Mutex::new(queue),
            queue_family,
            timestamp_period,
            pipeline_statistics: features.pipeline_statistics,
            output_layer: features.output_layer,
            memory_limit,
            swapchain,
            allocator: Mutex::new(Some(allocator)),
            pool: Mutex::new(pool),
        }))
    }

    /// Validation errors recorded so far. Tests assert this is empty.
    pub fn validation_errors(&self) -> Vec<String> {
        self.canary
            .errors
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// Names a Vulkan object so RenderDoc, Nsight and validation messages show it.
    pub fn name<H: vk::Handle>(&self, handle: H, name: &str) {
        if let Some(debug) = &self.debug {
            let name = CString::new(name).unwrap_or_default();
            let info = vk::DebugUtilsObjectNameInfoEXT::default()
                .object_handle(handle)
                .object_name(&name);
            unsafe {
                let _ = debug.set_debug_utils_object_name(&info);
            }
        }
    }

    /// The shared command pool (one-shot and per-frame command buffers), locked: Vulkan
    /// lets one thread at a time record from a pool.
    pub(crate) fn pool(&self) -> MutexGuard<'_, vk::CommandPool> {
        self.pool.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The queue, locked for a submit, a present or a wait: Vulkan lets one thread at a
    /// time use a queue.
    pub fn queue(&self) -> MutexGuard<'_, vk::Queue> {
        self.queue.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Waits until the device is idle, holding the queue (the wait uses every queue of the
    /// device, which must not be used meanwhile).
    pub fn wait_idle(&self) -> Result<()> {
        let _queue = self.queue();
        unsafe { self.device.device_wait_idle() }.vk("waiting for the device")
    }

    /// Largest MSAA sample count up to `wanted` that colour and depth both support.
    pub fn msaa_samples(&self, wanted: u32) -> vk::SampleCountFlags {
        let ok = self.limits.framebuffer_color_sample_counts
            & self.limits.framebuffer_depth_sample_counts;
        [8u32, 4, 2]
            .into_iter()
            .filter(|&n| n <= wanted)
            .map(vk::SampleCountFlags::from_raw)
            .find(|&s| ok.contains(s))
            .unwrap_or(vk::SampleCountFlags::TYPE_1)
    }
}

impl Drop for GpuShared {
    fn drop(&mut self) {
        unsafe {
            // Nothing else holds the context, so nothing else can use its queue.
            let _ = self.device.device_wait_idle();
            self.device.destroy_command_pool(
                *self.pool.get_mut().unwrap_or_else(|e| e.into_inner()),
                None,
            );
            // The allocator reports leaks on drop and must go before the device.
            if let Some(a) = self
                .allocator
                .get_mut()
                .unwrap_or_else(|e| e.into_inner())
                .take()
            {
                let report = a.generate_report();
                if !report.allocations.is_empty() {
                    log::error!(
                        "{} GPU allocations leaked ({} bytes)",
                        report.allocations.len(),
                        report.total_allocated_bytes
                    );
                }
                drop(a);
            }
            self.device.destroy_device(None);
            if let Some(di) = &self.debug_instance {
                di.destroy_debug_utils_messenger(self.messenger, None);
            }
            self.instance.destroy_instance(None);
        }
    }
}
