//! The validation every test relies on is really on, synchronization validation included:
//! a deliberately missing barrier must be caught, or every "zero errors" elsewhere is void.

mod common;

use afrohair::gpu::{self, Access, Buffer, MemoryLocation};
use ash::vk;

/// Fills a buffer on the GPU, then copies it, with or without the barrier between.
fn fill_then_copy(barrier: bool) -> Vec<String> {
    let gpu = common::gpu();
    let usage = vk::BufferUsageFlags::TRANSFER_DST | vk::BufferUsageFlags::TRANSFER_SRC;
    let src = Buffer::new(&gpu, "hazard source", 4096, usage, MemoryLocation::GpuOnly).unwrap();
    let dst = Buffer::new(&gpu, "hazard target", 4096, usage, MemoryLocation::GpuOnly).unwrap();
    gpu::submit_once(&gpu, |cmd| {
        unsafe {
            gpu.device
                .cmd_fill_buffer(cmd, src.raw, 0, vk::WHOLE_SIZE, 0x5eed)
        };
        if barrier {
            gpu::memory_barrier(&gpu, cmd, Access::TRANSFER_WRITE, Access::TRANSFER_READ);
        }
        let region = [vk::BufferCopy {
            src_offset: 0,
            dst_offset: 0,
            size: 4096,
        }];
        unsafe { gpu.device.cmd_copy_buffer(cmd, src.raw, dst.raw, &region) };
        Ok(())
    })
    .unwrap();
    drop((src, dst));
    gpu.validation_errors()
}

#[test]
fn a_missing_barrier_is_caught_as_a_hazard() {
    let errors = fill_then_copy(false);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("SYNC-HAZARD-READ-AFTER-WRITE")),
        "a copy that reads a fill with no barrier between must be reported; got {errors:?}"
    );
}

#[test]
fn the_same_work_with_its_barrier_is_clean() {
    let errors = fill_then_copy(true);
    assert!(errors.is_empty(), "{errors:?}");
}

#[test]
fn without_a_vulkan_driver_the_tests_stop_with_one_message() {
    // This test binary again, on one GPU test, with the loader pointed at no driver.
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "the_same_work_with_its_barrier_is_clean",
            "--test-threads",
            "1",
        ])
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("afrohair tests need Vulkan") && err.contains("tools/bootstrap"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(
        err.matches("=== afrohair tests need Vulkan").count(),
        1,
        "one message:\n{err}"
    );
}
