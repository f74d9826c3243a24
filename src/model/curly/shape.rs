//! The shape of a curly cut: each point's hair height (the outer surface the shells stand
//! under, sloping to the skin at the hairline), how much of the scalp it covers, and the
//! direction shells stand out along.

use super::{CurlyParams, CurlyShape};
use crate::model::scalp::{Scalp, ScalpPoint};
use crate::model::smoothstep;
use crate::shared::SHORT_HAIR_M;
use glam::{Vec2, Vec3};

/// Grid resolution of the shell mesh over scalp coordinates.
pub const SHELL_GRID: usize = crate::shared::SHELL_GRID as usize;

/// Distance over the head from the hairline (m) at which a style reaches its full height.
pub const HAIRLINE_RAMP: f32 = 0.03;

/// Local hair height (m) of a shape at a scalp point `hairline_m` metres inside the hairline.
/// Near the hairline the hair is shorter, so a tall style slopes down to the skin instead of
/// ending in a wall or a step.
/// With a line-up the ramp is a few millimetres, a barber's crisp edge.
pub fn shape_height(params: &CurlyParams, scalp: &Scalp, uv: Vec2, hairline_m: f32) -> f32 {
    let ramp = if params.line_up {
        LINE_UP_RAMP
    } else {
        HAIRLINE_RAMP
    };
    let t = (hairline_m / ramp).clamp(0.0, 1.0);
    // A tall style's hair is long at the hairline too, combed out into the volume.
    let floor = match params.shape {
        // An afro is combed out from the very hairline over the ears and at the nape, so
        // its volume hangs down there instead of leaving a brim; around the face it rises
        // from the hairline.
        CurlyShape::Afro => 0.35 + 0.55 * side_of_head(&scalp.sample(uv)),
        _ => (0.2 + params.height / 200.0).min(0.6),
    };
    let edge = floor + (1.0 - floor) * t * t * (3.0 - 2.0 * t);
    edge * shape_profile(params.shape, params.height / 1000.0, scalp, uv)
}

/// Distance over the head from the hairline (m) over which a line-up reaches full height.
pub const LINE_UP_RAMP: f32 = 0.004;

/// How much of the scalp under curly hair at `uv` takes the hair's colour: 1 where the
/// hair is thick enough to hide it, falling to 0 where a fade takes it to the skin, as the
/// shells thin out (`short_hair_cover` in glsl/curly/shells/shell_common.glsl).
pub fn scalp_cover(params: &CurlyParams, scalp: &Scalp, uv: Vec2) -> f32 {
    if !params.shape.fades() {
        return 1.0;
    }
    let h = shape_profile(params.shape, params.height / 1000.0, scalp, uv);
    short_hair_cover(h)
}

/// How much of its full density curly hair `h` (m) tall shows: short hair is sparse, so a
/// fade shows a gradient to the skin (twin of `short_hair_cover` in
/// glsl/curly/shells/shell_common.glsl).
pub fn short_hair_cover(h: f32) -> f32 {
    smoothstep(0.125 * SHORT_HAIR_M, SHORT_HAIR_M, h)
}

/// The direction shells are offset along at a scalp point. The surface normal alone folds
/// the offset surface over the temples and behind the ears, where the head is concave;
/// leaning towards the ray from the cranium's centre keeps tall styles fold-free, because
/// the cranium is star-shaped about its centre.
/// Drooping hair (the sides and back of an afro) leans from a centre raised above the
/// cranium's and bends down more the lower it grows, so neighbouring directions spread
/// apart downwards and the offset stays fold-free; over the forehead it does neither, so
/// the front stands out over the face rather than down into it.
pub(super) fn shell_direction(
    p: &ScalpPoint,
    head: &crate::model::head::Head,
    height_m: f32,
    droop: f32,
) -> Vec3 {
    let s = head.scale;
    let side = side_of_head(p);
    let centre = head.cranium_center() + Vec3::Y * (0.05 * s * side * droop.min(1.0));
    let radial = (p.position - centre).normalize_or(p.normal);
    let lean = (height_m / 0.02).clamp(0.0, 1.0) * 0.7;
    let d = p.normal.lerp(radial, lean).normalize_or(p.normal);
    let below = smoothstep(-0.05 * s, 0.02 * s, centre.y - 0.05 * s - p.position.y);
    (d - Vec3::Y * (droop * below * side)).normalize_or(d)
}

/// 0 on scalp facing forwards (the forehead), 1 on the sides and back.
fn side_of_head(p: &ScalpPoint) -> f32 {
    1.0 - smoothstep(0.2, 0.75, p.normal.z)
}

