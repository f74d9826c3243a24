//! Checking a style before any GPU work: every value in range, each message naming the
//! field (or the file's key path) and what is allowed.

use super::keys;
use super::{BraidHair, Hair, ImportedHair, Region, StraightHair, Style};
use crate::error::{Error, Result};
use crate::model::braids::{Hanging, Layout};
use crate::model::curly::CurlyParams;
use crate::shared::{MAX_LIGHTS, MAX_STRAND_EDITS};

impl Style {
    /// Checks every value; the message names the field and what is allowed. Layer `i`'s
    /// keys are named `layer[i].<form>.<key>`.
    pub fn validate(&self) -> Result<()> {
        self.validate_with(|i, form| format!("layer[{i}].{form}"))
    }

    /// [`Style::validate`], with layer `i`'s key path (as `straight` or `layer[2].braids`)
    /// given by `path(i, form)`, so that a file's errors name the table that set it.
    pub fn validate_with(&self, path: impl Fn(usize, &str) -> String) -> Result<()> {
        keys::head::SCALE.check_in("head", self.head.scale)?;
        if let Some(m) = &self.head_mesh {
            keys::head::OBJ_SCALE.check_in("head", m.scale)?;
            keys::head::OBJ_OFFSET_MM.check_each("head.obj_offset_mm", m.offset * 1000.0)?;
        }
        let c = &self.camera;
        use keys::camera as cam;
        for (key, v) in [(cam::YAW, c.yaw), (cam::PITCH, c.pitch)] {
            key.check_in("camera", v)?;
        }
        cam::DISTANCE.check_in("camera", c.distance)?;
        cam::FOV.check_in("camera", c.fov)?;
        cam::TARGET.check_each("camera.target", c.target)?;
        let l = &self.look;
        use keys::color;
        keys::HAIR_RGB.check_each("color.hair", l.hair_color)?;
        color::SPECULAR.check_each("color.specular", l.spec_color)?;
        color::SKIN.check_each("color.skin", l.skin_color)?;
        color::BACKGROUND.check_each("color.background", l.background)?;
        keys::top::AMBIENT.check_each("ambient", l.ambient)?;
        color::SCALP_TINT.check_in("color", l.scalp_tint)?;
        let m = &l.illumination;
        use keys::illumination as il;
        for (key, v) in [
            (il::KA, m.ka),
            (il::KD, m.kd),
            (il::KS, m.ks),
            (il::N, m.n),
            (il::K, m.k),
            (il::RHO_REFLECT, m.rho_reflect),
            (il::RHO_TRANSMIT, m.rho_transmit),
        ] {
            key.check_in("illumination", v as f32)?;
        }
        if l.lights.len() > MAX_LIGHTS as usize {
            return Err(Error::Input(format!(
                "at most {MAX_LIGHTS} lights are allowed, got {}",
                l.lights.len()
            )));
        }
        for (i, light) in l.lights.iter().enumerate() {
            let p = format!("lights[{i}]");
            keys::lights::DIRECTION.check_each(&format!("{p}.direction"), light.direction)?;
            keys::lights::COLOR.check_each(&format!("{p}.color"), light.color)?;
            if !light.point && light.direction.length() < 1e-6 {
                return Err(Error::Input(format!(
                    "lights[{i}].direction must not be zero"
                )));
            }
        }
        let s = &self.shadows;
        use keys::shadows as sh;
        sh::SLICES.check_in("shadows", s.slices)?;
        sh::RESOLUTION.check_in("shadows", s.resolution)?;
        sh::SIGMA.check_in("shadows", s.sigma)?;
        sh::DEEP_LAYER_MM.check_in("shadows", s.deep_layer_mm)?;
        sh::LIGHTS.check_in("shadows", s.lights)?;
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
    for (key, [lo, hi]) in [(keys::region::U, r.u), (keys::region::V, r.v)] {
        key.check_in(p, lo)?;
        key.check_in(p, hi)?;
        if hi <= lo {
            return Err(Error::Input(format!(
                "{p}.{}: give [from, to] with from < to, got [{lo}, {hi}]",
                key.name
            )));
        }
    }
    keys::region::FEATHER.check_in(p, r.feather)
}

fn validate_imported(p: &str, h: &ImportedHair) -> Result<()> {
    use keys::imported as im;
    im::SCALE.check_in(p, h.scale)?;
    im::OFFSET_MM.check_each(&format!("{p}.offset_mm"), h.offset * 1000.0)?;
    im::WIDTH_MM.check_in(p, h.width * 1000.0)?;
    im::EVERY.check_in(p, h.every)?;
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
        (br::R_MM, c.r * 1000.0),
        (br::K_MM, c.k * 1000.0),
        (br::F, c.f),
        (br::WISP_RADIUS_MM, c.wisp_radius * 1000.0),
        (br::TAPER_START, c.taper_start),
    ] {
        key.check_in(p, v)?;
    }
    br::WISPS.check_in(p, c.wisps)?;
    match &b.layout {
        Layout::Cornrows(c) => {
            br::ROWS.check_in(p, c.rows)?;
            br::WAVE.check_in(p, c.wave)?;
            br::FEED_IN.check_in(p, c.feed_in)?;
            br::TAIL_CM.check_in(p, c.tail * 100.0)?;
        }
        Layout::Hanging(Hanging {
            rows,
            columns,
            length,
        }) => {
            if *rows == 0 || *columns == 0 || rows * columns > 2000 {
                return Err(Error::Input(format!(
                    "{p}.rows × {p}.columns must be between 1 and 2000, got {rows} × {columns}"
                )));
            }
            br::LENGTH_CM.check_in(p, *length * 100.0)?;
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
                    br::SPINES.check_each(&format!("{p}.spines[{i}]"), *point)?;
                }
            }
        }
    }
    Ok(())
}

