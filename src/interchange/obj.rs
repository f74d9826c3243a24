//! Wavefront OBJ text: line segments (`l a b` elements) for strands, triangle meshes with normals
//! for heads, caps and braid wisps. Units are metres; +y is up and +z the face.

use glam::Vec3;
use std::fmt::Write;

/// A triangle mesh to write.
#[derive(Debug, Clone, Default)]
pub struct ObjMesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit normals, one per position (or empty).
    pub normals: Vec<Vec3>,
    /// Texture coordinates, one per position (or empty).
    pub texcoords: Vec<glam::Vec2>,
    /// Triangle indices, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

/// The OBJ text of strands as line segments, one two-point `l a b` element per segment,
/// grouped as `name`: every OBJ reader takes these (Blender 3.4's keeps only the first two
/// points of a longer `l` polyline).
pub fn segments(name: &str, strands: &[Vec<Vec3>]) -> String {
    let points: usize = strands.iter().map(Vec::len).sum();
    let mut out = String::with_capacity(points * 52);
    let _ = writeln!(
        out,
        "# afrohair strands: {} strands, {points} points, as line segments (l a b)",
        strands.len()
    );
    let _ = writeln!(out, "o {name}");
    for p in strands.iter().flatten() {
        let _ = writeln!(out, "v {:.6} {:.6} {:.6}", p.x, p.y, p.z);
    }
    let mut first = 1usize;
    for s in strands {
        for k in 1..s.len() {
            let _ = writeln!(out, "l {} {}", first + k - 1, first + k);
        }
        first += s.len();
    }
    out
}

/// The OBJ text of `meshes`, each an object of its own name.
pub fn meshes(meshes: &[(&str, &ObjMesh)]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# afrohair meshes, metres, +y up, +z towards the face");
    let (mut base, mut base_n, mut base_t) = (1usize, 1usize, 1usize);
    for (name, m) in meshes {
        let _ = writeln!(out, "o {name}");
        for p in &m.positions {
            let _ = writeln!(out, "v {:.6} {:.6} {:.6}", p.x, p.y, p.z);
        }
        for t in &m.texcoords {
            let _ = writeln!(out, "vt {:.6} {:.6}", t.x, t.y);
        }
        for n in &m.normals {
            let _ = writeln!(out, "vn {:.5} {:.5} {:.5}", n.x, n.y, n.z);
        }
        let has_n = m.normals.len() == m.positions.len();
        let has_t = m.texcoords.len() == m.positions.len();
        let corner = |k: usize| match (has_t, has_n) {
            (true, true) => format!("{}/{}/{}", base + k, base_t + k, base_n + k),
            (false, true) => format!("{}//{}", base + k, base_n + k),
            (true, false) => format!("{}/{}", base + k, base_t + k),
            (false, false) => format!("{}", base + k),
        };
        for t in m.indices.chunks_exact(3) {
            let _ = writeln!(
                out,
                "f {} {} {}",
                corner(t[0] as usize),
                corner(t[1] as usize),
                corner(t[2] as usize)
            );
        }
        base += m.positions.len();
        base_n += m.normals.len();
        base_t += m.texcoords.len();
    }
    out
}
