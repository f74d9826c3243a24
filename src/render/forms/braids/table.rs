//! `[braids]` and `[[braids.accessory]]`: braids' and twists' table, its keys, and how it
//! is read over a base, written back and checked, layout by layout.

use super::BraidHair;
use crate::error::{Error, Result};
use crate::model::accessories::{Accessory, AccessoryKind};
use crate::model::braids::{
    Cornrows, CurveKind, CurveParams, EndStyle, Gather, GatherKind, Hanging, Knots, Layout,
    RowPattern,
};
use crate::render::forms::FormTable;
use crate::render::scene::keys::RegionTable;
use crate::render::scene::table::{scaled, tables, BoundTable, Key};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

tables! {
    /// `[braids]`.
    keys {
        /// `[braids]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        BraidsTable for BraidHair {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            /// `cornrows`, `hanging` (box braids or twists), `knots` (Bantu knots) or `free`.
            layout: Option<String>,
            /// `braid` (eq. 3, three wisps) or `twist` (eq. 2, two wisps).
            curve: Option<String>,
            /// Width of one braid, mm (sets r, k and the wisp radius in proportion).
            width_mm: Option<f32>,
            r_mm: Option<f32> = "control-curve radius r" 0.2..=50.0 => curve.r * 1000.0,
            k_mm: Option<f32> = "tightness k, z = kθ (smaller is tighter)" 0.1..=100.0 => curve.k * 1000.0,
            f: Option<f32> = "flattening of eq. (3)" 0.2..=10.0 => curve.f,
            wisps: Option<u32> = "wisps per braid" 2..=8 => curve.wisps,
            wisp_radius_mm: Option<f32> = "radius of each wisp" 0.2..=50.0 => curve.wisp_radius * 1000.0,
            taper_start: Option<f32> = "where a tapered end begins, along the braid" 0.0..=0.99 => curve.taper_start,
            /// `tapered`, `sealed` or `loose`.
            end: Option<String>,
            rows: Option<u32> = "cornrows: rows; hanging and knots: rows of parts" 1..=60 ("(hanging: rows × columns ≤ 2000; knots: ≤ 400)"),
            /// Hanging: part columns.
            columns: Option<u32>,
            wave: Option<f32> = "cornrows: sideways wave, in scalp v (curved rows)" (-0.2)..=0.2,
            feed_in: Option<f32> = "width at the root (cornrows: the hairline) as a fraction of the full width" 0.1..=1.0,
            swell: Option<f32> = "hanging: how far each braid's thickness strays along it, as a fraction (locs)" 0.0..=0.6,
            fuzz: Option<f32> = "hanging: stray hairs per cm of braid standing out of it (locs), thicker at the roots" 0.0..=10.0,
            spring_mm: Option<f32> = "hanging: radius of the helix each spine winds along (finger coils); 0 hangs straight" 0.0..=30.0,
            tail_cm: Option<f32> = "cornrows: braid hanging on past each row's end" 0.0..=150.0,
            /// Cornrows: `back` (every row to the nape) or `fulani` (a centre row, and rows
            /// on each side running down and forward from it).
            pattern: Option<String>,
            /// Hanging: `none`, `ponytail` (over the scalp to a band, then out of it and
            /// down) or `bun` (over the scalp to a ring, then round and up it).
            gather: Option<String>,
            gather_at: Option<[f32; 2]> = "hanging: where the braids gather, `[u, v]` in scalp coordinates" 0.0..=1.0 each,
            gather_mm: Option<f32> = "hanging: radius of the bun, or of the ponytail at its band" 5.0..=80.0,
            length_cm: Option<f32> = "hanging: braid length" 1.0..=150.0,
            knot_mm: Option<f32> = "knots: radius of each knot's base on the scalp" 4.0..=40.0,
            turns: Option<f32> = "knots: turns of the twist from the base to the top" 1.0..=6.0,
            spines: Option<Vec<Vec<[f32; 3]>>> = "free: a list of spines, each a list of `[x, y, z]` points in metres" (-2.0)..=2.0 each ("(2 – 1000 points each)"),
            /// Draw the parted-hair scalp cap.
            cap: Option<bool>,
            /// `[[braids.accessory]]`: beads, cuffs and bands on the braids.
            accessory: Option<Vec<AccessoryTable>>,
        }
        /// `[[braids.accessory]]`: accessories of one kind.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        AccessoryTable for Accessory {
            /// `bead`, `tube-bead`, `cuff` (metal) or `band` (round the braid, or round a
            /// ponytail's base).
            kind: Option<String>,
            at: Option<f32> = "accessory: where the first sits along the braid, from the root (0) to the tip (1)" 0.0..=1.0 => at,
            every: Option<u32> = "accessory: on every n-th braid" 1..=1000 => every,
            count: Option<u32> = "accessory: how many are threaded one after another, towards the tip" 1..=20 => count,
            size_mm: Option<f32> = "accessory: a bead's diameter; a tube bead's, cuff's or band's length along the braid" 1.0..=60.0 => size * 1000.0,
            color: Option<[f32; 3]> = "accessory: linear RGB colour (a cuff's metal colour)" 0.0..=1.0 each => color,
        }
    }
}

