//! Braids and twists (paper §3.3): the control curves' parameters, and the spines they
//! follow: cornrows drawn in scalp coordinates, box braids hanging from square parts, or
//! free spines. The GPU extrudes the wisps (`glsl/braid_extrude/extrude.comp`).

use super::body::Body;
use super::scalp::Scalp;
use glam::{Vec2, Vec3, Vec4};

/// Which control curve the wisps follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveKind {
    /// Eq. (2): x = r cos θ, y = r sin θ, z = kθ; two wisps, phase-shifted by π.
    Twist,
    /// Eq. (3): x = r cos θ, y = (r/f) sin 2θ, z = kθ; three wisps, by 2π/3.
    Braid,
}

/// How a braid ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndStyle {
    /// Narrowing to a point.
    Tapered,
    /// Blunt and capped.
    Sealed,
    /// The wisps fan out into loose hair.
    Loose,
}

/// The control curve and the wisps around it (lengths in metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveParams {
    /// Twist or braid.
    pub kind: CurveKind,
    /// Radius r of the control curve.
    pub r: f32,
    /// Tightness k (z = kθ): smaller is tighter.
    pub k: f32,
    /// Flattening f of eq. (3).
    pub f: f32,
    /// Number of wisps (2 for a twist, 3 for a braid).
    pub wisps: u32,
    /// Radius of each wisp.
    pub wisp_radius: f32,
    /// Where along the braid a tapered end begins (0..1).
    pub taper_start: f32,
    /// The end.
    pub end: EndStyle,
}

impl CurveParams {
    /// A three-wisp braid of about `width` metres across.
    pub fn braid(width: f32) -> CurveParams {
        CurveParams {
            kind: CurveKind::Braid,
            r: 0.3 * width,
            k: 0.12 * width,
            f: 2.0,
            wisps: 3,
            wisp_radius: 0.24 * width,
            taper_start: 0.9,
            end: EndStyle::Tapered,
        }
    }

    /// A two-wisp twist of about `width` metres across.
    pub fn twist(width: f32) -> CurveParams {
        CurveParams {
            kind: CurveKind::Twist,
            r: 0.25 * width,
            k: 0.16 * width,
            f: 1.0,
            wisps: 2,
            wisp_radius: 0.27 * width,
            taper_start: 0.92,
            end: EndStyle::Sealed,
        }
    }

    /// Distance along the braid for one full period of θ.
    pub fn period(&self) -> f32 {
        std::f32::consts::TAU * self.k
    }
}

/// Where the braids lie.
#[derive(Debug, Clone, PartialEq)]
pub enum Layout {
    /// Cornrows from the front hairline to the nape, on the scalp.
    Cornrows(Cornrows),
    /// Box braids or twists rooted in square parts, hanging under gravity.
    Hanging(Hanging),
    /// Bantu knots: a twist from each square part wound into a conical spiral on the scalp.
    Knots(Knots),
    /// Spines given point by point.
    Free(Vec<Vec<Vec3>>),
}

/// Bantu knots: each square part's twist coils round and up into a cone that sits on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knots {
    /// Parts along u.
    pub rows: u32,
    /// Parts along v.
    pub columns: u32,
    /// Radius of a knot's base on the scalp, metres.
    pub radius: f32,
    /// Turns of the spiral from the base to the top.
    pub turns: f32,
}

impl Default for Knots {
    fn default() -> Self {
        Knots {
            rows: 3,
            columns: 4,
            radius: 0.016,
            turns: 2.5,
        }
    }
}

/// The spine of a knot over scalp point `s`, its twist `thickness` metres across: out from
/// the part's centre to the base's rim, then round and up, each turn resting on the last,
/// narrowing to the top.
fn knot_spine(s: &super::scalp::ScalpPoint, k: &Knots, thickness: f32) -> Vec<Vec3> {
    let (n, tu, tv) = (s.normal, s.tangent_u, s.tangent_v);
    let base = s.position + n * (0.5 * thickness);
    let ring = |a: f32, r: f32, h: f32| base + n * h + (tu * a.cos() + tv * a.sin()) * r;
    let mut pts: Vec<Vec3> = (0..=4)
        .map(|i| ring(0.0, k.radius * i as f32 / 4.0, 0.0))
        .collect();
    // Each turn rises by about the twist's thickness and draws in by as much, so the
    // turns stack into a cone instead of a flat disc.
    let steps = (k.turns * 48.0).ceil() as usize;
    for i in 1..=steps {
        let t = i as f32 / steps as f32;
        let a = std::f32::consts::TAU * k.turns * t;
        let r = (k.radius - 0.6 * thickness * k.turns * t).max(0.25 * k.radius);
        pts.push(ring(a, r, 0.8 * thickness * k.turns * t));
    }
    pts
}

