//! What `afrohair export` hands the file writers: every mesh of a prepared style with its
//! material and the layer it belongs to, and every layer's strands, read back from the GPU
//! once and written in each format from here.

use super::obj::ObjMesh;
use crate::error::Result;
use crate::model::curly::ShellMesh;
use crate::model::hair_file::HairModel;
use crate::render::forms::BraidLayer;
use crate::render::scene::Hair;
use crate::render::{PreparedScene, Renderer};
use crate::shared::STRAND_POINTS;
use glam::{Vec2, Vec3, Vec4};

/// A material in the terms every format shares: glTF's metallic-roughness PBR, USD's
/// `UsdPreviewSurface`, Blender's Principled BSDF.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Unique in the export.
    pub name: String,
    /// Linear RGB and alpha.
    pub base_color: [f32; 4],
    /// 0 (dielectric) to 1 (metal).
    pub metallic: f32,
    /// 0 (mirror) to 1 (matte).
    pub roughness: f32,
    /// An RGBA texture that multiplies `base_color` (a shell's coil slice), if any.
    pub texture: Option<image::RgbaImage>,
    /// Whether alpha blends (shells) rather than being opaque.
    pub blend: bool,
}

impl Material {
    fn opaque(name: &str, rgb: Vec3, metallic: f32, roughness: f32) -> Material {
        Material {
            name: name.into(),
            base_color: rgb.extend(1.0).to_array(),
            metallic,
            roughness,
            texture: None,
            blend: false,
        }
    }
}

/// What a mesh of the export is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PartKind {
    /// The head (and bust).
    Head,
    /// A layer's braid and twist wisps.
    Braids,
    /// A braided layer's parted-hair scalp cap.
    Cap,
    /// Beads, cuffs or bands of one material.
    Accessory,
    /// One shell of curly hair.
    Shell,
}

/// One mesh of the export.
#[derive(Debug, Clone)]
pub struct Part {
    /// Node name: the layer, a slash, and what it is (`head`, `box braids/braids`).
    pub name: String,
    /// What it is.
    pub kind: PartKind,
    /// The triangles, with normals and, where the material has a texture, its coordinates.
    pub mesh: ObjMesh,
    /// Linear RGBA per vertex that multiplies the material (accessories' own colours, the
    /// shells' hairline mask in alpha); empty for none.
    pub colors: Vec<[f32; 4]>,
    /// Its material.
    pub material: Material,
}

/// One layer's strands.
#[derive(Debug, Clone)]
pub struct StrandGroup {
    /// The layer's name.
    pub layer: String,
    /// `strands`, or `strays` (frizz round curly hair's shells, fuzz on locs).
    pub what: &'static str,
    /// Its strands, with per-point thickness (m) and the hair colour.
    pub model: HairModel,
}

/// Everything one export writes.
#[derive(Debug, Clone)]
pub struct ExportScene {
    /// The style's name.
    pub name: String,
    /// Meshes, the head first.
    pub parts: Vec<Part>,
    /// Strands, layer by layer.
    pub strands: Vec<StrandGroup>,
}

impl ExportScene {
    /// Strands of every layer as one `.hair` model (the layers in order).
    pub fn all_strands(&self) -> HairModel {
        let mut all = HairModel::default();
        for g in &self.strands {
            all.strands.extend(g.model.strands.iter().cloned());
            all.thickness.extend(g.model.thickness.iter().cloned());
            all.default_thickness = g.model.default_thickness;
            all.default_color = g.model.default_color;
        }
        all
    }

