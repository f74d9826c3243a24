//! Checking a scene before any GPU work: every value in range, each message naming the
//! field (or the file's key path) and what is allowed.

use super::keys;
use super::{BraidHair, Hair, ImportedHair, Region, Scene, StraightHair};
use crate::error::{Error, Result};
use crate::model::braids::{Hanging, Layout};
use crate::model::curly::CurlyParams;
use crate::shared::{MAX_LIGHTS, MAX_STRAND_EDITS};

impl Scene {
    /// Checks every value; the message names the field and what is allowed. Layer `i`'s
    /// keys are named `layer[i].<form>.<key>`.
    pub fn validate(&self) -> Result<()> {
        self.validate_with(|i, form| format!("layer[{i}].{form}"))
    }

    /// [`Scene::validate`], with layer `i`'s key path (as `straight` or `layer[2].braids`)
    /// given by `path(i, form)`, so that a file's errors name the table that set it.
    pub fn validate_with(&self, path: impl Fn(usize, &str) -> String) -> Result<()> {
        keys::head::HeadTable::check(&self.head, "head")?;
        if let Some(m) = &self.head_mesh {
            keys::head::obj_scale.check_in("head", m.scale)?;
            keys::head::obj_offset_mm.check_each("head.obj_offset_mm", m.offset * 1000.0)?;
        }
        keys::camera::CameraTable::check(&self.camera, "camera")?;
        let l = &self.look;
        keys::HAIR_RGB.check_each("color.hair", l.hair_color)?;
        keys::color::ColorTable::check(l, "color")?;
        keys::color::skin.check_each("color.skin", l.skin_color)?;
        keys::AMBIENT.check_each("ambient", l.ambient)?;
        keys::illumination::IlluminationTable::check(&l.illumination, "illumination")?;
        if l.lights.len() > MAX_LIGHTS as usize {
            return Err(Error::Input(format!(
                "at most {MAX_LIGHTS} lights are allowed, got {}",
                l.lights.len()
            )));
        }
        for (i, light) in l.lights.iter().enumerate() {
            let p = format!("lights[{i}]");
            keys::lights::direction.check_each(&format!("{p}.direction"), light.direction)?;
            keys::lights::LightTable::check(light, &p)?;
            if !light.point && light.direction.length() < 1e-6 {
                return Err(Error::Input(format!(
                    "lights[{i}].direction must not be zero"
                )));
            }
        }
        let s = &self.shadows;
        keys::shadows::ShadowsTable::check(s, "shadows")?;
        if s.layered
            && self
                .layers
                .iter()
                .any(|l| !matches!(l.hair, Hair::Straight(_) | Hair::Imported(_)))
        {
            return Err(Error::Input(
                "shadows: layered accumulation draws strands only; this style has other hair"
                    .into(),
            ));
        }
        for (i, layer) in self.layers.iter().enumerate() {
            let p = path(i, layer.hair.form());
            validate_region(&p, &layer.region)?;
            match &layer.hair {
                Hair::Straight(h) => validate_straight(&p, h)?,
                Hair::Curly(c) => validate_curly(&p, c)?,
                Hair::Braids(b) => validate_braids(&p, b)?,
                Hair::Imported(h) => validate_imported(&p, h)?,
            }
        }
        Ok(())
    }
}

fn validate_region(p: &str, r: &Region) -> Result<()> {
    let p = &format!("{p}.region");
    keys::region::RegionTable::check(r, p)?;
    for (key, [lo, hi]) in [(keys::region::u, r.u), (keys::region::v, r.v)] {
        if hi <= lo {
            return Err(Error::Input(format!(
                "{p}.{}: give [from, to] with from < to, got [{lo}, {hi}]",
                key.name
            )));
        }
    }
    Ok(())
}

fn validate_imported(p: &str, h: &ImportedHair) -> Result<()> {
    use keys::imported as im;
    im::scale.check_in(p, h.scale)?;
    im::offset_mm.check_each(&format!("{p}.offset_mm"), h.offset * 1000.0)?;
    im::width_mm.check_in(p, h.width * 1000.0)?;
    im::every.check_in(p, h.every)?;
    if h.file.as_os_str().is_empty() {
        return Err(Error::Input(format!(
            "{p}.file: give the path of a .hair file"
        )));
    }
    Ok(())
}

