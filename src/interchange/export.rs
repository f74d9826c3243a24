//! `afrohair export`: a prepared style's meshes and strands, read back from the GPU once
//! ([`gather`]) and written in each format asked for: glTF binary
//! for the meshes (the default), Cem Yuksel's `.hair` for the strands (always), USD
//! (strands as `BasisCurves`, meshes, materials) and OBJ (meshes, and strands as line
//! segments). docs/INTERCHANGE.md says which tool reads which.

use super::obj::{self, ObjMesh};
pub use super::scene::{cap_meshes, strands_of};
use super::scene::{gather, ExportScene, PartKind};
use crate::error::{Error, Result};
use crate::model::hair_file::HairModel;
use crate::output::write_atomic;
use crate::render::{PreparedScene, Renderer};
use std::path::{Path, PathBuf};

/// A file format `afrohair export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Format {
    /// glTF 2.0 binary: every mesh, with materials and node names by layer (`meshes.glb`).
    Glb,
    /// Cem Yuksel's `.hair`: every strand, with per-point thickness (`strands.hair`).
    Hair,
    /// USD text: strands as `BasisCurves` with widths, meshes and `UsdPreviewSurface`
    /// materials (`hair.usda`, shell textures in `textures/`).
    Usd,
    /// Wavefront OBJ: strands as two-point line segments (`strands.obj`), and the head,
    /// braids, caps and accessories (`head.obj`, `braids.obj`, `cap.obj`, `accessories.obj`).
    Obj,
}

impl Format {
    /// What `export` writes when no format is named.
    pub const DEFAULT: &'static [Format] = &[Format::Glb, Format::Hair];
    /// Every format.
    pub const ALL: &'static [Format] = &[Format::Glb, Format::Hair, Format::Usd, Format::Obj];
}

/// Writes `scene` into `dir` (created if missing) in `formats`, each file atomically;
/// `step` is told what is being done (for a progress bar). Returns what was written, with
/// a description.
pub fn export(
    renderer: &Renderer,
    scene: &PreparedScene,
    dir: &Path,
    formats: &[Format],
    step: &mut dyn FnMut(&str),
) -> Result<Vec<(PathBuf, String)>> {
    if formats.is_empty() {
        return Err(no_format());
    }
    let exported = gather(renderer, scene, step)?;
    write_files(&exported, dir, formats, step)
}

fn no_format() -> Error {
    Error::Input("export: no format to write".into())
}

/// Writes what [`gather`] read back into `dir` in `formats`, as [`export`] does.
pub fn write_files(
    exported: &ExportScene,
    dir: &Path,
    formats: &[Format],
    step: &mut dyn FnMut(&str),
) -> Result<Vec<(PathBuf, String)>> {
    if formats.is_empty() {
        return Err(no_format());
    }
    crate::output::create_dir(dir)?;
    let mut written = Vec::new();
    let mut write = |name: &str, bytes: &[u8], what: String| -> Result<()> {
        let path = dir.join(name);
        if let Some(parent) = path.parent() {
            crate::output::create_dir(parent)?;
        }
        write_atomic(&path, bytes)?;
        written.push((path, what));
        Ok(())
    };
    let strands = exported.all_strands();
    let n = strands.strands.len();
    let triangles = exported.triangles();
    for format in formats {
        match format {
            Format::Hair if n > 0 => {
                step("writing strands.hair");
                let mut model = strands.clone();
                model.info = format!(
                    "afrohair {} '{}', metres, +y up",
                    env!("CARGO_PKG_VERSION"),
                    exported.name
                );
                write(
                    "strands.hair",
                    &model.to_bytes()?,
                    format!("{n} strands, .hair"),
                )?;
            }
            Format::Hair => {}
            Format::Glb => {
                step("writing meshes.glb");
                let bytes = super::gltf::glb(exported)?;
                let what = format!(
                    "{} meshes, {triangles} triangles, glTF binary",
                    exported.parts.len()
                );
                write("meshes.glb", &bytes, what)?;
            }
            Format::Usd => {
                step("writing hair.usda");
                let usd = super::usd::usda(exported)?;
                for (name, png) in &usd.textures {
                    write(name, png, TEXTURE.into())?;
                }
                let what = format!("{n} curves, {} meshes, USD", exported.parts.len());
                write("hair.usda", usd.text.as_bytes(), what)?;
            }
            Format::Obj => {
                step("writing OBJ");
                write_obj(exported, &strands, &mut write)?;
            }
        }
    }
    // The textures are listed as one entry, their folder.
    let textures = written.iter().filter(|(_, w)| w == TEXTURE).count();
    written.retain(|(_, w)| w != TEXTURE);
    if textures > 0 {
        let what = format!("{textures} shell textures, PNG");
        written.push((dir.join("textures"), what));
    }
    Ok(written)
}

/// What a texture written beside `hair.usda` is, until they are listed together.
const TEXTURE: &str = "a shell texture";

/// Writes one file of the export: its name in the folder, its bytes, what it holds.
type WriteFile<'a> = dyn FnMut(&str, &[u8], String) -> Result<()> + 'a;

/// The OBJ files: strands as segments, then one file per kind of mesh (shells have no
/// OBJ: their per-shell opacity textures need glTF or USD).
fn write_obj(exported: &ExportScene, strands: &HairModel, write: &mut WriteFile) -> Result<()> {
    let n = strands.strands.len();
    if n > 0 {
        let what = format!("{n} strands, OBJ line segments");
        write(
            "strands.obj",
            obj::segments("strands", &strands.strands).as_bytes(),
            what,
        )?;
    }
    let files = [
        ("head.obj", PartKind::Head, "head"),
        ("braids.obj", PartKind::Braids, "braid and twist"),
        ("cap.obj", PartKind::Cap, "scalp cap"),
        ("accessories.obj", PartKind::Accessory, "accessory"),
    ];
    for (file, kind, what) in files {
        let parts: Vec<(&str, &ObjMesh)> = exported
            .parts
            .iter()
            .filter(|p| p.kind == kind)
            .map(|p| (p.name.as_str(), &p.mesh))
            .collect();
        if parts.is_empty() {
            continue;
        }
        let t: usize = parts.iter().map(|(_, m)| m.indices.len() / 3).sum();
        write(
            file,
            obj::meshes(&parts).as_bytes(),
            format!("{t} {what} triangles, OBJ"),
        )?;
    }
    Ok(())
}
