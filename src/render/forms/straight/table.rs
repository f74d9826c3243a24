//! `[straight]`, `[[straight.move]]` and `[[straight.control]]`: straightened hair's table,
//! its keys, and how it is read over a base, written back and checked.

use super::{PointMove, StraightHair, MAX_STRANDS};
use crate::error::{Error, Result};
use crate::model::control_hairs::ExplicitControl;
use crate::render::forms::FormTable;
use crate::render::scene::keys::RegionTable;
use crate::render::scene::table::{scaled, tables, BoundTable, Key};
use crate::shared::MAX_STRAND_EDITS;
use glam::Vec3;
use serde::{Deserialize, Serialize};

tables! {
    /// `[straight]`, `[[straight.move]]` and `[[straight.control]]`.
    keys {
        /// `[straight]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        StraightTable for StraightHair {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            control_hairs: Option<u32> = "control hairs, spread evenly inside the hairline" 1..=10000 => comb.count,
            strands: Option<u32> = "strands grown from the control hairs on the GPU" 1..=MAX_STRANDS => strands,
            length_cm: Option<f32> = "hair length" 0.5..=150.0 => comb.length * 100.0,
            part: Option<f32> = "scalp v of the parting (0.5 is the centre)" 0.0..=1.0 => comb.part,
            lift: Option<f32> = "how far roots stand off before the hair falls" 0.0..=1.0 => comb.lift,
            gravity: Option<f32> = "pull of gravity against stiffness" 0.0..=1.0 => comb.gravity,
            width_mm: Option<f32> = "drawn strand width (each stands for several real strands)" 0.001..=10.0 => width * 1000.0,
            length_jitter: Option<f32> = "relative length variation" 0.0..=0.5 => length_jitter,
            frizz_mm: Option<f32> = "looseness at the tips" 0.0..=50.0 => frizz * 1000.0,
            taper_start: Option<f32> = "where along the strand the tip taper begins" 0.0..=0.99 => taper_start,
            /// Strands to delete.
            delete: Option<Vec<u32>>,
            /// Point moves.
            #[serde(rename = "move")]
            moves: Option<Vec<MoveTable>>,
            /// `[[straight.control]]`: control hairs given by hand.
            control: Option<Vec<ControlTable>>,
        }
        /// `[[straight.move]]`.
        #[derive(Debug, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        MoveTable for PointMove {
            /// Strand index.
            strand: u32,
            point: u32 = "control point" 1..=(crate::shared::CONTROL_POINTS - 1) ("(the root, 0, stays on the scalp)"),
            offset_mm: [f32; 3] = "offset" (-500.0)..=500.0 each,
        }
        /// `[[straight.control]]`: one control hair.
        #[derive(Debug, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ControlTable for ExplicitControl {
            root: [f32; 2] = "`[u, v]` in scalp coordinates: u from the forehead (0) to the nape (1), v from the left ear (0) to the right (1)" 0.0..=1.0 each,
            points_mm: Vec<[f32; 3]> = "the curve's points after the root, as offsets from the root in mm (+x the head's left, +y up, +z the face); resampled to 16 points evenly along the curve" (-2000.0)..=2000.0 each ("(1 – 64 points)"),
        }
    }
}

pub use keys::{ControlTable, MoveTable, StraightTable};

impl FormTable for StraightTable {
    type Hair = StraightHair;
    const KEYS: &'static [Key] = keys::TABLE;

    /// Straight hair from its table, over `base` (or the straight preset's hair).
    fn read(self, base: Option<&StraightHair>, _p: &str) -> Result<StraightHair> {
        let t = self;
        let mut hair = base.cloned().unwrap_or_default();
        t.lay_over(&mut hair);
        if let Some(controls) = t.control {
            hair.controls = controls
                .into_iter()
                .map(|c| ExplicitControl {
                    root_uv: c.root.into(),
                    offsets: c
                        .points_mm
                        .into_iter()
                        .map(|p| Vec3::from(p) / 1000.0)
                        .collect(),
                })
                .collect();
        }
        hair.deleted = t.delete.unwrap_or_default();
        hair.moves = t
            .moves
            .unwrap_or_default()
            .into_iter()
            .map(|m| PointMove {
                strand: m.strand,
                point: m.point,
                offset: Vec3::from(m.offset_mm) / 1000.0,
            })
            .collect();
        Ok(hair)
    }