fn validate_braids(p: &str, b: &BraidHair) -> Result<()> {
    let c = &b.curve;
    use keys::braids as br;
    for (key, v) in [
        (br::r_mm, c.r * 1000.0),
        (br::k_mm, c.k * 1000.0),
        (br::f, c.f),
        (br::wisp_radius_mm, c.wisp_radius * 1000.0),
        (br::taper_start, c.taper_start),
    ] {
        key.check_in(p, v)?;
    }
    br::wisps.check_in(p, c.wisps)?;
    if b.accessories.len() > 16 {
        return Err(Error::Input(format!(
            "{p}.accessory: at most 16 kinds of accessory to a layer, got {}",
            b.accessories.len()
        )));
    }
    for (i, a) in b.accessories.iter().enumerate() {
        let q = format!("{p}.accessory[{i}]");
        br::at.check_in(&q, a.at)?;
        br::every.check_in(&q, a.every)?;
        br::count.check_in(&q, a.count)?;
        br::size_mm.check_in(&q, a.size * 1000.0)?;
        br::color.check_each(&format!("{q}.color"), a.color)?;
    }
    match &b.layout {
        Layout::Cornrows(c) => {
            br::rows.check_in(p, c.rows)?;
            br::wave.check_in(p, c.wave)?;
            br::feed_in.check_in(p, c.feed_in)?;
            br::tail_cm.check_in(p, c.tail * 100.0)?;
        }
        Layout::Hanging(Hanging {
            rows,
            columns,
            length,
            feed_in,
            swell,
            spring,
            fuzz,
            gather,
        }) => {
            br::fuzz.check_in(p, *fuzz)?;
            for v in gather.at.to_array() {
                br::gather_at.check(&format!("{p}.gather_at"), v)?;
            }
            br::gather_mm.check_in(p, gather.radius * 1000.0)?;
            br::spring_mm.check_in(p, *spring * 1000.0)?;
            br::feed_in.check_in(p, *feed_in)?;
            br::swell.check_in(p, *swell)?;
            if *rows == 0 || *columns == 0 || *rows as u64 * *columns as u64 > 2000 {
                return Err(Error::Input(format!(
                    "{p}.rows × {p}.columns must be between 1 and 2000, got {rows} × {columns}"
                )));
            }
            br::length_cm.check_in(p, *length * 100.0)?;
        }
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

fn validate_curly(p: &str, c: &CurlyParams) -> Result<()> {
    use keys::curly as cu;
    for (key, v) in [
        (cu::coil_radius_mm, c.coil_radius),
        (cu::pitch_mm, c.pitch),
        (cu::thickness_mm, c.thickness),
        (cu::density, c.density),
        (cu::tile_mm, c.tile),
        (cu::height_mm, c.height),
        (cu::randomness, c.randomness),
        (cu::spongy_mm, c.spongy),
        (cu::clumping, c.clumping),
        (cu::clump_size, c.clump_size),
        (cu::skip, c.skip),
        (cu::switchback, c.switchback),
        (cu::shadow_floor, c.shadow_floor),
        (cu::shadow_gamma, c.shadow_gamma),
        (cu::frizz, c.frizz),
    ] {
        key.check_in(p, v)?;
    }
    cu::shells.check_in(p, c.shells)?;
    let strands = c.strands_per_tile();
    if strands > 20_000 {
        return Err(Error::Input(format!(
                "{p}.density {} over a {} mm tile gives {strands} strands per tile; at most 20000 are allowed (lower the density or the tile)",
                c.density, c.tile
            )));
    }
    Ok(())
}

fn validate_straight(p: &str, h: &StraightHair) -> Result<()> {
    use keys::straight as st;
    st::control_hairs.check_in(p, h.comb.count)?;
    st::strands.check_in(p, h.strands)?;
    for (key, v) in [
        (st::length_cm, h.comb.length * 100.0),
        (st::part, h.comb.part),
        (st::lift, h.comb.lift),
        (st::gravity, h.comb.gravity),
        (st::width_mm, h.width * 1000.0),
        (st::length_jitter, h.length_jitter),
        (st::frizz_mm, h.frizz * 1000.0),
        (st::taper_start, h.taper_start),
    ] {
        key.check_in(p, v)?;
    }
    for &s in &h.deleted {
        if s >= h.strands {
            return Err(Error::Input(format!(
                "{p}.delete: cannot delete strand {s}: strand indices run from 0 to {}",
                h.strands - 1
            )));
        }
    }
    if h.controls.len() > 10_000 {
        return Err(Error::Input(format!(
            "{p}.control: at most 10000 control hairs, got {}",
            h.controls.len()
        )));
    }
    for (i, c) in h.controls.iter().enumerate() {
        for v in [c.root_uv.x, c.root_uv.y] {
            st::root.check(&format!("{p}.control[{i}].root"), v)?;
        }
        if c.offsets.is_empty() || c.offsets.len() > 64 {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: give 1 to 64 points after the root, got {}",
                c.offsets.len()
            )));
        }
        for o in &c.offsets {
            st::points_mm.check_each(&format!("{p}.control[{i}].points_mm"), *o * 1000.0)?;
        }
        if c.offsets.iter().all(|o| o.length() < 1e-4) {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: the hair has no length"
            )));
        }
    }
    if h.moves.len() > MAX_STRAND_EDITS as usize {
        return Err(Error::Input(format!(
            "{p}.move: at most {MAX_STRAND_EDITS} point moves are allowed, got {}",
            h.moves.len()
        )));
    }
    for (i, mv) in h.moves.iter().enumerate() {
        if mv.strand >= h.strands {
            return Err(Error::Input(format!(
                    "{p}.move[{i}].strand: cannot move a point of strand {}: strand indices run from 0 to {}",
                    mv.strand,
                    h.strands - 1
                )));
        }
        if !(st::point.lo..=st::point.hi).contains(&f64::from(mv.point)) {
            return Err(Error::Input(format!(
                "{p}.move[{i}].point: cannot move point {} of strand {}: points run from {} to {} {}",
                mv.point,
                mv.strand,
                st::point.lo,
                st::point.hi,
                st::point.note
            )));
        }
        st::offset_mm.check_each(&format!("{p}.move[{i}].offset_mm"), mv.offset * 1000.0)?;
    }
    Ok(())
}
