//! The Vulkan layer. Nothing in here knows about hair.

mod buffer;
mod commands;
mod context;
mod device;
mod graphics;
mod image;
mod memory;
mod pipeline;
mod profiler;
pub mod select;
pub mod shaders;

pub use buffer::{Buffer, BufferView, IndexedMesh, TexelBuffer};
pub use commands::{
    begin_rendering, copy_buffer_to_host, copy_image_to_buffer, generate_mips, image_barrier,
    memory_barrier, submit_once, Access, ImageState, COLOR_TARGET, DEPTH_TARGET, UNUSED,
};
pub use context::{list_devices, Gpu, GpuOptions, GpuShared};
pub use gpu_allocator::MemoryLocation;
pub use graphics::{Blend, GraphicsDesc, Specialization};
pub use image::{aspect_of, Image, ImageDesc, Sampler};
pub use pipeline::{pipeline_counts, Binding, Bound, Pipeline};
pub use profiler::{PassTime, PipelineStatistics, Profiler};
