//! SPIR-V compiled from `glsl/` by `build.rs` and embedded in the binary.

use crate::error::{Error, Result};

include!(concat!(env!("OUT_DIR"), "/shaders.rs"));

/// The SPIR-V words of `glsl/<path>` (e.g. `"strands/strands.vert"`).
pub fn spirv(path: &str) -> Result<Vec<u32>> {
    let bytes = SHADERS
        .iter()
        .find(|(p, _)| *p == path)
        .map(|(_, b)| *b)
        .ok_or_else(|| Error::Input(format!("no embedded shader glsl/{path}")))?;
    ash::util::read_spv(&mut std::io::Cursor::new(bytes))
        .map_err(|e| Error::Input(format!("bad SPIR-V for glsl/{path}: {e}")))
}
