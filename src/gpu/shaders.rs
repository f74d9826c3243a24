//! SPIR-V compiled from `glsl/` by `build.rs` and embedded in the binary, and the viewer's
//! hot-reload overrides: the same tree recompiled at run time with `glslc`.

use crate::error::{Error, Result};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::RwLock;

include!(concat!(env!("OUT_DIR"), "/shaders.rs"));

/// SPIR-V that replaces the embedded shaders (hot reload); empty when not reloading.
static OVERRIDES: RwLock<Option<HashMap<String, Vec<u32>>>> = RwLock::new(None);

/// The SPIR-V words of `glsl/<path>` (e.g. `"strands/strands.vert"`).
pub fn spirv(path: &str) -> Result<Vec<u32>> {
    if let Some(words) = OVERRIDES
        .read()
        .ok()
        .and_then(|o| o.as_ref().and_then(|m| m.get(path).cloned()))
    {
        return Ok(words);
    }
    let bytes = SHADERS
        .iter()
        .find(|(p, _)| *p == path)
        .map(|(_, b)| *b)
        .ok_or_else(|| Error::Environment(format!("no embedded shader glsl/{path}")))?;
    ash::util::read_spv(&mut std::io::Cursor::new(bytes))
        .map_err(|e| Error::Environment(format!("bad SPIR-V for glsl/{path}: {e}")))
}

/// Makes `spirv` answer with `shaders` (path under `glsl/` → words) from now on, on top
/// of the overrides already set.
pub fn set_overrides(shaders: HashMap<String, Vec<u32>>) {
    if let Ok(mut o) = OVERRIDES.write() {
        o.get_or_insert_with(HashMap::new).extend(shaders);
    }
}

/// Makes `spirv` answer with `shaders` for `build`, and keeps them only if it succeeds: a
/// hot reload whose pipelines fail to build leaves the shaders as they were, so a later
/// pipeline (another shadow mode, a new scene) is not built from the broken ones.
pub fn try_overrides<T>(
    shaders: HashMap<String, Vec<u32>>,
    build: impl FnOnce() -> Result<T>,
) -> Result<T> {
    let before = OVERRIDES.read().map(|o| o.clone()).unwrap_or_default();
    set_overrides(shaders);
    let built = build();
    if built.is_err() {
        if let Ok(mut o) = OVERRIDES.write() {
            *o = before;
        }
    }
    built
}

/// `file` and every file it `#include`s, transitively, canonicalized.
fn sources_of(file: &Path, out: &mut Vec<PathBuf>) {
    let Ok(canonical) = std::fs::canonicalize(file) else {
        return;
    };
    if out.contains(&canonical) {
        return;
    }
    out.push(canonical);
    let text = std::fs::read_to_string(file).unwrap_or_default();
    for line in text.lines() {
        let Some(rest) = line.trim().strip_prefix("#include") else {
            continue;
        };
        if let Some(name) = rest
            .trim()
            .strip_prefix('"')
            .and_then(|r| r.split('"').next())
        {
            if let Some(dir) = file.parent() {
                sources_of(&dir.join(name), out);
            }
        }
    }
}

/// Recompiles the embedded shaders from the source tree `glsl` with `glslc` (Debian's
/// `glslc` package), as `build.rs` does with shaderc: all of them, or with `changed` only
/// those that are or include one of those files. An error carries glslc's own
/// `file:line: error: ...` messages.
pub fn compile_tree(glsl: &Path, changed: Option<&[PathBuf]>) -> Result<HashMap<String, Vec<u32>>> {
    let changed: Option<Vec<PathBuf>> = changed.map(|c| {
        c.iter()
            .filter_map(|p| std::fs::canonicalize(p).ok())
            .collect()
    });
    let jobs: Vec<_> = SHADERS
        .iter()
        .filter(|(rel, _)| {
            changed.as_ref().is_none_or(|c| {
                let mut sources = Vec::new();
                sources_of(&glsl.join(rel), &mut sources);
                sources.iter().any(|s| c.contains(s))
            })
        })
        .map(|(rel, _)| {
            let src = glsl.join(rel);
            let child = std::process::Command::new("glslc")
                .args(["--target-env=vulkan1.3", "-O", "-g", "-o", "-"])
                .arg(&src)
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn();
            (rel.to_string(), src, child)
        })
        .collect();
    // The compilers run side by side as processes; their output is collected here, on
    // this thread: compile threads spawned at every reload left the allocator's
    // per-thread arenas a little larger each time (a slow creep in the viewer's soak).
    let mut shaders = HashMap::new();
    let mut errors = Vec::new();
    for (rel, src, child) in jobs {
        let out = match child.and_then(|c| c.wait_with_output()) {
            Ok(out) => out,
            Err(e) => {
                errors.push(format!("cannot run glslc (apt-get install glslc): {e}"));
                continue;
            }
        };
        if !out.status.success() {
            errors.push(String::from_utf8_lossy(&out.stderr).trim().to_string());
            continue;
        }
        match ash::util::read_spv(&mut std::io::Cursor::new(&out.stdout)) {
            Ok(words) => {
                shaders.insert(rel, words);
            }
            Err(e) => errors.push(format!("glslc wrote bad SPIR-V for {}: {e}", src.display())),
        }
    }
    if errors.is_empty() {
        Ok(shaders)
    } else {
        errors.sort();
        errors.dedup();
        Err(Error::Input(errors.join("\n")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_build_leaves_the_shaders_as_they_were() {
        // The parity test's shader: no unit test of the library builds it.
        let path = "tests/illumination_parity.comp";
        let embedded = spirv(path).unwrap();
        let broken = HashMap::from([(path.to_string(), vec![7u32; 4])]);
        let built: Result<()> = try_overrides(broken, || {
            assert_eq!(
                spirv(path).unwrap(),
                vec![7u32; 4],
                "the build sees the new shaders"
            );
            Err(Error::Input("the pipelines failed".into()))
        });
        assert!(built.is_err());
        assert_eq!(
            spirv(path).unwrap(),
            embedded,
            "the failed reload is undone"
        );
    }
}
