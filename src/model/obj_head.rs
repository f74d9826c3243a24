//! A head brought in as a Wavefront OBJ (through `tobj`), with its scalp taken from a mask:
//! a greyscale image over the OBJ's texture coordinates (white where hair grows), or the
//! built-in hairline where there is none. Scalp coordinates are kept: the OBJ's surface is
//! rasterized into the scalp map by the direction of each point from the scalp centre, so
//! every form of hair grows on it as on the built-in head.

use super::head::{Head, Mesh};
use super::scalp::{coordinates, hairline_mask, Scalp, ScalpTexel};
use crate::error::{Error, Result};
use crate::shared::{SCALP_MAP_RES, SURFACE_CUT};
use glam::{Vec2, Vec3};
use std::path::PathBuf;

/// Where a head's OBJ comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ObjSource {
    /// A file.
    File(PathBuf),
    /// One of the heads built into afrohair.
    Builtin(super::heads::HeadChoice),
}

impl ObjSource {
    /// How messages name it: the path, or `built-in head 'female'`.
    pub fn name(&self) -> String {
        match self {
            ObjSource::File(p) => p.display().to_string(),
            ObjSource::Builtin(h) => {
                use crate::model::names::Named;
                format!("built-in head '{}'", h.name())
            }
        }
    }
}

/// Where the head's mesh comes from when it is not the procedural one.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadMesh {
    /// The OBJ.
    pub obj: ObjSource,
    /// Greyscale scalp mask over the OBJ's texture coordinates (white: hair grows).
    pub mask: Option<PathBuf>,
    /// Metres per OBJ unit.
    pub scale: f32,
    /// Moved by this after scaling, metres.
    pub offset: Vec3,
    /// The OBJ's up axis is +z, not +y.
    pub z_up: bool,
}

impl HeadMesh {
    /// The mesh of a built-in head: `None` for the procedural one, which has no mesh.
    pub fn builtin(choice: super::heads::HeadChoice) -> Option<HeadMesh> {
        choice.obj()?;
        Some(HeadMesh {
            obj: ObjSource::Builtin(choice),
            mask: None,
            scale: 1.0,
            offset: glam::Vec3::ZERO,
            z_up: false,
        })
    }
}

/// The imported head: its mesh, hair mask per vertex and scalp map.
pub fn load(h: &HeadMesh, head: Head) -> Result<(Mesh, Vec<f32>, Scalp)> {
    let read = |path: &PathBuf| {
        std::fs::read(path).map_err(|source| Error::Io {
            action: "read",
            path: path.clone(),
            source,
        })
    };
    let obj = match &h.obj {
        ObjSource::File(path) => std::borrow::Cow::Owned(read(path)?),
        ObjSource::Builtin(choice) => std::borrow::Cow::Borrowed(
            choice
                .obj()
                .ok_or_else(|| Error::Input("the procedural head has no mesh".into()))?,
        ),
    };
    let mask = h
        .mask
        .as_ref()
        .map(|m| read(m).map(|b| (m, b)))
        .transpose()?;
    let mask = mask
        .as_ref()
        .map(|(path, bytes)| (path.display().to_string(), bytes.as_slice()));
    parse(
        &obj,
        &h.obj.name(),
        mask.as_ref().map(|(o, b)| (o.as_str(), *b)),
        h,
        head,
    )
}

