//! `afrohair export`: the GPU-expanded strands read back as `.hair` and OBJ polylines, and
//! the braid and twist wisps, the scalp caps and the head as OBJ meshes.

use super::hair_file::HairModel;
use super::obj::{self, ObjMesh};
use crate::error::Result;
use crate::output::write_atomic;
use crate::render::{PreparedScene, Renderer};
use crate::shared::STRAND_POINTS;
use crate::style::Hair;
use glam::{Vec3, Vec4};
use std::path::{Path, PathBuf};

/// The strands of a read-back strand buffer as a `.hair` model, deleted ones (w < 0) left
/// out, each point's thickness its width scale (w) times `width`.
pub fn strands_of(points: &[Vec4], width: f32) -> HairModel {
    let kept = || {
        points
            .chunks_exact(STRAND_POINTS as usize)
            .filter(|s| s[0].w >= 0.0)
    };
    HairModel {
        strands: kept()
            .map(|s| s.iter().map(|p| p.truncate()).collect())
            .collect(),
        thickness: kept()
            .map(|s| s.iter().map(|p| p.w * width).collect())
            .collect(),
        default_thickness: width,
        ..Default::default()
    }
}

/// The cap of every braided layer that has one, as drawn: the scalp grid inside the layer's
/// region where the cap shader keeps it (mask ≥ 0.35).
pub fn cap_meshes(scene: &PreparedScene) -> Vec<ObjMesh> {
    use crate::model::braids::Layout;
    let head = &scene.head;
    scene
        .style
        .layers
        .iter()
        .filter(
            |l| matches!(&l.hair, Hair::Braids(b) if b.cap && !matches!(b.layout, Layout::Free(_))),
        )
        .map(|l| {
            let scalp = head.scalp.restricted(|uv| l.region.weight(uv));
            let grid = crate::model::curly::shell_mesh(
                &scalp,
                &crate::model::curly::CoilType::T4c.params(),
            );
            let kept = |k: u32| grid.vertices[k as usize].position[3] >= 0.35;
            ObjMesh {
                positions: grid
                    .vertices
                    .iter()
                    .map(|v| Vec3::from_slice(&v.position[..3]))
                    .collect(),
                normals: grid
                    .vertices
                    .iter()
                    .map(|v| Vec3::from_slice(&v.normal[..3]).normalize_or(Vec3::Y))
                    .collect(),
                texcoords: grid
                    .texcoords
                    .iter()
                    .map(|t| glam::Vec2::new(t.st[2], t.st[3]))
                    .collect(),
                indices: grid
                    .indices
                    .chunks_exact(3)
                    .filter(|t| t.iter().all(|&k| kept(k)))
                    .flatten()
                    .copied()
                    .collect(),
            }
        })
        .filter(|m| !m.indices.is_empty())
        .collect()
}

/// Writes every export of `scene` into `dir` (created if missing), each file atomically;
/// returns what was written, with a description.
// Long: the files written one after another, a few lines each, so the list of what
// `export` writes reads in one place.
pub fn export(
    renderer: &Renderer,
    scene: &PreparedScene,
    dir: &Path,
) -> Result<Vec<(PathBuf, String)>> {
    crate::output::create_dir(dir)?;
    let mut written = Vec::new();
    let mut write = |name: &str, bytes: &[u8], what: String| -> Result<()> {
        let path = dir.join(name);
        write_atomic(&path, bytes)?;
        written.push((path, what));
        Ok(())
    };
    let width = scene.style.straight().map_or(0.0006, |h| h.width);
    let mut model = strands_of(&renderer.expand_and_read(scene)?, width);
    let coil_width = scene.style.curly().map_or(0.0, |c| c.thickness / 1000.0);
    let coils = strands_of(&renderer.coils_and_read(scene)?, coil_width);
    model.strands.extend(coils.strands);
    model.thickness.extend(coils.thickness);
    if !model.strands.is_empty() {
        model.default_color = scene.style.look.hair_color;
        model.info = format!(
            "afrohair {} '{}', metres, +y up",
            env!("CARGO_PKG_VERSION"),
            scene.style.name
        );
        let n = model.strands.len();
        write(
            "strands.hair",
            &model.to_bytes()?,
            format!("{n} strands, .hair"),
        )?;
        write(
            "strands.obj",
            obj::polylines("strands", &model.strands).as_bytes(),
            format!("{n} strands, OBJ polylines"),
        )?;
    }
    if let Some((vertices, indices)) = renderer.braid_mesh(scene)? {
        let mesh = ObjMesh {
            positions: vertices
                .iter()
                .map(|v| Vec3::new(v[0], v[1], v[2]))
                .collect(),
            normals: vertices
                .iter()
                .map(|v| Vec3::new(v[4], v[5], v[6]).normalize_or(Vec3::Y))
                .collect(),
            // The last ring of every wisp closes no quad: its triangles are degenerate.
            texcoords: Vec::new(),
            indices: indices
                .chunks_exact(3)
                .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
                .flatten()
                .copied()
                .collect(),
        };
        let t = mesh.indices.len() / 3;
        write(
            "braids.obj",
            obj::meshes(&[("braids", &mesh)]).as_bytes(),
            format!("{t} braid and twist triangles, OBJ"),
        )?;
    }
    let caps = cap_meshes(scene);
    if !caps.is_empty() {
        let names: Vec<String> = (0..caps.len()).map(|i| format!("cap{i}")).collect();
        let list: Vec<(&str, &ObjMesh)> = names.iter().map(String::as_str).zip(&caps).collect();
        let t: usize = caps.iter().map(|m| m.indices.len() / 3).sum();
        write(
            "cap.obj",
            obj::meshes(&list).as_bytes(),
            format!("{t} scalp cap triangles, OBJ"),
        )?;
    }
    let m = &scene.head.mesh;
    // Texture coordinates are scalp coordinates (u, v), so a scalp mask can be painted
    // over them and brought back with `[head] scalp_mask`; points off the scalp map lie
    // outside the unit square.
    let centre = scene.head.head.scalp_center();
    let head = ObjMesh {
        positions: m.positions.clone(),
        normals: m.normals.clone(),
        texcoords: m
            .positions
            .iter()
            .map(|&p| {
                crate::model::scalp::coordinates(p - centre).unwrap_or(glam::Vec2::splat(-1.0))
            })
            .collect(),
        indices: m.indices.clone(),
    };
    write(
        "head.obj",
        obj::meshes(&[("head", &head)]).as_bytes(),
        format!("{} head triangles, OBJ", head.indices.len() / 3),
    )?;
    Ok(written)
}