    /// The table of `h`, with its layer's `region`.
    fn write(h: &StraightHair, region: Option<RegionTable>) -> StraightTable {
        let mm = |v: Vec3| v.to_array().map(|c| scaled(c, 1000.0));
        let mut t = StraightTable {
            region,
            delete: Some(h.deleted.clone()),
            moves: Some(
                h.moves
                    .iter()
                    .map(|mv| MoveTable {
                        strand: mv.strand,
                        point: mv.point,
                        offset_mm: mm(mv.offset),
                    })
                    .collect(),
            ),
            control: (!h.controls.is_empty()).then(|| {
                h.controls
                    .iter()
                    .map(|c| ControlTable {
                        root: c.root_uv.to_array(),
                        points_mm: c.offsets.iter().map(|&o| mm(o)).collect(),
                    })
                    .collect()
            }),
            ..StraightTable::default()
        };
        t.fill(h);
        t
    }

    fn take_region(&mut self) -> Option<RegionTable> {
        self.region.take()
    }

    /// Checks `h`, naming each key under `p`.
    fn validate(h: &StraightHair, p: &str) -> Result<()> {
        StraightTable::check(h, p)?;
        for &s in &h.deleted {
            if s >= h.strands {
                return Err(Error::Input(format!(
                    "{p}.delete: cannot delete strand {s}: strand indices run from 0 to {}",
                    h.strands - 1
                )));
            }
        }
        validate_controls(p, h)?;
        validate_moves(p, h)
    }
}

fn validate_controls(p: &str, h: &StraightHair) -> Result<()> {
    if h.controls.len() > 10_000 {
        return Err(Error::Input(format!(
            "{p}.control: at most 10000 control hairs, got {}",
            h.controls.len()
        )));
    }
    for (i, c) in h.controls.iter().enumerate() {
        for v in [c.root_uv.x, c.root_uv.y] {
            keys::root.check(&format!("{p}.control[{i}].root"), v)?;
        }
        if c.offsets.is_empty() || c.offsets.len() > 64 {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: give 1 to 64 points after the root, got {}",
                c.offsets.len()
            )));
        }
        for o in &c.offsets {
            keys::points_mm.check_each(&format!("{p}.control[{i}].points_mm"), *o * 1000.0)?;
        }
        if c.offsets.iter().all(|o| o.length() < 1e-4) {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: the hair has no length"
            )));
        }
    }
    Ok(())
}

fn validate_moves(p: &str, h: &StraightHair) -> Result<()> {
    if h.moves.len() > MAX_STRAND_EDITS as usize {
        return Err(Error::Input(format!(
            "{p}.move: at most {MAX_STRAND_EDITS} point moves are allowed, got {}",
            h.moves.len()
        )));
    }
    let point = keys::point;
    for (i, mv) in h.moves.iter().enumerate() {
        if mv.strand >= h.strands {
            return Err(Error::Input(format!(
                "{p}.move[{i}].strand: cannot move a point of strand {}: strand indices run from 0 to {}",
                mv.strand,
                h.strands - 1
            )));
        }
        if !(point.lo..=point.hi).contains(&f64::from(mv.point)) {
            return Err(Error::Input(format!(
                "{p}.move[{i}].point: cannot move point {} of strand {}: points run from {} to {} {}",
                mv.point, mv.strand, point.lo, point.hi, point.note
            )));
        }
        keys::offset_mm.check_each(&format!("{p}.move[{i}].offset_mm"), mv.offset * 1000.0)?;
    }
    Ok(())
}