/// [`load`] from the bytes of the OBJ (named `origin` in messages) and of the mask image,
/// if any (with its name); `h` gives the placement. Bad bytes give an input error.
// Long: one arm per OBJ record kind, each with its own error message.
pub fn parse(
    obj: &[u8],
    origin: &str,
    mask: Option<(&str, &[u8])>,
    h: &HeadMesh,
    head: Head,
) -> Result<(Mesh, Vec<f32>, Scalp)> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    // Materials are not used: a head's look comes from the style.
    let (models, _) = tobj::load_obj_buf(&mut std::io::Cursor::new(obj), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| Error::Input(format!("{origin}: not a readable OBJ mesh: {e}")))?;
    let place = |p: Vec3| {
        let p = if h.z_up { super::z_up_to_y_up(p) } else { p };
        p * h.scale + h.offset
    };
    let turn = |n: Vec3| if h.z_up { super::z_up_to_y_up(n) } else { n };
    let mut mesh = Mesh::default();
    let mut texcoords = Vec::new();
    // The built-in heads code their scalp mask and surfaces in their vertex colours; an
    // OBJ of one's own keeps its colours to itself (they are likely paint, not masks).
    let coded = matches!(h.obj, ObjSource::Builtin(_));
    let mut colour_mask = Vec::new();
    let mut surface = Vec::new();
    let mut has_normals = true;
    for m in &models {
        let m = &m.mesh;
        let base = mesh.positions.len() as u32;
        let n = m.positions.len() / 3;
        for k in 0..n {
            let p = Vec3::from_slice(&m.positions[3 * k..3 * k + 3]);
            if !p.is_finite() {
                return Err(Error::Input(format!(
                    "{origin}: vertex {k} is not a finite number"
                )));
            }
            mesh.positions.push(place(p));
            texcoords.push(if m.texcoords.len() >= 2 * n {
                Some(Vec2::new(m.texcoords[2 * k], m.texcoords[2 * k + 1]))
            } else {
                None
            });
        }
        if coded && m.vertex_color.len() >= 3 * n {
            let c = &m.vertex_color;
            colour_mask.extend((0..n).map(|k| c[3 * k].clamp(0.0, 1.0)));
            // Green marks an eye (0.5), whose blue is (1 + cos θ) / 2 from the gaze, or the
            // bust's cut (1); on skin, blue is how much it is lip.
            surface.extend((0..n).map(|k| match c[3 * k + 1] {
                g if g > 0.75 => SURFACE_CUT,
                g if g > 0.25 => 2.0 + (2.0 * c[3 * k + 2] - 1.0).clamp(-1.0, 1.0),
                _ => -c[3 * k + 2].clamp(0.0, 1.0),
            }));
        } else {
            surface.extend(std::iter::repeat_n(0.0, n));
        }
        if m.normals.len() >= 3 * n {
            mesh.normals.extend((0..n).map(|k| {
                turn(Vec3::from_slice(&m.normals[3 * k..3 * k + 3])).normalize_or(Vec3::Y)
            }));
        } else {
            has_normals = false;
        }
        mesh.indices.extend(m.indices.iter().map(|&i| i + base));
    }
    if surface.iter().any(|&s| s != 0.0) {
        mesh.surface = surface;
    }
    if mesh.indices.is_empty() {
        return Err(Error::Input(format!("{origin}: the OBJ has no faces")));
    }
    if !has_normals {
        mesh.normals = vertex_normals(&mesh);
    }
    let centre = head.scalp_center();
    let mask = match mask {
        Some((name, bytes)) => {
            let img = image::load_from_memory(bytes)
                .map_err(|e| Error::Input(format!("{name}: not a readable image: {e}")))?
                .to_luma32f();
            let (w, hgt) = img.dimensions();
            texcoords
                .iter()
                .map(|t| {
                    let t = t.ok_or_else(|| {
                        Error::Input(format!(
                            "{origin}: a scalp mask needs texture coordinates (vt) on every vertex"
                        ))
                    })?;
                    // Outside the image there is no scalp (afrohair's own export puts
                    // the face and body there).
                    if !(0.0..=1.0).contains(&t.x) || !(0.0..=1.0).contains(&t.y) {
                        return Ok(0.0);
                    }
                    let x = (t.x * w as f32) as u32;
                    let y = ((1.0 - t.y) * hgt as f32) as u32;
                    Ok(img.get_pixel(x.min(w - 1), y.min(hgt - 1))[0].clamp(0.0, 1.0))
                })
                .collect::<Result<Vec<f32>>>()?
        }
        None if colour_mask.len() == mesh.positions.len() => colour_mask,
        None => mesh
            .positions
            .iter()
            .map(|&p| coordinates(p - centre).map_or(0.0, hairline_mask))
            .collect(),
    };
    let scalp = rasterize(&mesh, &mask, head)
        .ok_or_else(|| Error::Input(format!(
            "{origin}: the mesh does not surround the scalp centre ({:.3}, {:.3}, {:.3}) m; place the head as the built-in one (obj_scale, obj_offset_mm, obj_up)",
            centre.x, centre.y, centre.z
        )))?;
    Ok((mesh, mask, scalp))
}

