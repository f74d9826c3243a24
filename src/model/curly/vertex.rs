//! One vertex of the shell and fin meshes, its surface normal coded in two numbers, and its
//! tile coordinates.

use glam::{Vec2, Vec3};

/// One vertex of the shell and fin meshes (64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ShellVertex {
    /// Scalp position, w = hairline mask.
    pub position: [f32; 4],
    /// Offset direction (the way the hair grows), w = local hair height in metres.
    pub normal: [f32; 4],
    /// Tangent along +u (xyz); w = how far up the fin this vertex is (0 or 1), plus 2 on
    /// fins that run along v, plus 4 on the hairline's skirt, whose xyz is then the normal
    /// of its plane.
    pub tangent: [f32; 4],
    /// The shells' surface normal, octahedral-coded: at the scalp (xy) and at the outer
    /// shell (zw). It differs from the offset direction where hair leans or droops, or its
    /// height changes; facing (opacity, fins, culling) follows the surface.
    pub surface: [f32; 4],
}

/// A unit vector in two numbers (octahedral mapping), as `oct_decode` in
/// glsl/curly/shells/shell_common.glsl reads it.
pub fn oct_encode(n: Vec3) -> Vec2 {
    let p = Vec2::new(n.x, n.y) / (n.x.abs() + n.y.abs() + n.z.abs()).max(1e-12);
    if n.z >= 0.0 {
        p
    } else {
        (Vec2::ONE - Vec2::new(p.y.abs(), p.x.abs())) * Vec2::new(sign(p.x), sign(p.y))
    }
}

/// The inverse of [`oct_encode`].
pub fn oct_decode(e: Vec2) -> Vec3 {
    let z = 1.0 - e.x.abs() - e.y.abs();
    let t = (-z).max(0.0);
    Vec3::new(e.x - t * sign(e.x), e.y - t * sign(e.y), z).normalize()
}

fn sign(x: f32) -> f32 {
    if x >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// The height fraction of a fin's foot where the hair is `height_m` tall: FIN_DEPTH_M
/// under the outer shell (`fins.frag` drops every fragment deeper), or the scalp.
pub fn fin_foot(height_m: f32) -> f32 {
    (1.0 - crate::shared::FIN_DEPTH_M / height_m.max(1e-9)).max(0.0)
}

impl ShellVertex {
    /// A fin vertex's point (its fin's foot, or its top) and the shells' surface normal
    /// there, as `fins.vert` computes them.
    pub fn fin_corner(&self) -> (Vec3, Vec3) {
        self.at(self.tangent[3] % 2.0)
    }

    /// Whether this fin vertex is on the hairline's skirt (tangent.w 4 or 5), which shows
    /// whenever it is seen broadside, at its full height.
    pub fn is_skirt(&self) -> bool {
        self.tangent[3] > 3.5
    }

    /// The point `frac` of the way up the hair here (0 the scalp, 1 the outer shell) and
    /// the shell surface's normal there, as `shells.vert` computes them.
    pub fn at(&self, frac: f32) -> (Vec3, Vec3) {
        let p = Vec3::from_slice(&self.position[..3]);
        let d = Vec3::from_slice(&self.normal[..3]);
        let scalp = oct_decode(Vec2::new(self.surface[0], self.surface[1]));
        let top = oct_decode(Vec2::new(self.surface[2], self.surface[3]));
        (
            p + d * (self.normal[3] * frac),
            scalp.lerp(top, frac).normalize_or(d),
        )
    }
}

/// Texture coordinates in tiles, appended per vertex (16 bytes, second stream).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ShellTexcoord {
    /// Tile coordinates (s, t), then scalp coordinates (u, v).
    pub st: [f32; 4],
}
