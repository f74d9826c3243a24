//! Device selection: a pure scoring function, so it can be tested without a GPU.

use ash::vk;

/// What we know about one physical device before choosing.
#[derive(Debug, Clone)]
pub struct DeviceInfo {
    /// Index in `vkEnumeratePhysicalDevices` order.
    pub index: usize,
    /// `deviceName`.
    pub name: String,
    /// Discrete, integrated, virtual, CPU or other.
    pub device_type: vk::PhysicalDeviceType,
    /// Driver name and info, e.g. "llvmpipe / Mesa 22.3.6".
    pub driver: String,
    /// Supported API version.
    pub api_version: u32,
    /// Why the device cannot run afrohair, if it cannot.
    pub unusable: Option<String>,
}

impl DeviceInfo {
    /// Human name of the device type.
    pub fn type_name(&self) -> &'static str {
        type_name(self.device_type)
    }
}

/// Human name of a device type.
pub fn type_name(t: vk::PhysicalDeviceType) -> &'static str {
    match t {
        vk::PhysicalDeviceType::DISCRETE_GPU => "discrete",
        vk::PhysicalDeviceType::INTEGRATED_GPU => "integrated",
        vk::PhysicalDeviceType::VIRTUAL_GPU => "virtual",
        vk::PhysicalDeviceType::CPU => "cpu",
        _ => "other",
    }
}

/// Discrete > integrated > virtual > CPU > other. CPU devices are never skipped.
pub fn score(t: vk::PhysicalDeviceType) -> u32 {
    match t {
        vk::PhysicalDeviceType::DISCRETE_GPU => 4,
        vk::PhysicalDeviceType::INTEGRATED_GPU => 3,
        vk::PhysicalDeviceType::VIRTUAL_GPU => 2,
        vk::PhysicalDeviceType::CPU => 1,
        _ => 0,
    }
}

/// Picks a device. `wanted` is an index or a case-insensitive name substring.
pub fn choose(devices: &[DeviceInfo], wanted: Option<&str>) -> Result<usize, String> {
    let usable = |d: &&DeviceInfo| d.unusable.is_none();
    let list = || {
        devices
            .iter()
            .map(|d| format!("  [{}] {} ({})", d.index, d.name, d.type_name()))
            .collect::<Vec<_>>()
            .join("\n")
    };
    if let Some(w) = wanted.map(str::trim).filter(|w| !w.is_empty()) {
        let found = match w.parse::<usize>() {
            Ok(i) => devices.iter().find(|d| d.index == i),
            Err(_) => {
                let lw = w.to_lowercase();
                devices.iter().find(|d| d.name.to_lowercase().contains(&lw))
            }
        };
        let d =
            found.ok_or_else(|| format!("no device matches '{w}'; devices are:\n{}", list()))?;
        if let Some(why) = &d.unusable {
            return Err(format!(
                "device [{}] {} cannot be used: {why}",
                d.index, d.name
            ));
        }
        return Ok(d.index);
    }
    devices
        .iter()
        .filter(usable)
        .max_by_key(|d| (score(d.device_type), std::cmp::Reverse(d.index)))
        .map(|d| d.index)
        .ok_or_else(|| {
            if devices.is_empty() {
                "the Vulkan loader reports no devices (install mesa-vulkan-drivers for lavapipe)"
                    .to_string()
            } else {
                let why: Vec<String> = devices
                    .iter()
                    .map(|d| {
                        format!(
                            "  [{}] {}: {}",
                            d.index,
                            d.name,
                            d.unusable.clone().unwrap_or_default()
                        )
                    })
                    .collect();
                format!(
                    "no device supports what afrohair needs:\n{}",
                    why.join("\n")
                )
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dev(index: usize, name: &str, t: vk::PhysicalDeviceType) -> DeviceInfo {
        DeviceInfo {
            index,
            name: name.into(),
            device_type: t,
            driver: String::new(),
            api_version: vk::API_VERSION_1_3,
            unusable: None,
        }
    }

    #[test]
    fn discrete_beats_cpu_and_cpu_is_kept() {
        let cpu = dev(
            0,
            "llvmpipe (LLVM 15.0.6, 256 bits)",
            vk::PhysicalDeviceType::CPU,
        );
        let gpu = dev(1, "NVIDIA H100", vk::PhysicalDeviceType::DISCRETE_GPU);
        assert_eq!(choose(&[cpu.clone(), gpu.clone()], None), Ok(1));
        assert_eq!(choose(std::slice::from_ref(&cpu), None), Ok(0));
        assert_eq!(choose(&[cpu.clone(), gpu.clone()], Some("llvm")), Ok(0));
        assert_eq!(choose(&[cpu.clone(), gpu], Some("0")), Ok(0));
        assert!(choose(&[cpu], Some("radeon"))
            .unwrap_err()
            .contains("no device matches"));
    }

    #[test]
    fn unusable_devices_are_skipped_and_explained() {
        let mut old = dev(0, "Old GPU", vk::PhysicalDeviceType::DISCRETE_GPU);
        old.unusable = Some("Vulkan 1.1 only".into());
        let cpu = dev(1, "llvmpipe", vk::PhysicalDeviceType::CPU);
        assert_eq!(choose(&[old.clone(), cpu], None), Ok(1));
        assert!(choose(&[old.clone()], None)
            .unwrap_err()
            .contains("Vulkan 1.1 only"));
        assert!(choose(&[old], Some("old"))
            .unwrap_err()
            .contains("cannot be used"));
        assert!(choose(&[], None).unwrap_err().contains("no devices"));
    }
}
