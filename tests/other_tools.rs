//! Exports read by other people's tools: every preset imported into headless Blender with
//! tools/blender/import_afrohair.py, and USD files opened and validated by usd-core
//! (tools/usd/check_usd.py). Each needs its tool (`tools/bootstrap --blender --usd`
//! installs both); without it the test says so and passes, unless
//! AFROHAIR_REQUIRE_TOOLS=1 (CI sets it), where a missing tool fails it.

mod common;

use afrohair::interchange::export::{write_files, Format};
use afrohair::interchange::scene::{gather, ExportScene};
use afrohair::render::Renderer;
use afrohair::style::{preset, presets::PRESETS};
use std::path::Path;
use std::process::Command;

/// A scratch directory, removed when the result is dropped.
fn tmp(name: &str) -> common::Scratch {
    common::Scratch::new(&format!("tools-{name}"), "")
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Whether `tool` runs; if not, fails under AFROHAIR_REQUIRE_TOOLS=1, else says why the
/// test passes without it.
fn have(tool: &str, probe: &mut Command) -> bool {
    let ok = probe.output().is_ok_and(|o| o.status.success());
    if !ok {
        let required = std::env::var("AFROHAIR_REQUIRE_TOOLS").is_ok_and(|v| v == "1");
        assert!(
            !required,
            "{tool} is missing (tools/bootstrap --blender --usd installs it)"
        );
        eprintln!("skipped: {tool} is not installed (tools/bootstrap --blender --usd)");
    }
    ok
}

/// Exports preset `name` in `formats` into `dir`; returns what was gathered.
fn export_preset(renderer: &Renderer, name: &str, dir: &Path, formats: &[Format]) -> ExportScene {
    let scene = renderer.prepare(&preset(name).unwrap()).unwrap();
    let gathered = gather(renderer, &scene, &mut |_| {}).unwrap();
    write_files(&gathered, dir, formats, &mut |_| {}).unwrap();
    gathered
}

fn json_of(out: &std::process::Output, what: &str) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{what} failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let start = text.find('{').expect("a JSON report");
    serde_json::from_str(&text[start..]).unwrap()
}

#[test]
fn every_preset_opens_in_headless_blender_with_the_right_counts() {
    if !have("blender", Command::new("blender").arg("--version")) {
        return;
    }
    let (gpu, renderer) = common::renderer();
    let script = root().join("tools/blender/import_afrohair.py");
    for p in PRESETS {
        let dir = tmp(&format!("blender-{}", p.name));
        let ex = export_preset(&renderer, p.name, &dir, Format::DEFAULT);
        let report = dir.join("report.json");
        let out = Command::new("blender")
            .args(["-b", "--factory-startup", "--python"])
            .arg(&script)
            .arg("--")
            .arg(&dir)
            .arg("--report")
            .arg(&report)
            .output()
            .unwrap();
        assert!(
            out.status.success() && report.exists(),
            "{}: Blender failed:\n{}",
            p.name,
            String::from_utf8_lossy(&out.stdout)
        );
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
        let strands = ex.all_strands();
        assert_eq!(r["curves"], strands.strands.len(), "{}: curves", p.name);
        assert_eq!(r["points"], strands.point_count(), "{}: points", p.name);
        let meshes = r["meshes"].as_object().unwrap();
        assert_eq!(
            meshes.len(),
            ex.parts.len(),
            "{}: meshes {meshes:?}",
            p.name
        );
        for part in &ex.parts {
            let t = part.mesh.indices.len() / 3;
            assert_eq!(meshes[&part.name], t, "{}: {} triangles", p.name, part.name);
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
    common::finish(&gpu, renderer);
}

#[test]
fn usd_exports_open_and_validate_in_usd_core() {
    if !have(
        "usd-core (python3 -m pip install usd-core)",
        Command::new("python3").args(["-c", "import pxr.Usd"]),
    ) {
        return;
    }
    let (gpu, renderer) = common::renderer();
    let check = root().join("tools/usd/check_usd.py");
    // Strands and a head; braids, a cap and accessories; shells with textures.
    for name in ["straight", "fulani-braids", "curly"] {
        let dir = tmp(&format!("usd-{name}"));
        let ex = export_preset(&renderer, name, &dir, &[Format::Usd]);
        let out = Command::new("python3")
            .arg(&check)
            .arg(dir.join("hair.usda"))
            .output()
            .unwrap();
        let r = json_of(&out, &format!("check_usd on {name}"));
        assert_eq!(r["up_axis"], "Y");
        assert_eq!(r["meters_per_unit"], 1.0);
        assert_eq!(
            r["issues"].as_array().unwrap().len(),
            0,
            "{name}: {}",
            r["issues"]
        );
        // Prims come back by path (sorted): compare the counts as sorted lists.
        let curves = r["curves"].as_object().unwrap();
        assert_eq!(
            curves.len(),
            ex.strands.len(),
            "{name}: one BasisCurves per strand layer"
        );
        for (path, c) in curves {
            assert_eq!(c["counted_points"], c["points"], "{path}");
            assert_eq!(c["widths"], c["points"], "{path}: a width per point");
            assert_eq!(c["type"], "linear");
            assert!(c["material"].is_string(), "{path} has a material");
        }
        let sorted = |mut v: Vec<(u64, u64)>| {
            v.sort_unstable();
            v
        };
        let got = sorted(
            curves
                .values()
                .map(|c| (c["curves"].as_u64().unwrap(), c["points"].as_u64().unwrap()))
                .collect(),
        );
        let want = sorted(
            ex.strands
                .iter()
                .map(|g| (g.model.strands.len() as u64, g.model.point_count() as u64))
                .collect(),
        );
        assert_eq!(got, want, "{name}: curves and points per layer");
        let meshes = r["meshes"].as_object().unwrap();
        for (path, m) in meshes {
            assert!(m["material"].is_string(), "{path} has a material");
        }
        let got = sorted(
            meshes
                .values()
                .map(|m| (m["faces"].as_u64().unwrap(), m["points"].as_u64().unwrap()))
                .collect(),
        );
        let want = sorted(
            ex.parts
                .iter()
                .map(|p| {
                    (
                        (p.mesh.indices.len() / 3) as u64,
                        p.mesh.positions.len() as u64,
                    )
                })
                .collect(),
        );
        assert_eq!(got, want, "{name}: faces and points per mesh");
        if name == "curly" {
            let textures = std::fs::read_dir(dir.join("textures")).unwrap().count();
            assert_eq!(textures as u32, afrohair::interchange::scene::EXPORT_SHELLS);
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
    common::finish(&gpu, renderer);
}