/// Area-weighted vertex normals.
fn vertex_normals(mesh: &Mesh) -> Vec<Vec3> {
    let mut n = vec![Vec3::ZERO; mesh.positions.len()];
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.positions[i as usize]);
        let f = (b - a).cross(c - a);
        for &i in t {
            n[i as usize] += f;
        }
    }
    n.into_iter().map(|v| v.normalize_or(Vec3::Y)).collect()
}

/// The scalp map of a mesh: each triangle drawn into (u, v) by its points' directions from
/// the scalp centre, the outermost surface kept where several cover a texel, holes filled
/// from their neighbours. `None` when the mesh covers too little of the map.
// Long: the triangle loop and its edge functions share the map's indexing.
fn rasterize(mesh: &Mesh, mask: &[f32], head: Head) -> Option<Scalp> {
    let res = SCALP_MAP_RES as usize;
    let centre = head.scalp_center();
    let mut best = vec![f32::NEG_INFINITY; res * res];
    let mut map = vec![ScalpTexel::default(); res * res];
    let scale = (res - 1) as f32;
    for t in mesh.indices.chunks_exact(3) {
        let idx = [t[0], t[1], t[2]].map(|i| i as usize);
        let uv = idx.map(|i| coordinates(mesh.positions[i] - centre));
        let [Some(a), Some(b), Some(c)] = uv else {
            continue;
        };
        let (a, b, c) = (a * scale, b * scale, c * scale);
        let lo = a.min(b).min(c).floor().max(Vec2::ZERO);
        let hi = a.max(b).max(c).ceil().min(Vec2::splat(scale));
        // Triangles across the map's seam would smear over it.
        if (hi - lo).max_element() > 0.25 * scale {
            continue;
        }
        let area = (b - a).perp_dot(c - a);
        if area.abs() < 1e-12 {
            continue;
        }
        for j in lo.y as usize..=hi.y as usize {
            for i in lo.x as usize..=hi.x as usize {
                let p = Vec2::new(i as f32, j as f32);
                let w1 = (p - a).perp_dot(c - a) / area;
                let w2 = (b - a).perp_dot(p - a) / area;
                let w0 = 1.0 - w1 - w2;
                if w0 < -1e-4 || w1 < -1e-4 || w2 < -1e-4 {
                    continue;
                }
                let w = [w0, w1, w2];
                let pos: Vec3 = (0..3).map(|k| mesh.positions[idx[k]] * w[k]).sum();
                let d = pos.distance(centre);
                let k = j * res + i;
                if d > best[k] {
                    best[k] = d;
                    let n: Vec3 = (0..3).map(|k| mesh.normals[idx[k]] * w[k]).sum();
                    let n = n.normalize_or(Vec3::Y);
                    let m: f32 = (0..3).map(|k| mask[idx[k]] * w[k]).sum();
                    map[k] = ScalpTexel {
                        position_mask: [pos.x, pos.y, pos.z, m],
                        normal: [n.x, n.y, n.z, 0.0],
                    };
                }
            }
        }
    }
    let filled = best.iter().filter(|b| b.is_finite()).count();
    if filled < res * res / 4 {
        return None;
    }
    // Holes take the mean of their filled neighbours, with no hair.
    for _ in 0..res {
        let holes: Vec<usize> = (0..res * res).filter(|&k| !best[k].is_finite()).collect();
        if holes.is_empty() {
            break;
        }
        let mut updates = Vec::new();
        for k in holes {
            let (i, j) = ((k % res) as isize, (k / res) as isize);
            let mut sum = ScalpTexel::default();
            let mut n = 0.0;
            for (di, dj) in [(-1, 0), (1, 0), (0, -1), (0, 1)] {
                let (x, y) = (i + di, j + dj);
                if x < 0 || y < 0 || x >= res as isize || y >= res as isize {
                    continue;
                }
                let q = y as usize * res + x as usize;
                if best[q].is_finite() {
                    for c in 0..4 {
                        sum.position_mask[c] += map[q].position_mask[c];
                        sum.normal[c] += map[q].normal[c];
                    }
                    n += 1.0;
                }
            }
            if n > 0.0 {
                for c in 0..4 {
                    sum.position_mask[c] /= n;
                    sum.normal[c] /= n;
                }
                sum.position_mask[3] = 0.0;
                updates.push((k, sum));
            }
        }
        for (k, t) in updates {
            map[k] = t;
            best[k] = 0.0;
        }
    }
    Some(Scalp { head, map })
}
