//! USD text (`.usda`): each layer an `Xform` holding its strands as one `BasisCurves` prim
//! (linear, with per-point widths) and its meshes; `UsdPreviewSurface` materials under
//! `Looks`; the shells' textures as PNG files beside it. Units are metres, +y up, as in
//! every afrohair export.

use super::scene::{ExportScene, Material, Part};
use crate::error::Result;
use std::fmt::Write;

/// A `.usda` file and the texture files it refers to (relative paths, PNG bytes).
pub struct UsdExport {
    /// The layer's text.
    pub text: String,
    /// Files to write beside it.
    pub textures: Vec<(String, Vec<u8>)>,
}

/// A valid, unique USD prim name for `name` among `taken`.
fn prim_name(name: &str, taken: &mut Vec<String>) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    let mut unique = s.clone();
    let mut k = 1;
    while taken.contains(&unique) {
        k += 1;
        unique = format!("{s}_{k}");
    }
    taken.push(unique.clone());
    unique
}

/// `[a, b, c]` of `items`, each written by `f`.
fn list<T>(
    out: &mut String,
    items: impl IntoIterator<Item = T>,
    mut f: impl FnMut(&mut String, T),
) {
    out.push('[');
    for (i, item) in items.into_iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        f(out, item);
    }
    out.push(']');
}

fn vec3(out: &mut String, p: glam::Vec3) {
    let _ = write!(out, "({:.6}, {:.6}, {:.6})", p.x, p.y, p.z);
}

/// The `.usda` of `scene`.
pub fn usda(scene: &ExportScene) -> Result<UsdExport> {
    let mut out = String::new();
    let mut textures = Vec::new();
    let _ = writeln!(
        out,
        "#usda 1.0\n(\n    defaultPrim = \"afrohair\"\n    metersPerUnit = 1\n    upAxis = \"Y\"\n    doc = \"afrohair {} '{}'\"\n)\n",
        env!("CARGO_PKG_VERSION"),
        scene.name.replace('"', "'")
    );
    out.push_str("def Xform \"afrohair\" (\n    kind = \"component\"\n)\n{\n");
    let (looks, hair) = looks(&mut out, scene, &mut textures)?;
    let look = |name: &str| {
        let prim = &looks.iter().find(|(n, _)| n == name).expect("a material").1;
        format!("</afrohair/Looks/{prim}>")
    };
    let mut top: Vec<String> = vec!["Looks".into()];
    for layer in &layer_order(scene) {
        let indent = if layer.is_empty() { "    " } else { "        " };
        let mut taken = Vec::new();
        if !layer.is_empty() {
            let prim = prim_name(layer, &mut top);
            top.push(prim.clone());
            let _ = writeln!(out, "    def Xform \"{prim}\"\n    {{");
        }
        for g in scene.strands.iter().filter(|g| g.layer == *layer) {
            let prim = prim_name(g.what, &mut taken);
            curves(&mut out, indent, &prim, &g.model, &look(&hair));
        }
        for p in &scene.parts {
            if p.name.split_once('/').map_or("", |(l, _)| l) != layer {
                continue;
            }
            let what = p.name.split_once('/').map_or(p.name.as_str(), |(_, w)| w);
            let taken_ref = if layer.is_empty() {
                &mut top
            } else {
                &mut taken
            };
            let prim = prim_name(what, taken_ref);
            mesh(&mut out, indent, &prim, p, &look(&p.material.name));
        }
        if !layer.is_empty() {
            out.push_str("    }\n");
        }
    }
    out.push_str("}\n");
    Ok(UsdExport {
        text: out,
        textures,
    })
}

/// The `Looks` scope: one material per name, the strands' own among them. Gives each
/// material's name with its prim, and the strands' material's name.
fn looks(
    out: &mut String,
    scene: &ExportScene,
    textures: &mut Vec<(String, Vec<u8>)>,
) -> Result<(Vec<(String, String)>, String)> {
    out.push_str("    def Scope \"Looks\"\n    {\n");
    let mut names: Vec<String> = Vec::new();
    let mut looks: Vec<(String, String)> = Vec::new();
    let hair = Material {
        name: "hair strands".into(),
        base_color: scene
            .strands
            .first()
            .map_or([0.0; 4], |g| g.model.default_color.extend(1.0).to_array()),
        metallic: 0.0,
        roughness: 0.45,
        texture: None,
        blend: false,
    };
    let materials = scene
        .parts
        .iter()
        .map(|p| &p.material)
        .chain((!scene.strands.is_empty()).then_some(&hair));
    for m in materials {
        if looks.iter().any(|(n, _)| *n == m.name) {
            continue;
        }
        let prim = prim_name(&m.name, &mut names);
        material(out, &prim, m, textures)?;
        looks.push((m.name.clone(), prim));
    }
    out.push_str("    }\n");
    Ok((looks, hair.name))
}

/// The layers in order of first appearance; the head and other unlayered parts (layer
/// `""`) at the top.
fn layer_order(scene: &ExportScene) -> Vec<String> {
    let mut order: Vec<String> = Vec::new();
    let parts = scene
        .parts
        .iter()
        .map(|p| p.name.split_once('/').map_or("", |(l, _)| l));
    for layer in parts.chain(scene.strands.iter().map(|g| g.layer.as_str())) {
        if !order.iter().any(|o| o == layer) {
            order.push(layer.to_string());
        }
    }
    order
}