/// Geodesic distance (m) of every grid point to the nearest bald one, by chamfer passes
/// over the grid with world-space edge lengths (the scalp's (u, v) is far from isometric).
pub(super) fn hairline_distance(points: &[ScalpPoint], n: usize) -> Vec<f32> {
    let at = |i: usize, j: usize| j * (n + 1) + i;
    let mut d: Vec<f32> = points
        .iter()
        .map(|p| if p.mask < 0.5 { 0.0 } else { f32::MAX })
        .collect();
    let relax = |d: &mut Vec<f32>, i: usize, j: usize, di: isize, dj: isize| {
        let (ni, nj) = (i as isize + di, j as isize + dj);
        if ni < 0 || nj < 0 || ni > n as isize || nj > n as isize {
            return;
        }
        let (a, b) = (at(i, j), at(ni as usize, nj as usize));
        let via = d[b] + points[a].position.distance(points[b].position);
        if via < d[a] {
            d[a] = via;
        }
    };
    for _ in 0..2 {
        for j in 0..=n {
            for i in 0..=n {
                for (di, dj) in [(-1, 0), (0, -1), (-1, -1), (1, -1)] {
                    relax(&mut d, i, j, di, dj);
                }
            }
        }
        for j in (0..=n).rev() {
            for i in (0..=n).rev() {
                for (di, dj) in [(1, 0), (0, 1), (1, 1), (-1, 1)] {
                    relax(&mut d, i, j, di, dj);
                }
            }
        }
    }
    d
}

/// Distance from `p` along unit `d` to where the ray leaves the ellipsoid (centre `c`,
/// `radii`); 0 where it misses.
fn exit_distance(p: Vec3, d: Vec3, c: Vec3, radii: Vec3) -> f32 {
    let (o, d) = ((p - c) / radii, d / radii);
    let (a, b, cc) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
    let disc = (b * b - 4.0 * a * cc).max(0.0);
    (-b + disc.sqrt()) / (2.0 * a)
}

/// Distance from `p` along unit `d` to where the ray leaves the vertical elliptic cylinder
/// (axis through `c`, `radii` in x and z) capped above at height `top`.
fn exit_block(p: Vec3, d: Vec3, c: Vec3, radii: Vec2, top: f32) -> f32 {
    let to_top = if d.y > 1e-4 {
        (top - p.y) / d.y
    } else {
        f32::MAX
    };
    let flat = |v: Vec3| Vec2::new(v.x, v.z) / radii;
    let (o, dd) = (flat(p - c), flat(d));
    let (a, b, cc) = (dd.dot(dd), 2.0 * o.dot(dd), o.dot(o) - 1.0);
    let to_side = if a > 1e-8 {
        (-b + (b * b - 4.0 * a * cc).max(0.0).sqrt()) / (2.0 * a)
    } else {
        f32::MAX
    };
    to_top.min(to_side).max(0.0)
}

/// A shape's hair height (m) at a scalp point, before the hairline ramp: the distance
/// along the shells' offset direction out to the shape's outer surface.
// Long: one arm per shape, each its outer surface in a few lines.
fn shape_profile(shape: CurlyShape, height_m: f32, scalp: &Scalp, uv: Vec2) -> f32 {
    let p = scalp.sample(uv);
    let s = scalp.head.scale;
    let cranium = scalp.head.cranium_center();
    // Measured along the direction the shells are offset in, so the outside is the surface.
    let d = shell_direction(&p, &scalp.head, height_m, shape.droop());
    let y = p.position.y - cranium.y;
    match shape {
        CurlyShape::Short => height_m,
        CurlyShape::Afro => {
            // An ellipsoid around the cranium, raised a little: round from every side,
            // over the ears and down to the nape.
            let c = cranium + Vec3::new(0.0, -0.005, -0.015) * s;
            let radii = Vec3::new(0.074, 0.086, 0.098) * s + Vec3::splat(height_m);
            exit_distance(p.position, d, c, radii).clamp(0.003, 1.5 * height_m)
        }
        CurlyShape::Tapered => {
            // The afro's round top, tapering from the temples down to 8 mm at the sides
            // and nape.
            let c = cranium + Vec3::new(0.0, 0.01, -0.01) * s;
            let radii = Vec3::new(0.074, 0.086, 0.098) * s + Vec3::splat(height_m);
            let round = exit_distance(p.position, d, c, radii).clamp(0.003, 1.5 * height_m);
            let taper = smoothstep(-0.03 * s, 0.055 * s, y);
            0.008_f32.min(round) + (round - 0.008).max(0.0) * taper
        }
        CurlyShape::HighTop => {
            // A block: a flat top `height` above the crown, sides standing straight up from
            // just outside the head, and below the temples a fade to the skin.
            let top = 0.088 * s + height_m;
            let block = exit_block(p.position, d, cranium, Vec2::new(0.088, 0.108) * s, top);
            let fade = smoothstep(-0.025 * s, 0.035 * s, y);
            0.0005 + (block.clamp(0.003, 1.5 * height_m) - 0.0005) * fade
        }
        CurlyShape::Puff | CurlyShape::Puffs => {
            // A ball (or one on each side) above the crown: the hair rises steeply from
            // where it is gathered and rounds off; away from it, it lies slicked down.
            let c = match shape {
                CurlyShape::Puff => cranium + Vec3::new(0.0, 0.03, -0.085) * s,
                _ => cranium + Vec3::new(0.072 * p.position.x.signum(), 0.055, -0.02) * s,
            };
            let r = 0.035 * s + height_m;
            exit_distance(p.position, d, c, Vec3::splat(r)).clamp(0.003, 2.0 * height_m)
        }
        CurlyShape::Fade => {
            // Full on top, through a gradient several centimetres tall down to half a
            // millimetre (the skin shows through: `scalp_cover`) at the sides and nape.
            0.0005 + (height_m - 0.0005) * smoothstep(-0.03 * s, 0.045 * s, y)
        }
    }
}