    /// Triangles of all parts.
    pub fn triangles(&self) -> usize {
        self.parts.iter().map(|p| p.mesh.indices.len() / 3).sum()
    }
}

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
pub fn cap_meshes(scene: &PreparedScene) -> Vec<(usize, ObjMesh)> {
    use crate::model::braids::Layout;
    let head = &scene.head;
    scene
        .style
        .layers
        .iter()
        .enumerate()
        .filter(
            |(_, l)| matches!(&l.hair, Hair::Braids(b) if b.cap && !matches!(b.layout, Layout::Free(_))),
        )
        .map(|(i, l)| {
            let scalp = head.scalp.restricted(|uv| l.region.weight(uv));
            let grid = crate::model::curly::shell_mesh(
                &scalp,
                &crate::model::curly::CoilType::T4c.params(),
            );
            let kept = |k: u32| grid.vertices[k as usize].position[3] >= 0.35;
            let mesh = ObjMesh {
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
            };
            (i, mesh)
        })
        .filter(|(_, m)| !m.indices.is_empty())
        .collect()
}

/// Shells written per curly layer (at most), each as opaque as the shells it stands for:
/// the paper's count, enough for the volume to read in a renderer without our fins.
pub const EXPORT_SHELLS: u32 = 16;

/// Reads `scene` back from the GPU into meshes and strands; `step` is told what is being
/// done, for a progress bar.
pub fn gather(
    renderer: &Renderer,
    scene: &PreparedScene,
    step: &mut dyn FnMut(&str),
) -> Result<ExportScene> {
    let style = &scene.style;
    let look = &style.look;
    let hair = look.hair_color;
    let layer_name = |i: usize| style.layers[i].name.clone();
    let mut parts = vec![head_part(scene)];
    step("strands");
    let strands = strand_groups(renderer, scene)?;
    step("braids and twists");
    let hair_material = Material::opaque("hair", hair, 0.0, 0.45);
    for (i, (vertices, indices)) in renderer.braid_meshes(scene)? {
        parts.push(Part {
            name: format!("{}/braids", layer_name(i)),
            kind: PartKind::Braids,
            mesh: braid_mesh(&vertices, &indices),
            colors: Vec::new(),
            material: hair_material.clone(),
        });
    }
    step("caps and accessories");
    let scalp = look.skin_color.lerp(hair, look.scalp_tint.clamp(0.0, 1.0));
    for (i, mesh) in cap_meshes(scene) {
        parts.push(Part {
            name: format!("{}/cap", layer_name(i)),
            kind: PartKind::Cap,
            mesh,
            colors: Vec::new(),
            material: Material::opaque("scalp cap", scalp, 0.0, 0.6),
        });
    }
    for (i, layer) in scene.indexed_layers_of::<BraidLayer>() {
        parts.extend(accessory_parts(&layer_name(i), layer));
    }
    step("shells");
    parts.extend(shells_of(renderer, scene)?);
    Ok(ExportScene {
        name: style.name.clone(),
        parts,
        strands,
    })
}

/// Every layer's strands and stray hairs, read back, in the hair's colour.
fn strand_groups(renderer: &Renderer, scene: &PreparedScene) -> Result<Vec<StrandGroup>> {
    let style = &scene.style;
    let strands = renderer
        .strands_of_layers(scene)?
        .into_iter()
        .map(|s| (s, "strands"));
    let strays = renderer
        .strays_of_layers(scene)?
        .into_iter()
        .map(|s| (s, "strays"));
    let mut groups = Vec::new();
    for ((i, points, width), what) in strands.chain(strays) {
        let mut model = strands_of(&points, width);
        if model.strands.is_empty() && what == "strands" {
            continue;
        }
        model.default_color = style.look.hair_color;
        groups.push(StrandGroup {
            layer: style.layers[i].name.clone(),
            what,
            model,
        });
    }
    Ok(groups)
}

/// A braided layer's wisps as read back: positions, normals and the triangles that are not
/// degenerate (the last ring of every wisp closes no quad).
fn braid_mesh(vertices: &[[f32; 12]], indices: &[u32]) -> ObjMesh {
    ObjMesh {
        positions: vertices
            .iter()
            .map(|v| Vec3::new(v[0], v[1], v[2]))
            .collect(),
        normals: vertices
            .iter()
            .map(|v| Vec3::new(v[4], v[5], v[6]).normalize_or(Vec3::Y))
            .collect(),
        texcoords: Vec::new(),
        indices: indices
            .chunks_exact(3)
            .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            .flatten()
            .copied()
            .collect(),
    }
}