/// A `UsdPreviewSurface` material; a textured one reads its PNG (written beside the file)
/// for colour and opacity through the mesh's `st`.
fn material(
    out: &mut String,
    prim: &str,
    m: &Material,
    textures: &mut Vec<(String, Vec<u8>)>,
) -> Result<()> {
    let [r, g, b, a] = m.base_color;
    let path = format!("/afrohair/Looks/{prim}");
    let _ = writeln!(
        out,
        "        def Material \"{prim}\"\n        {{\n            token outputs:surface.connect = <{path}/Surface.outputs:surface>\n            def Shader \"Surface\"\n            {{\n                uniform token info:id = \"UsdPreviewSurface\"\n                float inputs:metallic = {}\n                float inputs:roughness = {}",
        m.metallic, m.roughness
    );
    match &m.texture {
        None => {
            let _ = writeln!(
                out,
                "                color3f inputs:diffuseColor = ({r:.5}, {g:.5}, {b:.5})\n                float inputs:opacity = {a}"
            );
        }
        Some(t) => {
            let file = format!("textures/{prim}.png");
            let mut png = Vec::new();
            image::DynamicImage::ImageRgba8(t.clone())
                .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
                .map_err(|e| crate::error::Error::Input(format!("USD export: a texture: {e}")))?;
            textures.push((file.clone(), png));
            let _ = writeln!(
                out,
                "                color3f inputs:diffuseColor = ({r:.5}, {g:.5}, {b:.5})\n                float inputs:opacity.connect = <{path}/Texture.outputs:a>\n                float inputs:opacityThreshold = 0"
            );
            let _ = writeln!(
                out,
                "                token outputs:surface\n            }}\n            def Shader \"Texture\"\n            {{\n                uniform token info:id = \"UsdUVTexture\"\n                asset inputs:file = @{file}@\n                float2 inputs:st.connect = <{path}/St.outputs:result>\n                token inputs:wrapS = \"repeat\"\n                token inputs:wrapT = \"repeat\"\n                float outputs:a\n            }}\n            def Shader \"St\"\n            {{\n                uniform token info:id = \"UsdPrimvarReader_float2\"\n                string inputs:varname = \"st\"\n                float2 outputs:result\n            }}\n        }}"
            );
            return Ok(());
        }
    }
    out.push_str("                token outputs:surface\n            }\n        }\n");
    Ok(())
}

/// One layer's strands as linear `BasisCurves`, widths per point.
fn curves(
    out: &mut String,
    indent: &str,
    prim: &str,
    m: &crate::model::hair_file::HairModel,
    look: &str,
) {
    let _ = writeln!(
        out,
        "{indent}def BasisCurves \"{prim}\" (\n{indent}    prepend apiSchemas = [\"MaterialBindingAPI\"]\n{indent})\n{indent}{{\n{indent}    uniform token type = \"linear\"\n{indent}    uniform token wrap = \"nonperiodic\""
    );
    let _ = write!(out, "{indent}    int[] curveVertexCounts = ");
    list(out, &m.strands, |o, s| {
        let _ = write!(o, "{}", s.len());
    });
    let _ = write!(out, "\n{indent}    point3f[] points = ");
    list(out, m.strands.iter().flatten(), |o, p| vec3(o, *p));
    let _ = write!(out, "\n{indent}    float[] widths = ");
    let widths: Vec<f32> = match m.thickness.is_empty() {
        true => vec![m.default_thickness; m.point_count()],
        false => m.thickness.iter().flatten().copied().collect(),
    };
    list(out, widths, |o, w| {
        let _ = write!(o, "{w:.7}");
    });
    let _ = writeln!(
        out,
        " (\n{indent}        interpolation = \"vertex\"\n{indent}    )\n{indent}    rel material:binding = {look}\n{indent}}}"
    );
}

/// A triangle mesh with vertex normals (and `st` where it has texture coordinates).
fn mesh(out: &mut String, indent: &str, prim: &str, p: &Part, look: &str) {
    let m = &p.mesh;
    let _ = writeln!(
        out,
        "{indent}def Mesh \"{prim}\" (\n{indent}    prepend apiSchemas = [\"MaterialBindingAPI\"]\n{indent})\n{indent}{{\n{indent}    uniform token subdivisionScheme = \"none\"\n{indent}    uniform token orientation = \"rightHanded\""
    );
    let _ = write!(out, "{indent}    int[] faceVertexCounts = ");
    list(out, 0..m.indices.len() / 3, |o, _| o.push('3'));
    let _ = write!(out, "\n{indent}    int[] faceVertexIndices = ");
    list(out, &m.indices, |o, i| {
        let _ = write!(o, "{i}");
    });
    let _ = write!(out, "\n{indent}    point3f[] points = ");
    list(out, &m.positions, |o, p| vec3(o, *p));
    if m.normals.len() == m.positions.len() {
        let _ = write!(out, "\n{indent}    normal3f[] normals = ");
        list(out, &m.normals, |o, n| vec3(o, *n));
        let _ = write!(
            out,
            " (\n{indent}        interpolation = \"vertex\"\n{indent}    )"
        );
    }
    if p.material.texture.is_some() && m.texcoords.len() == m.positions.len() {
        let _ = write!(out, "\n{indent}    texCoord2f[] primvars:st = ");
        list(out, &m.texcoords, |o, t| {
            let _ = write!(o, "({:.6}, {:.6})", t.x, t.y);
        });
        let _ = write!(
            out,
            " (\n{indent}        interpolation = \"vertex\"\n{indent}    )"
        );
    }
    if p.colors.len() == m.positions.len() && p.material.texture.is_none() {
        let _ = write!(out, "\n{indent}    color3f[] primvars:displayColor = ");
        list(out, &p.colors, |o, c| {
            let _ = write!(o, "({:.4}, {:.4}, {:.4})", c[0], c[1], c[2]);
        });
        let _ = write!(
            out,
            " (\n{indent}        interpolation = \"vertex\"\n{indent}    )"
        );
    }
    let _ = writeln!(
        out,
        "\n{indent}    rel material:binding = {look}\n{indent}}}"
    );
}
