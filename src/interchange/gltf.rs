//! glTF 2.0 binary (`.glb`): one JSON chunk and one binary chunk holding every mesh's
//! vertex arrays, indices and textures. glTF's frame is ours (metres, +y up, the asset
//! facing +z), so points go in as they are.

use super::scene::{ExportScene, Material, Part};
use crate::error::{Error, Result};
use serde_json::{json, Value};

/// `glTF` little-endian: the file's magic number.
const MAGIC: u32 = 0x4654_6C67;
/// Chunk types.
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;
/// Accessor component types and buffer-view targets (the glTF specification's numbers).
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// Sampler settings: linear, trilinear, repeat.
const LINEAR: u32 = 9729;
const LINEAR_MIPMAP_LINEAR: u32 = 9987;
const REPEAT: u32 = 10497;

/// Pads `bytes` with `fill` to a multiple of four: chunks and buffer views are 4-aligned.
fn pad4(bytes: &mut Vec<u8>, fill: u8) {
    while !bytes.len().is_multiple_of(4) {
        bytes.push(fill);
    }
}

/// The binary chunk and the JSON arrays that point into it.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    images: Vec<Value>,
    textures: Vec<Value>,
    materials: Vec<Value>,
    material_names: Vec<String>,
    meshes: Vec<Value>,
}

impl Builder {
    /// Appends `bytes` as a buffer view (4-byte aligned); returns its index.
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        pad4(&mut self.bin, 0);
        let mut v = json!({"buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len()});
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.bin.extend_from_slice(bytes);
        self.views.push(v);
        self.views.len() - 1
    }

    /// Float vectors of `n` components as an accessor; POSITION needs its bounds.
    fn floats(&mut self, data: &[f32], n: usize, bounds: bool) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(ARRAY_BUFFER));
        let kind = ["SCALAR", "VEC2", "VEC3", "VEC4"][n - 1];
        let mut a = json!({
            "bufferView": view, "componentType": FLOAT, "count": data.len() / n, "type": kind
        });
        if bounds {
            let (mut lo, mut hi) = (vec![f32::INFINITY; n], vec![f32::NEG_INFINITY; n]);
            for c in data.chunks_exact(n) {
                for k in 0..n {
                    lo[k] = lo[k].min(c[k]);
                    hi[k] = hi[k].max(c[k]);
                }
            }
            a["min"] = json!(lo);
            a["max"] = json!(hi);
        }
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    fn indices(&mut self, indices: &[u32]) -> usize {
        let bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(ELEMENT_ARRAY_BUFFER));
        self.accessors.push(json!({
            "bufferView": view, "componentType": UNSIGNED_INT, "count": indices.len(),
            "type": "SCALAR"
        }));
        self.accessors.len() - 1
    }

    /// The material's index, adding it (and its texture) the first time its name is seen.
    fn material(&mut self, m: &Material) -> Result<usize> {
        if let Some(i) = self.material_names.iter().position(|n| *n == m.name) {
            return Ok(i);
        }
        let mut pbr = json!({
            "baseColorFactor": m.base_color,
            "metallicFactor": m.metallic,
            "roughnessFactor": m.roughness,
        });
        if let Some(t) = &m.texture {
            let mut png = Vec::new();
            image::DynamicImage::ImageRgba8(t.clone())
                .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
                .map_err(|e| Error::Input(format!("glTF export: encoding a texture: {e}")))?;
            let view = self.view(&png, None);
            self.images
                .push(json!({"bufferView": view, "mimeType": "image/png"}));
            self.textures
                .push(json!({"sampler": 0, "source": self.images.len() - 1}));
            pbr["baseColorTexture"] = json!({"index": self.textures.len() - 1});
        }
        let mut mat = json!({"name": m.name, "pbrMetallicRoughness": pbr});
        if m.blend {
            mat["alphaMode"] = json!("BLEND");
            mat["doubleSided"] = json!(true);
        }
        self.materials.push(mat);
        self.material_names.push(m.name.clone());
        Ok(self.materials.len() - 1)
    }

    /// Adds `part` as a mesh of one triangle primitive; returns the mesh's index.
    fn mesh(&mut self, part: &Part) -> Result<usize> {
        let m = &part.mesh;
        let flat = |v: &[glam::Vec3]| v.iter().flat_map(|p| p.to_array()).collect::<Vec<_>>();
        let mut attributes = json!({"POSITION": self.floats(&flat(&m.positions), 3, true)});
        if m.normals.len() == m.positions.len() {
            attributes["NORMAL"] = json!(self.floats(&flat(&m.normals), 3, false));
        }
        if m.texcoords.len() == m.positions.len() {
            // glTF's texture v runs down the image.
            let uv: Vec<f32> = m.texcoords.iter().flat_map(|t| [t.x, 1.0 - t.y]).collect();
            attributes["TEXCOORD_0"] = json!(self.floats(&uv, 2, false));
        }
        if part.colors.len() == m.positions.len() {
            let c: Vec<f32> = part.colors.iter().flatten().copied().collect();
            attributes["COLOR_0"] = json!(self.floats(&c, 4, false));
        }
        let primitive = json!({
            "attributes": attributes,
            "indices": self.indices(&m.indices),
            "material": self.material(&part.material)?,
            "mode": 4,
        });
        self.meshes
            .push(json!({"name": part.name, "primitives": [primitive]}));
        Ok(self.meshes.len() - 1)
    }
}