fn validate_curly(p: &str, c: &CurlyParams) -> Result<()> {
    use keys::curly as cu;
    for (key, v) in [
        (cu::COIL_RADIUS_MM, c.coil_radius),
        (cu::PITCH_MM, c.pitch),
        (cu::THICKNESS_MM, c.thickness),
        (cu::DENSITY, c.density),
        (cu::TILE_MM, c.tile),
        (cu::HEIGHT_MM, c.height),
        (cu::RANDOMNESS, c.randomness),
        (cu::SPONGY_MM, c.spongy),
        (cu::CLUMPING, c.clumping),
        (cu::CLUMP_SIZE, c.clump_size),
        (cu::SKIP, c.skip),
        (cu::SWITCHBACK, c.switchback),
        (cu::SHADOW_FLOOR, c.shadow_floor),
        (cu::SHADOW_GAMMA, c.shadow_gamma),
    ] {
        key.check_in(p, v)?;
    }
    cu::SHELLS.check_in(p, c.shells)?;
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
    st::CONTROL_HAIRS.check_in(p, h.comb.count)?;
    st::STRANDS.check_in(p, h.strands)?;
    for (key, v) in [
        (st::LENGTH_CM, h.comb.length * 100.0),
        (st::PART, h.comb.part),
        (st::LIFT, h.comb.lift),
        (st::GRAVITY, h.comb.gravity),
        (st::WIDTH_MM, h.width * 1000.0),
        (st::LENGTH_JITTER, h.length_jitter),
        (st::FRIZZ_MM, h.frizz * 1000.0),
        (st::TAPER_START, h.taper_start),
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
            st::ROOT.check(&format!("{p}.control[{i}].root"), v)?;
        }
        if c.offsets.is_empty() || c.offsets.len() > 64 {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: give 1 to 64 points after the root, got {}",
                c.offsets.len()
            )));
        }
        for o in &c.offsets {
            st::POINTS_MM.check_each(&format!("{p}.control[{i}].points_mm"), *o * 1000.0)?;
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
        if !(st::POINT.lo..=st::POINT.hi).contains(&f64::from(mv.point)) {
            return Err(Error::Input(format!(
                "{p}.move[{i}].point: cannot move point {} of strand {}: points run from {} to {} {}",
                mv.point,
                mv.strand,
                st::POINT.lo,
                st::POINT.hi,
                st::POINT.note
            )));
        }
        st::OFFSET_MM.check_each(&format!("{p}.move[{i}].offset_mm"), mv.offset * 1000.0)?;
    }
    Ok(())
}
