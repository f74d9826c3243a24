//! Accessories on braids: beads, cuffs and bands sit on the braid they are threaded on, are
//! seen, lit and shadowed; and braids gathered into a ponytail or a bun converge without
//! passing through the head.

mod common;

use afrohair::model::accessories::{placements, AccessoryKind};
use afrohair::model::braids::{GatherKind, Layout, Spine};
use afrohair::render::forms::braids::BraidHair;
use afrohair::style::preset;
use glam::Vec3;

/// The spines of preset `name`'s first braided layer, and the head's body.
fn spines_of(
    name: &str,
) -> (
    afrohair::render::scene::Scene,
    Vec<Spine>,
    std::sync::Arc<afrohair::render::head_model::HeadModel>,
) {
    let style = preset(name).unwrap();
    let model = style.head_model().unwrap();
    let b = style.first::<BraidHair>().unwrap();
    let spines = afrohair::model::braids::spines(&*model.body, &model.scalp, &b.layout, &b.curve);
    (style, spines, model)
}

/// Distance from `p` to the polyline through `spine`'s points.
fn to_spine(spine: &Spine, p: Vec3) -> f32 {
    spine
        .points
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0].truncate(), w[1].truncate());
            let ab = b - a;
            let t = ((p - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
            p.distance(a + ab * t)
        })
        .fold(f32::MAX, f32::min)
}

/// Every bead and cuff of the Fulani braids is centred on its braid's spine, hugs it (its
/// hole clears the braid, by no more than a bead's size), and lies where `at` says.
#[test]
fn beads_and_cuffs_sit_on_their_braid() {
    let (style, spines, _) = spines_of("fulani-braids");
    let b = style.first::<BraidHair>().unwrap();
    assert!(b.accessories.len() >= 2);
    let mut kinds = std::collections::HashSet::new();
    for a in &b.accessories {
        let ps = placements(&spines, &b.curve, a);
        let wearing = spines.len().div_ceil(a.every as usize);
        assert!(
            ps.len() >= wearing * 3 / 4,
            "{} {:?} on {} of {} braids",
            ps.len(),
            a.kind,
            wearing,
            spines.len()
        );
        for p in &ps {
            let s = &spines[p.spine];
            let off = to_spine(s, p.centre);
            assert!(off < 0.0005, "{:?} {off} m off its braid", a.kind);
            assert!(
                p.radius > p.braid_radius,
                "{:?}'s hole ({}) cuts into its braid ({})",
                a.kind,
                p.radius,
                p.braid_radius
            );
            assert!(
                p.radius - p.braid_radius < 0.5 * a.size + 0.002,
                "{:?} stands {} m off its braid",
                a.kind,
                p.radius - p.braid_radius
            );
            // `at` of the way from the root: the centre's arc length along the spine.
            let mut arc = 0.0;
            let mut best = (f32::MAX, 0.0);
            for w in s.points.windows(2) {
                let d = w[0].truncate().distance(p.centre);
                if d < best.0 {
                    best = (d, arc);
                }
                arc += w[0].truncate().distance(w[1].truncate());
            }
            let at = (best.1 - 0.5 * p.length) / arc;
            assert!(
                (at - a.at).abs() < 0.02,
                "{:?} at {at}, asked {}",
                a.kind,
                a.at
            );
        }
        kinds.insert(a.kind);
    }
    assert!(kinds.contains(&AccessoryKind::Bead) && kinds.contains(&AccessoryKind::Cuff));
}