/// Cornrows from the front hairline to the nape, on the scalp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cornrows {
    /// Number of rows.
    pub rows: u32,
    /// Sideways wave of the rows, in v (0: straight back).
    pub wave: f32,
    /// Width grows from this fraction at the hairline to 1 (feed-in).
    pub feed_in: f32,
    /// Hanging tail after the nape, metres (0: none).
    pub tail: f32,
}

impl Default for Cornrows {
    fn default() -> Self {
        Cornrows {
            rows: 10,
            wave: 0.0,
            feed_in: 0.45,
            tail: 0.0,
        }
    }
}

/// Box braids or twists rooted in square parts, hanging under gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hanging {
    /// Parts along u.
    pub rows: u32,
    /// Parts along v.
    pub columns: u32,
    /// Length, metres.
    pub length: f32,
    /// Width at the root as a fraction of the full width, reached over [`FEED_IN_M`]: 1 is a
    /// box braid's knot, full width at the part; knotless braids start thin and are fed in.
    pub feed_in: f32,
    /// How far each braid's thickness strays from its width along it, as a fraction
    /// (locs swell and thin; braids and twists keep 0).
    pub swell: f32,
    /// Radius (m) of the helix each braid's spine winds along, a spring (finger coils);
    /// 0 hangs straight.
    pub spring: f32,
    /// Stray hairs per centimetre of braid standing out of its surface (locs' fuzz,
    /// thicker near the roots); 0 for none.
    pub fuzz: f32,
}

impl Default for Hanging {
    fn default() -> Self {
        Hanging {
            rows: 11,
            columns: 14,
            length: 0.3,
            feed_in: 1.0,
            swell: 0.0,
            spring: 0.0,
            fuzz: 0.0,
        }
    }
}

/// Length (m) over which a hanging braid's feed-in widens from the root to full width.
pub const FEED_IN_M: f32 = 0.04;

/// A hanging braid's width scale `arc` metres from its root: its feed-in, then its swell,
/// two slow waves with phases drawn for braid `id`.
pub fn hanging_width(h: &Hanging, id: u32, arc: f32) -> f32 {
    let feed = h.feed_in + (1.0 - h.feed_in) * smoothstep(0.0, FEED_IN_M, arc);
    let mut r = super::random::Rng::new(0x5e11, id);
    let (p1, p2) = (r.uniform(), r.uniform());
    let tau = std::f32::consts::TAU;
    let wave = 0.6 * (tau * (arc / 0.07 + p1)).sin() + 0.4 * (tau * (arc / 0.023 + p2)).sin();
    feed * (1.0 + h.swell * wave)
}

/// A braid's spine, as the GPU reads it.
#[derive(Debug, Clone, Default)]
pub struct Spine {
    /// Points: xyz, w = width scale.
    pub points: Vec<Vec4>,
    /// The first frame normal points along this (the scalp normal for cornrows).
    pub hint: Vec3,
}

fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// `axis` wound into a helix of `radius` around it, `pitch` metres a turn, starting at its
/// root (a spring, as finger coils are): the frame is carried along the axis without
/// twisting, so the turns stay even where it bends.
fn spring(axis: &[Vec3], radius: f32, pitch: f32) -> Vec<Vec3> {
    if axis.len() < 2 {
        return axis.to_vec();
    }
    let mut t = (axis[1] - axis[0]).normalize_or(Vec3::NEG_Y);
    let mut side = t.any_orthonormal_vector();
    let mut arc = 0.0;
    let mut out = Vec::with_capacity(axis.len());
    for (k, &p) in axis.iter().enumerate() {
        if k > 0 {
            arc += p.distance(axis[k - 1]);
            let next = (p - axis[k - 1]).normalize_or(t);
            // Parallel transport: turn the frame by the rotation taking t to next.
            side = glam::Quat::from_rotation_arc(t, next) * side;
            t = next;
        }
        // The first turn grows out from the root, so the coil leaves its part cleanly.
        let r = radius * smoothstep(0.0, 0.5 * pitch, arc);
        let a = std::f32::consts::TAU * arc / pitch;
        out.push(p + (side * a.cos() + t.cross(side) * a.sin()) * r);
    }
    out
}

/// A spine's points with their width scale, `width(arc)` at each point's arc length from
/// the first.
fn with_widths(points: &[Vec3], width: impl Fn(f32) -> f32) -> Vec<Vec4> {
    let mut arc = 0.0;
    points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            if k > 0 {
                arc += p.distance(points[k - 1]);
            }
            p.extend(width(arc))
        })
        .collect()
}

