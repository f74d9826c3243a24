//! Which pipeline stages read each resource that a pass writes, named once. Every barrier
//! that makes one of these ready (or takes it back from its readers) uses the value here,
//! so a new reader is added in one place and no barrier can leave it out. A missing stage
//! is a hazard that lavapipe forgives, as it runs commands in order, and a GPU does not.

use crate::gpu::Access;
use ash::vk::{AccessFlags2 as A, PipelineStageFlags2 as S};

/// The light maps (opacity slices and shadow depth). Shells and fins look their shadows up
/// per vertex; the head, cap, strands and braids per fragment.
pub const LIGHT_MAPS: Access = Access {
    stage: S::from_raw(S::VERTEX_SHADER.as_raw() | S::FRAGMENT_SHADER.as_raw()),
    access: A::SHADER_SAMPLED_READ,
};

/// The light maps once handed to their readers.
pub const LIGHT_MAPS_SAMPLED: crate::gpu::ImageState =
    (LIGHT_MAPS, ash::vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL);

/// The shell opacity and tangent maps: sampled by the shell and fin fragment shaders, and
/// copied out by `afrohair textures`.
pub const SHELL_MAPS: Access = Access {
    stage: S::from_raw(S::FRAGMENT_SHADER.as_raw() | S::COPY.as_raw()),
    access: A::from_raw(A::SHADER_SAMPLED_READ.as_raw() | A::TRANSFER_READ.as_raw()),
};

/// Expanded straight strands: pulled by the strand vertex shaders, copied out by
/// `afrohair export`.
pub const STRANDS: Access = Access {
    stage: S::from_raw(S::VERTEX_SHADER.as_raw() | S::COPY.as_raw()),
    access: A::from_raw(A::SHADER_STORAGE_READ.as_raw() | A::TRANSFER_READ.as_raw()),
};

/// Expanded coiled strands (`--explicit-coils`): pulled by the strand vertex shaders,
/// copied out by `afrohair export` (a barrier for the shaders alone left the copy a
/// read-after-write hazard).
pub const COILS: Access = STRANDS;

/// The braid splat's slices (`braid_splat`): added to by the splat's atomics, read as
/// texels by the pass that adds them to the light's maps.
pub const SPLAT: Access = Access {
    stage: S::from_raw(S::COMPUTE_SHADER.as_raw() | S::FRAGMENT_SHADER.as_raw()),
    access: A::from_raw(
        A::SHADER_STORAGE_READ.as_raw()
            | A::SHADER_STORAGE_WRITE.as_raw()
            | A::SHADER_SAMPLED_READ.as_raw(),
    ),
};

/// Braid and twist wisps: vertex and index buffers, copied out by `afrohair export`.
pub const BRAID_MESH: Access = Access {
    stage: S::from_raw(S::VERTEX_INPUT.as_raw() | S::COPY.as_raw()),
    access: A::from_raw(
        A::VERTEX_ATTRIBUTE_READ.as_raw() | A::INDEX_READ.as_raw() | A::TRANSFER_READ.as_raw(),
    ),
};