/// The first curly layer drawn as shells, as [`EXPORT_SHELLS`] meshes with their opacity.
fn shells_of(renderer: &Renderer, scene: &PreparedScene) -> Result<Vec<Part>> {
    let style = &scene.style;
    let Some(maps) = renderer.shell_maps(scene)? else {
        return Ok(Vec::new());
    };
    let curly = style
        .layers
        .iter()
        .enumerate()
        .find_map(|(i, l)| match &l.hair {
            Hair::Curly(c) if !c.explicit => Some((i, c)),
            _ => None,
        });
    let Some((i, c)) = curly else {
        return Ok(Vec::new());
    };
    let region = &style.layers[i].region;
    let scalp = scene.head.scalp.restricted(|uv| region.weight(uv));
    let mesh = crate::model::curly::shell_mesh(&scalp, c);
    let opacity: Vec<image::RgbaImage> = maps.into_iter().map(|(o, _)| o).collect();
    let name = &style.layers[i].name;
    Ok(shell_parts(name, &mesh, &opacity, style.look.hair_color))
}

/// The head, with scalp coordinates (u, v) as texture coordinates, so that a scalp mask
/// can be painted over them and brought back with `[head] scalp_mask`; points off the scalp
/// map lie outside the unit square.
fn head_part(scene: &PreparedScene) -> Part {
    let m = &scene.head.mesh;
    let centre = scene.head.head.scalp_center();
    let texcoords = m
        .positions
        .iter()
        .map(|&p| crate::model::scalp::coordinates(p - centre).unwrap_or(Vec2::splat(-1.0)))
        .collect();
    Part {
        name: "head".into(),
        kind: PartKind::Head,
        mesh: ObjMesh {
            positions: m.positions.clone(),
            normals: m.normals.clone(),
            texcoords,
            indices: m.indices.clone(),
        },
        colors: Vec::new(),
        material: Material::opaque("skin", scene.style.look.skin_color, 0.0, 0.55),
    }
}

/// A braided layer's accessories, one part per material (beads, metal, fabric) and
/// colour.
fn accessory_parts(layer: &str, b: &BraidLayer) -> Vec<Part> {
    use crate::shared::{ACCESSORY_BEAD, ACCESSORY_FABRIC, ACCESSORY_METAL};
    let m = &b.accessory_mesh;
    // Material and colour of the accessory a triangle belongs to.
    let key = |t: &[u32]| {
        let v = &m.vertices[t[0] as usize];
        (v[3] as u32, [v[8], v[9], v[10]].map(f32::to_bits))
    };
    let mut keys: Vec<(u32, [u32; 3])> = m.indices.chunks_exact(3).map(key).collect();
    keys.sort_unstable();
    keys.dedup();
    keys.into_iter()
        .map(|(kind, rgb_bits)| {
            let (what, metallic, roughness) = match kind {
                ACCESSORY_METAL => ("metal", 1.0, 0.3),
                ACCESSORY_FABRIC => ("fabric", 0.0, 0.9),
                ACCESSORY_BEAD => ("beads", 0.0, 0.2),
                _ => ("accessory", 0.0, 0.5),
            };
            // Only the vertices these triangles use, renumbered.
            let mut remap = vec![u32::MAX; m.vertices.len()];
            let mut used = Vec::new();
            let indices = m
                .indices
                .chunks_exact(3)
                .filter(|t| key(t) == (kind, rgb_bits))
                .flatten()
                .map(|&k| {
                    if remap[k as usize] == u32::MAX {
                        remap[k as usize] = used.len() as u32;
                        used.push(m.vertices[k as usize]);
                    }
                    remap[k as usize]
                })
                .collect();
            let rgb = Vec3::from_array(rgb_bits.map(f32::from_bits));
            let srgb = rgb
                .to_array()
                .map(|c| (c.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0).round() as u8);
            let name = format!("{what} #{:02x}{:02x}{:02x}", srgb[0], srgb[1], srgb[2]);
            Part {
                name: format!("{layer}/{name}"),
                kind: PartKind::Accessory,
                mesh: ObjMesh {
                    positions: used.iter().map(|v| Vec3::new(v[0], v[1], v[2])).collect(),
                    normals: used
                        .iter()
                        .map(|v| Vec3::new(v[4], v[5], v[6]).normalize_or(Vec3::Y))
                        .collect(),
                    texcoords: Vec::new(),
                    indices,
                },
                colors: Vec::new(),
                material: Material::opaque(&name, rgb, metallic, roughness),
            }
        })
        .collect()
}