pub use keys::{AccessoryTable, BraidsTable};

impl FormTable for BraidsTable {
    type Hair = BraidHair;
    const KEYS: &'static [Key] = keys::TABLE;

    /// Braids from their table, over `base` (or box braids); `p` is the table's key path.
    fn read(self, base: Option<&BraidHair>, p: &str) -> Result<BraidHair> {
        let t = self;
        let mut b = base.cloned().unwrap_or(BraidHair {
            layout: Layout::Hanging(Hanging::default()),
            curve: CurveParams::braid(0.01),
            cap: true,
            accessories: Vec::new(),
        });
        curve_from(&t, &mut b, p)?;
        let old = std::mem::replace(&mut b.layout, Layout::Free(Vec::new()));
        b.layout = layout_from(&t, old, p)?;
        b.cap = t.cap.unwrap_or(b.cap);
        if let Some(list) = t.accessory {
            b.accessories = list
                .into_iter()
                .enumerate()
                .map(|(i, a)| accessory_from(a, &format!("{p}.accessory[{i}]")))
                .collect::<Result<_>>()?;
        }
        Ok(b)
    }

    /// The table of `b`, with its layer's `region`.
    fn write(b: &BraidHair, region: Option<RegionTable>) -> BraidsTable {
        let cv = &b.curve;
        let curve = match cv.kind {
            CurveKind::Braid => "braid",
            CurveKind::Twist => "twist",
        };
        let accessory = b.accessories.iter().map(|a| {
            let mut t = AccessoryTable {
                kind: Some(a.kind.name().into()),
                ..AccessoryTable::default()
            };
            t.fill(a);
            t
        });
        let mut t = BraidsTable {
            curve: Some(curve.into()),
            end: Some(name_of(cv.end, ENDS)),
            cap: Some(b.cap),
            region,
            accessory: (!b.accessories.is_empty()).then(|| accessory.collect()),
            ..BraidsTable::default()
        };
        t.fill(b);
        layout_table(&b.layout, &mut t);
        t
    }

    fn take_region(&mut self) -> Option<RegionTable> {
        self.region.take()
    }

    /// Checks `b`, naming each key under `p`.
    fn validate(b: &BraidHair, p: &str) -> Result<()> {
        BraidsTable::check(b, p)?;
        if b.accessories.len() > 16 {
            return Err(Error::Input(format!(
                "{p}.accessory: at most 16 kinds of accessory to a layer, got {}",
                b.accessories.len()
            )));
        }
        for (i, a) in b.accessories.iter().enumerate() {
            AccessoryTable::check(a, &format!("{p}.accessory[{i}]"))?;
        }
        validate_layout(p, &b.layout)
    }
}