/// Resamples a polyline to points `step` apart (the extrusion walks it linearly).
fn resample(points: &[Vec3], step: f32) -> Vec<Vec3> {
    let mut out = vec![points[0]];
    let mut carry = 0.0;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = a.distance(b);
        let mut d = step - carry;
        while d <= len {
            out.push(a.lerp(b, d / len));
            d += step;
        }
        carry = len - (d - step);
    }
    if out
        .last()
        .is_some_and(|l| l.distance(*points.last().unwrap()) > 1e-5)
    {
        out.push(*points.last().unwrap());
    }
    out
}

/// Continues a spine downwards under gravity for `length` metres, keeping `margin` clear of
/// the head, neck and shoulders.
fn hang(
    head: &dyn Body,
    start: Vec3,
    mut dir: Vec3,
    length: f32,
    margin: f32,
    stiffness: f32,
) -> Vec<Vec3> {
    let step = 0.004;
    let n = (length / step).ceil() as usize;
    let mut pts = vec![start];
    for j in 1..=n {
        let t = j as f32 / n as f32;
        dir = (dir * stiffness + Vec3::NEG_Y * (1.0 - stiffness) * (0.3 + t)).normalize();
        let prev = pts[j - 1];
        let p = head.push_out(prev + dir * step, margin);
        dir = (p - prev).normalize_or(Vec3::NEG_Y);
        pts.push(prev + dir * step);
    }
    pts
}