/// [`EXPORT_SHELLS`] of a curly layer's shells as meshes: the grid raised along each
/// vertex's growth direction, a texture per shell (the hair colour, with the coil slice's
/// opacity as alpha, raised to the shells it stands for), and the hairline mask as vertex
/// alpha. What the renderer adds beyond this (a second, rotated tile lookup, fins at the
/// silhouette, opacity by viewing angle, the self-shadowing ramp) needs its shaders.
/// A shell's opacity map, as opaque as the `per` shells one exported shell stands for.
fn standing_for(opacity: &image::RgbaImage, per: f32) -> image::RgbaImage {
    let mut texture = opacity.clone();
    for p in texture.pixels_mut() {
        let a = (p[0] as f32 / 255.0).min(0.999);
        let a = 1.0 - (1.0 - a).powf(per);
        *p = image::Rgba([255, 255, 255, (a * 255.0).round() as u8]);
    }
    texture
}

fn shell_parts(
    layer: &str,
    mesh: &ShellMesh,
    opacity: &[image::RgbaImage],
    hair: Vec3,
) -> Vec<Part> {
    let shells = opacity.len() as u32;
    let drawn = EXPORT_SHELLS.min(shells).max(1);
    let per = shells as f32 / drawn as f32;
    // Triangles whose corners are all outside the hairline show nothing.
    let shown = |k: u32| mesh.vertices[k as usize].position[3] > 0.0;
    let indices: Vec<u32> = mesh
        .indices
        .chunks_exact(3)
        .filter(|t| t.iter().any(|&k| shown(k)))
        .flatten()
        .copied()
        .collect();
    let cover = crate::model::curly::short_hair_cover;
    (0..drawn)
        .map(|i| {
            // As glsl/curly/shells/shells.vert picks instance i's shell.
            let top = ((((i + 1) as f32) * per).round() as u32).clamp(1, shells) - 1;
            let frac = (top + 1) as f32 / shells as f32;
            let positions = mesh
                .vertices
                .iter()
                .map(|v| {
                    let n = Vec3::from_slice(&v.normal[..3]);
                    Vec3::from_slice(&v.position[..3]) + n * (v.normal[3] * frac)
                })
                .collect();
            let normals = mesh
                .vertices
                .iter()
                .map(|v| Vec3::from_slice(&v.normal[..3]).normalize_or(Vec3::Y))
                .collect();
            let texcoords = mesh
                .texcoords
                .iter()
                .map(|t| Vec2::new(t.st[0], t.st[1]))
                .collect();
            let colors = mesh
                .vertices
                .iter()
                .map(|v| {
                    [
                        1.0,
                        1.0,
                        1.0,
                        v.position[3].clamp(0.0, 1.0) * cover(v.normal[3]),
                    ]
                })
                .collect();
            let texture = standing_for(&opacity[top as usize], per);
            Part {
                name: format!("{layer}/shell {:02}", i + 1),
                kind: PartKind::Shell,
                mesh: ObjMesh {
                    positions,
                    normals,
                    texcoords,
                    indices: indices.clone(),
                },
                colors,
                material: Material {
                    name: format!("shell {:02}", i + 1),
                    base_color: hair.extend(1.0).to_array(),
                    metallic: 0.0,
                    roughness: 0.45,
                    texture: Some(texture),
                    blend: true,
                },
            }
        })
        .collect()
}
