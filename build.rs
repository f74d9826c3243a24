//! Compiles every shader stage under `glsl/` to SPIR-V with shaderc and embeds it.
//!
//! Also turns the `#define` lines of `glsl/common/shared.glsl` into Rust constants, so the
//! values that Rust and GLSL share are typed once.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const STAGES: &[(&str, shaderc::ShaderKind)] = &[
    ("vert", shaderc::ShaderKind::Vertex),
    ("frag", shaderc::ShaderKind::Fragment),
    ("comp", shaderc::ShaderKind::Compute),
    ("geom", shaderc::ShaderKind::Geometry),
];

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let glsl = root.join("glsl");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    println!("cargo:rerun-if-changed=glsl");

    let mut files = Vec::new();
    walk(&glsl, &mut files);
    // The benchmark's floors are its own: without the `bench` feature the library holds
    // no benchmark code, shaders included.
    if std::env::var_os("CARGO_FEATURE_BENCH").is_none() {
        files.retain(|f| !f.starts_with(glsl.join("floors")));
    }
    files.sort();

    let compiler = shaderc::Compiler::new().expect("shaderc compiler could not start");
    let mut registry = String::from(
        "/// Every compiled shader, keyed by its path under `glsl/`.\n\
         pub static SHADERS: &[(&str, &[u8])] = &[\n",
    );
    let mut failed = false;
    for file in &files {
        println!("cargo:rerun-if-changed={}", file.display());
        let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
        let Some(&(_, kind)) = STAGES.iter().find(|(e, _)| *e == ext) else {
            continue;
        };
        let rel = file
            .strip_prefix(&glsl)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let source = std::fs::read_to_string(file).unwrap();
        let mut options = shaderc::CompileOptions::new().unwrap();
        options.set_target_env(
            shaderc::TargetEnv::Vulkan,
            shaderc::EnvVersion::Vulkan1_3 as u32,
        );
        options.set_optimization_level(shaderc::OptimizationLevel::Performance);
        options.set_generate_debug_info();
        let glsl_root = glsl.clone();
        options.set_include_callback(move |name, kind, from, _depth| {
            resolve_include(&glsl_root, name, kind, from)
        });
        match compiler.compile_into_spirv(&source, kind, &rel, "main", Some(&options)) {
            Ok(artifact) => {
                let spv = out.join(format!("{}.spv", rel.replace('/', "__")));
                std::fs::write(&spv, artifact.as_binary_u8()).unwrap();
                writeln!(
                    registry,
                    "    ({rel:?}, include_bytes!({:?})),",
                    spv.display()
                )
                .unwrap();
            }
            Err(e) => {
                // shaderc's message already reads "glsl-path:line: error: ...".
                eprintln!("shader compile error in glsl/{rel}:\n{e}");
                failed = true;
            }
        }
    }
    registry.push_str("];\n");
    if failed {
        eprintln!("one or more shaders in glsl/ failed to compile (see above)");
        std::process::exit(1);
    }
    std::fs::write(out.join("shaders.rs"), registry).unwrap();
    std::fs::write(
        out.join("shared_constants.rs"),
        shared_constants(&glsl.join("common/shared.glsl")),
    )
    .unwrap();
}

fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            walk(&path, files);
        } else {
            files.push(path);
        }
    }
}

/// `#include "x"` looks beside the including file first, then under `glsl/`.
fn resolve_include(
    glsl: &Path,
    name: &str,
    _kind: shaderc::IncludeType,
    from: &str,
) -> shaderc::IncludeCallbackResult {
    let beside = glsl.join(from).parent().map(|p| p.join(name));
    let candidates = beside.into_iter().chain(std::iter::once(glsl.join(name)));
    for path in candidates {
        if let Ok(content) = std::fs::read_to_string(&path) {
            let resolved = path
                .strip_prefix(glsl)
                .unwrap_or(&path)
                .to_string_lossy()
                .into_owned();
            return Ok(shaderc::ResolvedInclude {
                resolved_name: resolved,
                content,
            });
        }
    }
    Err(format!("cannot find include \"{name}\" (from {from})"))
}

/// `#define NAME 123` / `#define NAME 1.5` become `pub const NAME: u32 / f32`.
fn shared_constants(header: &Path) -> String {
    let text = std::fs::read_to_string(header).unwrap();
    let mut out = String::new();
    let mut doc = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if let Some(c) = line.strip_prefix("//") {
            doc.push(c.trim().to_string());
            continue;
        }
        let parts: Vec<&str> = line.split_whitespace().collect();
        if parts.len() >= 3 && parts[0] == "#define" {
            let (name, value) = (parts[1], parts[2].trim_end_matches('u'));
            let ty = if value.contains('.') { "f32" } else { "u32" };
            let comment = if doc.is_empty() {
                name.to_string()
            } else {
                doc.join(" ")
            };
            writeln!(out, "/// {comment}\npub const {name}: {ty} = {value};").unwrap();
        }
        doc.clear();
    }
    out
}
