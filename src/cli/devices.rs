//! `afrohair devices`: the Vulkan devices and whether afrohair can use them.

use afrohair::error::Result;
use afrohair::gpu;

pub(crate) fn devices() -> Result<()> {
    let list = gpu::list_devices()?;
    if list.is_empty() {
        println!("no Vulkan devices (run tools/bootstrap to install lavapipe)");
    }
    let best = gpu::select::choose(&list, None).ok();
    for d in &list {
        println!(
            "[{}] {} | {} | {} | Vulkan {}.{}.{} | {}{}",
            d.index,
            d.name,
            d.type_name(),
            d.driver,
            ash::vk::api_version_major(d.api_version),
            ash::vk::api_version_minor(d.api_version),
            ash::vk::api_version_patch(d.api_version),
            d.unusable
                .as_deref()
                .map_or("usable".to_string(), |w| format!("unusable: {w}")),
            if best == Some(d.index) {
                " (default)"
            } else {
                ""
            }
        );
    }
    Ok(())
}