/// A value named in the file (`layout = "hanging"`), from `names`; `p` is its key path.
fn named<T: Copy>(p: &str, what: &str, given: &str, names: &[(&str, T)]) -> Result<T> {
    names
        .iter()
        .find(|(n, _)| *n == given)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let all: Vec<&str> = names.iter().map(|(n, _)| *n).collect();
            Error::Input(format!(
                "{p}: '{given}' is not {what}; use {}",
                match all.split_last() {
                    Some((last, rest)) if !rest.is_empty() =>
                        format!("{} or {last}", rest.join(", ")),
                    _ => all.join(""),
                }
            ))
        })
}

/// The name `names` give `v`.
fn name_of<T: PartialEq>(v: T, names: &[(&'static str, T)]) -> String {
    names
        .iter()
        .find(|(_, n)| *n == v)
        .map_or("", |(n, _)| n)
        .to_string()
}

const ENDS: &[(&str, EndStyle)] = &[
    ("tapered", EndStyle::Tapered),
    ("sealed", EndStyle::Sealed),
    ("loose", EndStyle::Loose),
];
const PATTERNS: &[(&str, RowPattern)] =
    &[("back", RowPattern::Back), ("fulani", RowPattern::Fulani)];
const GATHERS: &[(&str, GatherKind)] = &[
    ("none", GatherKind::None),
    ("ponytail", GatherKind::Ponytail),
    ("bun", GatherKind::Bun),
];

/// The control curve: a `curve` kind or a `width` sets every proportion, then the keys.
fn curve_from(t: &BraidsTable, b: &mut BraidHair, p: &str) -> Result<()> {
    let width = t.width_mm.map(|w| w / 1000.0);
    match t.curve.as_deref() {
        None => {
            if let Some(w) = width {
                b.curve = CurveParams {
                    end: b.curve.end,
                    ..if b.curve.wisps == 2 {
                        CurveParams::twist(w)
                    } else {
                        CurveParams::braid(w)
                    }
                };
            }
        }
        Some("braid") => b.curve = CurveParams::braid(width.unwrap_or(0.01)),
        Some("twist") => b.curve = CurveParams::twist(width.unwrap_or(0.011)),
        Some(c) => {
            return Err(Error::Input(format!(
                "{p}.curve: '{c}' is not a curve; use braid or twist"
            )))
        }
    }
    t.lay_over(b);
    if let Some(e) = &t.end {
        b.curve.end = named(&format!("{p}.end"), "an end", e, ENDS)?;
    }
    Ok(())
}

/// The layout the table gives (`layout`, or the base's kind), over the base's `old`.
fn layout_from(t: &BraidsTable, old: Layout, p: &str) -> Result<Layout> {
    Ok(match (t.layout.as_deref(), old) {
        (Some("cornrows"), old @ Layout::Cornrows(_)) | (None, old @ Layout::Cornrows(_)) => {
            Layout::Cornrows(cornrows_from(t, cornrows_of(old), p)?)
        }
        (Some("cornrows"), _) => Layout::Cornrows(cornrows_from(t, Cornrows::default(), p)?),
        (Some("hanging"), Layout::Hanging(h)) | (None, Layout::Hanging(h)) => {
            Layout::Hanging(hanging_from(t, h, p)?)
        }
        (Some("hanging"), _) => Layout::Hanging(hanging_from(t, Hanging::default(), p)?),
        (Some("knots"), Layout::Knots(k)) | (None, Layout::Knots(k)) => {
            Layout::Knots(knots_from(t, k))
        }
        (Some("knots"), _) => Layout::Knots(knots_from(t, Knots::default())),
        (Some("free"), _) | (None, Layout::Free(_)) => {
            let spines = t.spines.clone().ok_or_else(|| {
                Error::Input(format!(
                    "{p}.spines: a free layout needs spines = [[[x, y, z], ...], ...]"
                ))
            })?;
            Layout::Free(
                spines
                    .into_iter()
                    .map(|s| s.into_iter().map(Vec3::from).collect())
                    .collect(),
            )
        }
        (Some(l), _) => {
            return Err(Error::Input(format!(
                "{p}.layout: '{l}' is not a layout; use cornrows, hanging, knots or free"
            )))
        }
    })
}

fn cornrows_of(l: Layout) -> Cornrows {
    match l {
        Layout::Cornrows(c) => c,
        _ => Cornrows::default(),
    }
}

fn cornrows_from(t: &BraidsTable, c: Cornrows, p: &str) -> Result<Cornrows> {
    Ok(Cornrows {
        rows: t.rows.unwrap_or(c.rows),
        wave: t.wave.unwrap_or(c.wave),
        feed_in: t.feed_in.unwrap_or(c.feed_in),
        tail: t.tail_cm.map_or(c.tail, |v| v / 100.0),
        pattern: match &t.pattern {
            None => c.pattern,
            Some(x) => named(&format!("{p}.pattern"), "a cornrow pattern", x, PATTERNS)?,
        },
    })
}

fn hanging_from(t: &BraidsTable, h: Hanging, p: &str) -> Result<Hanging> {
    let kind = match &t.gather {
        None => h.gather.kind,
        Some(x) => named(&format!("{p}.gather"), "a way to gather braids", x, GATHERS)?,
    };
    Ok(Hanging {
        rows: t.rows.unwrap_or(h.rows),
        columns: t.columns.unwrap_or(h.columns),
        length: t.length_cm.map_or(h.length, |v| v / 100.0),
        feed_in: t.feed_in.unwrap_or(h.feed_in),
        swell: t.swell.unwrap_or(h.swell),
        spring: t.spring_mm.map_or(h.spring, |v| v / 1000.0),
        fuzz: t.fuzz.unwrap_or(h.fuzz),
        gather: Gather {
            kind,
            at: t.gather_at.map_or(h.gather.at, Vec2::from),
            radius: t.gather_mm.map_or(h.gather.radius, |v| v / 1000.0),
        },
    })
}

fn knots_from(t: &BraidsTable, k: Knots) -> Knots {
    Knots {
        rows: t.rows.unwrap_or(k.rows),
        columns: t.columns.unwrap_or(k.columns),
        radius: t.knot_mm.map_or(k.radius, |v| v / 1000.0),
        turns: t.turns.unwrap_or(k.turns),
    }
}

/// One `[[braids.accessory]]`; `p` is its key path. Unset keys take the kind's defaults.
fn accessory_from(a: AccessoryTable, p: &str) -> Result<Accessory> {
    let names = || AccessoryKind::ALL.map(AccessoryKind::name).join(", ");
    let kind = match a.kind.as_deref() {
        None => {
            return Err(Error::Input(format!(
                "{p}.kind: say what the accessory is: one of {}",
                names()
            )))
        }
        Some(k) => AccessoryKind::from_name(k).ok_or_else(|| {
            Error::Input(format!(
                "{p}.kind: '{k}' is not an accessory; use one of {}",
                names()
            ))
        })?,
    };
    let (size_mm, color) = match kind {
        AccessoryKind::Bead => (8.0, [0.22, 0.1, 0.035]),
        AccessoryKind::TubeBead => (6.0, [0.45, 0.44, 0.42]),
        AccessoryKind::Cuff => (6.0, [1.0, 0.78, 0.34]),
        AccessoryKind::Band => (8.0, [0.02, 0.02, 0.02]),
    };
    let mut out = Accessory {
        kind,
        at: 0.9,
        every: 1,
        count: 1,
        size: size_mm / 1000.0,
        color: Vec3::from(color),
    };
    a.lay_over(&mut out);
    Ok(out)
}

/// The layout's keys of `t`.
fn layout_table(layout: &Layout, t: &mut BraidsTable) {
    let cm = |v: f32| Some(scaled(v, 100.0));
    let mm = |v: f32| Some(scaled(v, 1000.0));
    match layout {
        Layout::Cornrows(c) => {
            t.layout = Some("cornrows".into());
            t.rows = Some(c.rows);
            t.wave = Some(c.wave);
            t.feed_in = Some(c.feed_in);
            t.tail_cm = cm(c.tail);
            t.pattern = Some(name_of(c.pattern, PATTERNS));
        }
        Layout::Hanging(h) => {
            t.layout = Some("hanging".into());
            t.rows = Some(h.rows);
            t.columns = Some(h.columns);
            t.length_cm = cm(h.length);
            t.feed_in = Some(h.feed_in);
            t.swell = Some(h.swell);
            t.spring_mm = mm(h.spring);
            t.fuzz = Some(h.fuzz);
            t.gather = Some(name_of(h.gather.kind, GATHERS));
            t.gather_at = Some(h.gather.at.to_array());
            t.gather_mm = mm(h.gather.radius);
        }
        Layout::Knots(k) => {
            t.layout = Some("knots".into());
            t.rows = Some(k.rows);
            t.columns = Some(k.columns);
            t.knot_mm = mm(k.radius);
            t.turns = Some(k.turns);
        }
        Layout::Free(spines) => {
            t.layout = Some("free".into());
            let points = |s: &Vec<Vec3>| s.iter().map(|p| p.to_array()).collect();
            t.spines = Some(spines.iter().map(points).collect());
        }
    }
}

fn validate_layout(p: &str, layout: &Layout) -> Result<()> {
    use keys as br;
    match layout {
        Layout::Cornrows(c) => {
            br::rows.check_in(p, c.rows)?;
            br::wave.check_in(p, c.wave)?;
            br::feed_in.check_in(p, c.feed_in)?;
            br::tail_cm.check_in(p, c.tail * 100.0)?;
        }
        Layout::Hanging(h) => validate_hanging(p, h)?,
        Layout::Knots(k) => {
            if k.rows == 0 || k.columns == 0 || k.rows as u64 * k.columns as u64 > 400 {
                return Err(Error::Input(format!(
                    "{p}.rows × {p}.columns must be between 1 and 400 for knots, got {} × {}",
                    k.rows, k.columns
                )));
            }
            br::knot_mm.check_in(p, k.radius * 1000.0)?;
            br::turns.check_in(p, k.turns)?;
        }
        Layout::Free(spines) => {
            for (i, s) in spines.iter().enumerate() {
                if s.len() < 2 || s.len() > 1000 {
                    return Err(Error::Input(format!(
                        "{p}.spines[{i}] needs 2 to 1000 points, got {}",
                        s.len()
                    )));
                }
                for point in s {
                    br::spines.check_each(&format!("{p}.spines[{i}]"), *point)?;
                }
            }
        }
    }
    Ok(())
}

fn validate_hanging(p: &str, h: &Hanging) -> Result<()> {
    use keys as br;
    br::fuzz.check_in(p, h.fuzz)?;
    for v in h.gather.at.to_array() {
        br::gather_at.check(&format!("{p}.gather_at"), v)?;
    }
    br::gather_mm.check_in(p, h.gather.radius * 1000.0)?;
    br::spring_mm.check_in(p, h.spring * 1000.0)?;
    br::feed_in.check_in(p, h.feed_in)?;
    br::swell.check_in(p, h.swell)?;
    let (rows, columns) = (h.rows, h.columns);
    if rows == 0 || columns == 0 || rows as u64 * columns as u64 > 2000 {
        return Err(Error::Input(format!(
            "{p}.rows × {p}.columns must be between 1 and 2000, got {rows} × {columns}"
        )));
    }
    br::length_cm.check_in(p, h.length * 100.0)
}