/// The `.glb` bytes of every part of `scene`: a node per part, under a node per layer
/// (the head at the top), each mesh with its material.
pub fn glb(scene: &ExportScene) -> Result<Vec<u8>> {
    let mut b = Builder::default();
    let mut nodes: Vec<Value> = Vec::new();
    // Layer name → index of its node, in order of first appearance.
    let mut layers: Vec<(String, usize)> = Vec::new();
    let mut roots = Vec::new();
    for part in scene.parts.iter().filter(|p| !p.mesh.indices.is_empty()) {
        let mesh = b.mesh(part)?;
        let layer = part.name.split_once('/').map_or("", |(l, _)| l);
        nodes.push(json!({"name": part.name, "mesh": mesh}));
        let node = nodes.len() - 1;
        if layer.is_empty() {
            roots.push(node);
            continue;
        }
        let parent = match layers.iter().find(|(n, _)| n == layer) {
            Some(&(_, p)) => p,
            None => {
                nodes.push(json!({"name": layer, "children": []}));
                layers.push((layer.to_string(), nodes.len() - 1));
                roots.push(nodes.len() - 1);
                nodes.len() - 1
            }
        };
        nodes[parent]["children"]
            .as_array_mut()
            .expect("a layer node has children")
            .push(json!(node));
    }
    pad4(&mut b.bin, 0);
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": format!("afrohair {}", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"name": scene.name, "nodes": roots}],
        "nodes": nodes,
        "meshes": b.meshes,
        "materials": b.materials,
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": b.bin.len()}],
    });
    if !b.images.is_empty() {
        doc["images"] = json!(b.images);
        doc["textures"] = json!(b.textures);
        doc["samplers"] = json!([{
            "magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR, "wrapS": REPEAT, "wrapT": REPEAT
        }]);
    }
    let mut text = serde_json::to_vec(&doc)
        .map_err(|e| Error::Input(format!("glTF export: writing the JSON: {e}")))?;
    pad4(&mut text, b' ');
    let total = 12 + 8 + text.len() + 8 + b.bin.len();
    let total = u32::try_from(total).map_err(|_| {
        Error::Input(format!(
            "glTF export: {total} bytes is more than a .glb can hold (4 GiB); export fewer strands or wisps"
        ))
    })?;
    let mut out = Vec::with_capacity(total as usize);
    for v in [MAGIC, 2, total, text.len() as u32, CHUNK_JSON] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&text);
    for v in [b.bin.len() as u32, CHUNK_BIN] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&b.bin);
    Ok(out)
}