/// Builds the spines of a layout. `raise` is how far the braid's axis sits off the scalp.
// Long: one arm per layout, each a short loop over its rows or parts.
pub fn spines(head: &dyn Body, scalp: &Scalp, layout: &Layout, curve: &CurveParams) -> Vec<Spine> {
    let raise = curve.r / curve.f.max(1.0) + curve.wisp_radius;
    match layout {
        Layout::Cornrows(Cornrows {
            rows,
            wave,
            feed_in,
            tail,
        }) => {
            let (v_lo, v_hi) = (0.16, 0.84);
            (0..*rows)
                .map(|i| {
                    let v0 = v_lo + (v_hi - v_lo) * (i as f32 + 0.5) / *rows as f32;
                    let mut pts = Vec::new();
                    let mut widths = Vec::new();
                    let steps = 120;
                    for j in 0..=steps {
                        let u = j as f32 / steps as f32;
                        let uv = Vec2::new(u, v0 + wave * (std::f32::consts::PI * u).sin());
                        let s = scalp.sample(uv);
                        if s.mask < 0.05 {
                            // A row runs from the hairline's soft edge to the nape; it never
                            // jumps a gap.
                            if pts.is_empty() {
                                continue;
                            }
                            break;
                        }
                        pts.push(s.position + s.normal * raise);
                        widths.push(u);
                    }
                    if pts.len() < 2 {
                        return Spine::default();
                    }
                    let first_u = widths[0];
                    let hint = scalp.sample(Vec2::new(first_u, v0)).normal;
                    let mut all = pts.clone();
                    if *tail > 0.0 {
                        let n = all.len();
                        let dir = (all[n - 1] - all[n - 2]).normalize();
                        all.extend(
                            hang(head, all[n - 1], dir, *tail, raise, 0.6)
                                .into_iter()
                                .skip(1),
                        );
                    }
                    let all = resample(&all, 0.002);
                    let total = all
                        .windows(2)
                        .map(|w| w[0].distance(w[1]))
                        .sum::<f32>()
                        .max(1e-6);
                    let points = with_widths(&all, |arc| {
                        feed_in + (1.0 - feed_in) * smoothstep(0.0, 0.35, arc / total)
                    });
                    Spine { points, hint }
                })
                .filter(|s| s.points.len() >= 2)
                .collect()
        }
        Layout::Hanging(hanging) => {
            let Hanging {
                rows,
                columns,
                length,
                ..
            } = hanging;
            let mut out = Vec::new();
            for i in 0..*rows {
                for j in 0..*columns {
                    let uv = Vec2::new(
                        (i as f32 + 0.5) / *rows as f32,
                        (j as f32 + 0.5) / *columns as f32,
                    );
                    let s = scalp.sample(uv);
                    if s.mask < 0.9 {
                        continue;
                    }
                    let root = s.position + s.normal * (0.5 * raise);
                    // Braids leave the part along the scalp, downhill and away from the
                    // face (back, and out to their own side), then hang: the front ones
                    // frame the face instead of falling over it.
                    let away = Vec3::new(1.0 - 2.0 * uv.y, 0.0, -1.0);
                    let tangent = |v: Vec3| v - s.normal * v.dot(s.normal);
                    let down = tangent(Vec3::NEG_Y).normalize_or(s.tangent_u)
                        + tangent(away).normalize_or_zero() * 0.8;
                    let start = (down.normalize_or(s.tangent_u) + s.normal * 0.25).normalize();
                    // Keep the whole braid, not just its axis, off the head and shoulders.
                    let clear = curve.r + curve.wisp_radius + 0.001;
                    // Over the forehead, downhill is the face: those braids are swept back
                    // and to their side over the scalp first, as they are worn, laid on it
                    // in scalp coordinates as cornrows are.
                    let front = 1.0 - smoothstep(0.12, 0.4, uv.x);
                    // Short ones end above the eyes: they stand on their parts.
                    let swept = front * 0.09 * smoothstep(0.08, 0.15, *length);
                    let mut pts = vec![root];
                    let (mut dir, mut laid) = (start, 0.0);
                    if swept > 0.005 {
                        // v = 0 is the left side: a left braid goes to lower v.
                        let side = if uv.y < 0.5 { -1.0 } else { 1.0 };
                        let way = Vec2::new(1.0, side * 0.6);
                        let mut at = uv;
                        // Bounded: near the domain's edge the scalp map clamps, and a
                        // step may stop advancing.
                        for _ in 0..64 {
                            if laid >= swept || !(0.0..=1.0).contains(&at.y) || at.x > 1.0 {
                                break;
                            }
                            let metres = (way * scalp.metres_per_uv(at)).length();
                            at += way * (0.004 / metres);
                            let q = scalp.sample(at);
                            let p = q.position + q.normal * clear;
                            laid += p.distance(*pts.last().unwrap());
                            pts.push(p);
                        }
                        let n = pts.len();
                        dir = (pts[n - 1] - pts[n - 2]).normalize_or(Vec3::NEG_Y);
                    }
                    let rest = *length - laid;
                    let tail = hang(
                        head,
                        *pts.last().unwrap(),
                        dir,
                        rest.max(0.004),
                        clear,
                        0.55,
                    );
                    pts.extend(tail.into_iter().skip(1));
                    let mut pts = resample(&pts, 0.003);
                    if hanging.spring > 0.0 {
                        pts = resample(&spring(&pts, hanging.spring, 1.4 * clear), 0.002);
                    }
                    let id = i * columns + j;
                    let points = with_widths(&pts, |arc| hanging_width(hanging, id, arc));
                    out.push(Spine {
                        points,
                        hint: s.tangent_v,
                    });
                }
            }
            out
        }
        Layout::Knots(k) => {
            let thickness = 2.0 * (curve.r + curve.wisp_radius);
            let mut out = Vec::new();
            for i in 0..k.rows {
                for j in 0..k.columns {
                    let uv = Vec2::new(
                        (i as f32 + 0.5) / k.rows as f32,
                        (j as f32 + 0.5) / k.columns as f32,
                    );
                    let s = scalp.sample(uv);
                    if s.mask < 0.9 {
                        continue;
                    }
                    let pts = resample(&knot_spine(&s, k, thickness), 0.002);
                    let n = pts.len();
                    // The twist's end tucks in at the top.
                    let points = pts
                        .iter()
                        .enumerate()
                        .map(|(m, p)| {
                            let t = m as f32 / (n - 1).max(1) as f32;
                            p.extend(1.0 - 0.35 * smoothstep(0.7, 1.0, t))
                        })
                        .collect();
                    out.push(Spine {
                        points,
                        hint: s.normal,
                    });
                }
            }
            out
        }
        Layout::Free(spines) => spines
            .iter()
            .filter(|s| s.len() >= 2)
            .map(|s| Spine {
                points: resample(s, 0.002)
                    .into_iter()
                    .map(|p| p.extend(1.0))
                    .collect(),
                hint: Vec3::Y,
            })
            .collect(),
    }
}

/// Samples along a spine: enough for `per_period` rings per period of the curve, so a
/// wisp stays round and its crossings smooth from close up to the whole head.
pub fn samples_for(spine: &Spine, curve: &CurveParams, per_period: f32) -> u32 {
    let len: f32 = spine
        .points
        .windows(2)
        .map(|w| w[0].truncate().distance(w[1].truncate()))
        .sum();
    // At most 8000: with BRAID_RING vertices each, llvmpipe's 65535-iteration loop limiter
    // would cut a longer wisp short.
    ((len / curve.period() * per_period).ceil() as u32).clamp(8, 8000)
}
