//! The spines braids follow, layout by layout: along cornrow rows over the scalp, hanging
//! from parts (straight, sprung, or gathered into a ponytail or bun), wound into knots, or
//! given; and whether they rest off the scalp.

use super::*;
use crate::model::body::Body;
use crate::model::head_lod::HAIRLINE_KEPT;
use crate::model::scalp::Scalp;
use crate::model::smoothstep;
use glam::{Vec2, Vec3, Vec4};

/// The spine of a knot over scalp point `s`, its twist `thickness` metres across: out from
/// the part's centre to the base's rim, then round and up, each turn resting on the last,
/// narrowing to the top.
fn knot_spine(s: &crate::model::scalp::ScalpPoint, k: &Knots, thickness: f32) -> Vec<Vec3> {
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

/// One cornrow along `path` (scalp coordinates over 0..1) from where the hair starts to
/// where it ends, `raise` off the scalp, hanging on for its tail; empty where it is too short.
fn cornrow(
    head: &dyn Body,
    scalp: &Scalp,
    path: &dyn Fn(f32) -> Vec2,
    raise: f32,
    c: &Cornrows,
) -> Spine {
    let mut pts = Vec::new();
    let mut first = None;
    let steps = 120;
    for j in 0..=steps {
        let uv = path(j as f32 / steps as f32);
        let s = scalp.sample(uv);
        if s.mask < 0.05 || !(0.0..=1.0).contains(&uv.x) || !(0.0..=1.0).contains(&uv.y) {
            // A row runs from the hairline's soft edge to its end; it never jumps a gap.
            if pts.is_empty() {
                continue;
            }
            break;
        }
        first.get_or_insert(s.normal);
        pts.push(s.position + s.normal * raise);
    }
    if pts.len() < 2 {
        return Spine::default();
    }
    let mut all = pts;
    if c.tail > 0.0 {
        let n = all.len();
        let dir = (all[n - 1] - all[n - 2]).normalize();
        all.extend(
            hang(head, all[n - 1], dir, c.tail, raise, 0.6)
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
    let feed_in = c.feed_in;
    let points = with_widths(&all, |arc| {
        feed_in + (1.0 - feed_in) * smoothstep(0.0, 0.35, arc / total)
    });
    Spine {
        points,
        hint: first.unwrap_or(Vec3::Y),
    }
}

/// A braid from its root at scalp point `s` (`uv`), hung under gravity for `length`, `clear`
/// off the head.
fn hung(
    head: &dyn Body,
    scalp: &Scalp,
    s: &crate::model::scalp::ScalpPoint,
    uv: Vec2,
    root: Vec3,
    clear: f32,
    length: f32,
) -> Vec<Vec3> {
    // Braids leave the part along the scalp, downhill and away from the
    // face (back, and out to their own side), then hang: the front ones
    // frame the face instead of falling over it.
    let away = Vec3::new(1.0 - 2.0 * uv.y, 0.0, -1.0);
    let tangent = |v: Vec3| v - s.normal * v.dot(s.normal);
    let down =
        tangent(Vec3::NEG_Y).normalize_or(s.tangent_u) + tangent(away).normalize_or_zero() * 0.8;
    let start = (down.normalize_or(s.tangent_u) + s.normal * 0.25).normalize();
    // Over the forehead, downhill is the face: those braids are swept back
    // and to their side over the scalp first, as they are worn, laid on it
    // in scalp coordinates as cornrows are.
    let front = 1.0 - smoothstep(0.12, 0.4, uv.x);
    // Short ones end above the eyes: they stand on their parts.
    let swept = front * 0.09 * smoothstep(0.08, 0.15, length);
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
    let rest = length - laid;
    let tail = hang(
        head,
        *pts.last().unwrap(),
        dir,
        rest.max(0.004),
        clear,
        0.55,
    );
    pts.extend(tail.into_iter().skip(1));
    pts
}

/// A gathered braid from its root at `uv`: laid over the scalp towards the gather, `clear`
/// off it and piled on the braids before it as it nears, then on through the band and out
/// as a ponytail, or round and up into a bun. Every point is kept `clear` off the head.
fn gathered(
    head: &dyn Body,
    scalp: &Scalp,
    h: &Hanging,
    uv: Vec2,
    root: Vec3,
    clear: f32,
    id: u32,
) -> Vec<Vec3> {
    let g = &h.gather;
    let c = scalp.sample(g.at);
    let (centre, n) = (c.position, c.normal);
    let mut rng = crate::model::random::Rng::new(0x6a7e, id);
    let (layer, spread) = (rng.uniform(), rng.uniform());
    let thickness = 2.0 * clear;
    // A ponytail's braids gather to a ring wider than the band, then draw in to it; a bun's
    // ring is its base.
    let reach = match g.kind {
        GatherKind::Ponytail => 1.7 * g.radius,
        _ => g.radius,
    };
    let step = 0.004;
    let mut pts = vec![root];
    let (mut at, mut laid) = (uv, 0.0);
    // Bounded: 400 steps are 1.6 m, past any scalp path.
    for _ in 0..400 {
        let p = *pts.last().unwrap();
        if (p - centre).length() <= reach + 2.0 * thickness || laid >= h.length {
            break;
        }
        let d = g.at - at;
        let metres = (d * scalp.metres_per_uv(at)).length();
        if metres < 1e-4 {
            break;
        }
        at += d * (step / metres).min(1.0);
        let q = scalp.sample(at);
        let near = 1.0 - smoothstep(reach, reach + 0.05, (q.position - centre).length());
        let pile = thickness * (0.2 + 1.6 * layer) * near;
        let next = head.push_out(q.position + q.normal * (clear + pile), clear);
        laid += next.distance(p);
        pts.push(next);
    }
    let last = *pts.last().unwrap();
    let flat = |v: Vec3| v - n * v.dot(n);
    let out = flat(last - centre).normalize_or(c.tangent_u);
    let mut line = |pts: &mut Vec<Vec3>, to: Vec3| {
        let from = *pts.last().unwrap();
        let k = (from.distance(to) / step).ceil().max(1.0) as usize;
        for m in 1..=k {
            pts.push(head.push_out(from.lerp(to, m as f32 / k as f32), clear));
        }
        laid += from.distance(to);
    };
    match g.kind {
        GatherKind::Ponytail => {
            // Into the band, filling its disc, then straight on out through it.
            let band = centre + n * BAND_HEIGHT + out * g.radius * (0.25 + 0.75 * spread.sqrt());
            line(&mut pts, band);
            line(&mut pts, band + n * 2.0 * BAND_HEIGHT);
            let dir = ponytail_dir(n, out, spread);
            let from = *pts.last().unwrap();
            let tail = hang(head, from, dir, (h.length - laid).max(step), clear, 0.8);
            pts.extend(tail.into_iter().skip(1));
        }
        GatherKind::Bun => {
            let rest = (h.length - laid).max(step);
            let bun = Bun {
                base: &c,
                radius: g.radius,
                rise: g.radius * (0.6 + 0.5 * layer),
            };
            pts.extend(bun.wind(head, out, rest, (step, clear)));
        }
        GatherKind::None => {}
    }
    pts
}

/// Which way a braid leaves a ponytail's band (axis `n`), having come in from direction
/// `out`: up and back, fanning a little by `spread`, so a ponytail falls down the back.
fn ponytail_dir(n: Vec3, out: Vec3, spread: f32) -> Vec3 {
    let back = Vec3::NEG_Z - n * n.z;
    let fan = 0.25 + 0.45 * spread;
    // Those from the front fan sideways, not forward over the face.
    let fan_out = Vec3::new(out.x, out.y, out.z.min(0.0));
    (n + back.normalize_or_zero() * 0.7 + fan_out * fan).normalize()
}

/// A bun's ring: its base on the scalp, its radius and how high a braid's turns rise.
struct Bun<'a> {
    base: &'a crate::model::scalp::ScalpPoint,
    radius: f32,
    rise: f32,
}

impl Bun<'_> {
    /// A braid's `rest` metres wound round the ring and up it from direction `out`, each
    /// turn higher and further in (a dome), `step` apart and `clear` off the head.
    fn wind(&self, head: &dyn Body, out: Vec3, rest: f32, (step, clear): (f32, f32)) -> Vec<Vec3> {
        let (centre, n) = (self.base.position, self.base.normal);
        let (tu, tv) = (self.base.tangent_u, n.cross(self.base.tangent_u));
        let mut a = out.dot(tv).atan2(out.dot(tu));
        let steps = (rest / step).ceil() as usize;
        let mut pts = Vec::with_capacity(steps);
        for k in 1..=steps {
            let t = k as f32 / steps as f32;
            let r = self.radius * (1.0 - 0.7 * t);
            a += step / r;
            let up = clear + self.rise * (1.0 - (1.0 - t) * (1.0 - t));
            let q = centre + n * up + (tu * a.cos() + tv * a.sin()) * r;
            pts.push(head.push_out(q, clear));
        }
        pts
    }
}

/// The bands round gathered braids (a ponytail's base): centre, axis and inner radius.
pub fn gather_rings(scalp: &Scalp, layout: &Layout, curve: &CurveParams) -> Vec<(Vec3, Vec3, f32)> {
    match layout {
        Layout::Hanging(h) if h.gather.kind == GatherKind::Ponytail => {
            let c = scalp.sample(h.gather.at);
            let centre = c.position + c.normal * 2.0 * BAND_HEIGHT;
            vec![(
                centre,
                c.normal,
                h.gather.radius + curve.r + curve.wisp_radius,
            )]
        }
        _ => Vec::new(),
    }
}

/// Builds the spines of a layout. `raise` is how far the braid's axis sits off the scalp.
// Long: one arm per layout, each a short loop over its rows or parts.
pub fn spines(head: &dyn Body, scalp: &Scalp, layout: &Layout, curve: &CurveParams) -> Vec<Spine> {
    let raise = curve.r / curve.f.max(1.0) + curve.wisp_radius;
    match layout {
        Layout::Cornrows(c) => {
            let (v_lo, v_hi) = (0.16, 0.84);
            let mut paths: Vec<Box<dyn Fn(f32) -> Vec2>> = Vec::new();
            match c.pattern {
                RowPattern::Back => {
                    for i in 0..c.rows {
                        let v0 = v_lo + (v_hi - v_lo) * (i as f32 + 0.5) / c.rows as f32;
                        let wave = c.wave;
                        paths.push(Box::new(move |u| {
                            Vec2::new(u, v0 + wave * (std::f32::consts::PI * u).sin())
                        }));
                    }
                }
                RowPattern::Fulani => {
                    paths.push(Box::new(|u| Vec2::new(u, 0.5)));
                    let du = (FULANI_U[1] - FULANI_U[0]) / c.rows as f32;
                    for i in 0..c.rows {
                        let u0 = FULANI_U[0] + du * (i as f32 + 0.5);
                        for side in [-1.0f32, 1.0] {
                            // From beside the centre row out to the side, and forward.
                            paths.push(Box::new(move |t| {
                                let off = FULANI_CENTRE + 0.01 + t * (FULANI_REACH - FULANI_CENTRE);
                                let run = (off - FULANI_CENTRE) / (0.5 - FULANI_CENTRE);
                                Vec2::new(u0 - FULANI_SLANT * run, 0.5 + side * off)
                            }));
                        }
                    }
                }
            }
            paths
                .iter()
                .map(|path| cornrow(head, scalp, path, raise, c))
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
                    // Keep the whole braid, not just its axis, off the head and shoulders.
                    let clear = curve.r + curve.wisp_radius + 0.001;
                    let id = i * columns + j;
                    let pts = match hanging.gather.kind {
                        GatherKind::None => hung(head, scalp, &s, uv, root, clear, *length),
                        _ => gathered(head, scalp, hanging, uv, root, clear, id),
                    };
                    let mut pts = resample(&pts, 0.003);
                    if hanging.spring > 0.0 {
                        pts = resample(&spring(&pts, hanging.spring, 1.4 * clear), 0.002);
                    }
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

/// How close (m) to the skin, past its own radius, a braid's spine counts as resting on it.
pub const RESTING_MARGIN_M: f32 = 0.002;

/// Whether any of `spines`, braided `radius` wide at most, comes within
/// [`RESTING_MARGIN_M`] of `body` outside `scalp` (its mask at most [`HAIRLINE_KEPT`]):
/// braids down the back and on the shoulders do, rows and twists laid on the scalp do not.
/// The head's levels of detail keep the scalp's vertices whatever they are; only hair
/// resting elsewhere needs the rest of the head held to its contact limit.
pub fn rests_off_scalp(body: &dyn Body, scalp: &Scalp, spines: &[Spine], radius: f32) -> bool {
    let centre = scalp.head.scalp_center();
    let over_scalp = |p: Vec3| {
        crate::model::scalp::coordinates(p - centre)
            .is_some_and(|uv| scalp.lookup(uv).position_mask[3] > HAIRLINE_KEPT)
    };
    spines.iter().flat_map(|s| &s.points).any(|p| {
        let p = p.truncate();
        body.sdf(p) < radius + RESTING_MARGIN_M && !over_scalp(p)
    })
}