/// The ponytail's braids converge on the scalp to its band and go through it; the bun's
/// locs wind up round its centre; and no point of any of them is inside the head.
#[test]
fn gathered_braids_converge_outside_the_head() {
    for name in ["braided-ponytail", "loc-updo"] {
        let (style, spines, model) = spines_of(name);
        let b = style.first::<BraidHair>().unwrap();
        let Layout::Hanging(h) = &b.layout else {
            panic!("{name} is not hanging");
        };
        let thick = b.curve.r + b.curve.wisp_radius;
        let body = &*model.body;
        assert!(spines.len() >= 40, "{name}: {} braids", spines.len());
        let at = model.scalp.sample(h.gather.at);
        for (i, s) in spines.iter().enumerate() {
            // A braid's root sits on its part; past its first 2 cm it keeps its own radius
            // off the head.
            let mut arc = 0.0;
            for (k, p) in s.points.iter().enumerate() {
                if k > 0 {
                    arc += p.truncate().distance(s.points[k - 1].truncate());
                }
                let d = body.sdf(p.truncate());
                let least = if arc < 0.02 { 0.0 } else { thick - 0.0015 };
                assert!(
                    d > least,
                    "{name}: braid {i}, {arc} m from its root, is {d} m from the head's surface (its radius {thick})"
                );
            }
            let nearest = s
                .points
                .iter()
                .map(|p| p.truncate().distance(at.position))
                .fold(f32::MAX, f32::min);
            match h.gather.kind {
                GatherKind::Ponytail => {
                    let (centre, _, radius) =
                        afrohair::model::braids::gather_rings(&model.scalp, &b.layout, &b.curve)[0];
                    let through = s
                        .points
                        .iter()
                        .map(|p| p.truncate().distance(centre))
                        .fold(f32::MAX, f32::min);
                    assert!(
                        through < radius,
                        "{name}: braid {i} passes {through} m from the band's centre, outside its {radius} m"
                    );
                    // Then it hangs: its tip is well below the band.
                    let tip = s.points.last().unwrap().truncate();
                    assert!(tip.y < centre.y - 0.15, "{name}: braid {i} ends at {tip}");
                }
                GatherKind::Bun => {
                    assert!(
                        nearest < 1.2 * h.gather.radius,
                        "{name}: loc {i} comes no nearer than {nearest} m to the bun"
                    );
                    // It ends up on the bun: over its base, above the scalp there.
                    let tip = s.points.last().unwrap().truncate();
                    let d = tip - at.position;
                    let up = d.dot(at.normal);
                    let out = (d - at.normal * up).length();
                    assert!(
                        out < h.gather.radius && up > 0.0,
                        "{name}: loc {i} ends {out} m out and {up} m up from the bun's centre"
                    );
                }
                GatherKind::None => panic!("{name} does not gather"),
            }
        }
    }
}

/// What a user sees: the Fulani braids with and without their accessories differ where the
/// beads and cuffs are, and those pixels are gold and bead coloured (red over blue), lit
/// (some bright) and shaded (a tenth at most half as bright as the brightest tenth).
#[test]
fn accessories_show_lit_and_shaded() {
    let gpu = common::gpu();
    let style = preset("fulani-braids").unwrap();
    let mut bare = style.clone();
    for l in &mut bare.layers {
        if let afrohair::render::scene::Hair::Braids(b) = &mut l.hair {
            b.accessories.clear();
        }
    }
    let with = common::render(&gpu, &style, 480, 360, None);
    let without = common::render(&gpu, &bare, 480, 360, None);
    common::assert_clean(&gpu);
    let changed: Vec<_> = with
        .pixels()
        .zip(without.pixels())
        .filter(|(p, q)| {
            (0..3)
                .map(|c| (p[c] as i32 - q[c] as i32).abs())
                .sum::<i32>()
                > 30
        })
        .map(|(p, _)| *p)
        .collect();
    assert!(
        changed.len() > 400,
        "accessories change {} pixels",
        changed.len()
    );
    let warm = changed
        .iter()
        .filter(|p| p[0] as i32 > p[2] as i32 + 20)
        .count();
    assert!(
        warm * 2 > changed.len(),
        "{warm} of {} changed pixels are gold or bead coloured",
        changed.len()
    );
    // Lit and shaded: their brightness spans a highlight down to a shaded side.
    let mut lumas: Vec<f32> = changed.iter().map(common::luma).collect();
    lumas.sort_by(f32::total_cmp);
    let q = |f: f32| lumas[((lumas.len() - 1) as f32 * f) as usize];
    let bright = lumas.iter().filter(|&&l| l > 140.0).count();
    assert!(
        bright > 20 && q(0.1) < 0.5 * q(0.9),
        "{bright} bright accessory pixels; luma from {} (10 %) to {} (90 %)",
        q(0.1),
        q(0.9)
    );
}

#[test]
fn fulani_braids_golden() {
    let gpu = common::gpu();
    let style = preset("fulani-braids").unwrap();
    let img = common::render(&gpu, &style, 320, 240, None);
    common::assert_clean(&gpu);
    common::check_golden("fulani-braids", &img);
}

#[test]
fn braided_ponytail_golden() {
    let gpu = common::gpu();
    let style = preset("braided-ponytail").unwrap();
    let img = common::render(&gpu, &style, 320, 240, None);
    common::assert_clean(&gpu);
    common::check_golden("braided-ponytail", &img);
}

#[test]
fn loc_updo_golden() {
    let gpu = common::gpu();
    let style = preset("loc-updo").unwrap();
    let img = common::render(&gpu, &style, 320, 240, None);
    common::assert_clean(&gpu);
    common::check_golden("loc-updo", &img);
}
