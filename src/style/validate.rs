//! Checking a style before any GPU work: every value in range, each message naming the
//! field (or the file's key path) and what is allowed.

use super::{BraidHair, Hair, ImportedHair, Region, StraightHair, Style, MAX_STRANDS};
use crate::error::{Error, Result};
use crate::model::braids::Layout;
use crate::model::curly::CurlyParams;
use crate::shared::{CONTROL_POINTS, MAX_LIGHTS, MAX_STRAND_EDITS};
use glam::Vec3;

fn check_range(what: &str, value: f32, lo: f32, hi: f32) -> Result<()> {
    if !value.is_finite() {
        return Err(Error::Input(format!(
            "{what} must be a finite number, got {value}"
        )));
    }
    if value < lo || value > hi {
        return Err(Error::Input(format!(
            "{what} must be between {lo} and {hi}, got {value}"
        )));
    }
    Ok(())
}

fn check_vec(what: &str, v: Vec3, lo: f32, hi: f32) -> Result<()> {
    for (axis, c) in ["x", "y", "z"].iter().zip(v.to_array()) {
        check_range(&format!("{what}.{axis}"), c, lo, hi)?;
    }
    Ok(())
}

impl Style {
    /// Checks every value; the message names the field and what is allowed. Layer `i`'s
    /// keys are named `layer[i].<form>.<key>`.
    pub fn validate(&self) -> Result<()> {
        self.validate_with(|i, form| format!("layer[{i}].{form}"))
    }

    /// [`Style::validate`], with layer `i`'s key path (as `straight` or `layer[2].braids`)
    /// given by `path(i, form)`, so that a file's errors name the table that set it.
    pub fn validate_with(&self, path: impl Fn(usize, &str) -> String) -> Result<()> {
        check_range("head.scale", self.head.scale, 0.5, 2.0)?;
        if let Some(m) = &self.head_mesh {
            check_range("head.obj_scale", m.scale, 1e-6, 1000.0)?;
            check_vec("head.obj_offset_mm", m.offset * 1000.0, -5000.0, 5000.0)?;
        }
        let c = &self.camera;
        check_range("camera.yaw", c.yaw, -3600.0, 3600.0)?;
        check_range("camera.pitch", c.pitch, -89.0, 89.0)?;
        check_range("camera.distance", c.distance, 0.1, 20.0)?;
        check_range("camera.fov", c.fov, 1.0, 150.0)?;
        check_vec("camera.target", c.target, -5.0, 5.0)?;
        let l = &self.look;
        check_vec("color.hair", l.hair_color, 0.0, 1.0)?;
        check_vec("color.specular", l.spec_color, 0.0, 16.0)?;
        check_vec("color.skin", l.skin_color, 0.0, 1.0)?;
        check_vec("ambient", l.ambient, 0.0, 16.0)?;
        check_range("color.scalp_tint", l.scalp_tint, 0.0, 1.0)?;
        let m = &l.illumination;
        for (what, v, lo, hi) in [
            ("illumination.ka", m.ka, 0.0, 16.0),
            ("illumination.kd", m.kd, 0.0, 16.0),
            ("illumination.ks", m.ks, 0.0, 16.0),
            ("illumination.n", m.n, 0.0, 10000.0),
            ("illumination.k", m.k, 0.0, 100.0),
            ("illumination.rho_reflect", m.rho_reflect, 0.0, 1.0),
            ("illumination.rho_transmit", m.rho_transmit, 0.0, 1.0),
        ] {
            check_range(what, v as f32, lo, hi)?;
        }
        if l.lights.len() > MAX_LIGHTS as usize {
            return Err(Error::Input(format!(
                "at most {MAX_LIGHTS} lights are allowed, got {}",
                l.lights.len()
            )));
        }
        for (i, light) in l.lights.iter().enumerate() {
            check_vec(
                &format!("lights[{i}].direction"),
                light.direction,
                -1e3,
                1e3,
            )?;
            check_vec(&format!("lights[{i}].color"), light.color, 0.0, 1e3)?;
            if !light.point && light.direction.length() < 1e-6 {
                return Err(Error::Input(format!(
                    "lights[{i}].direction must not be zero"
                )));
            }
        }
        let s = &self.shadows;
        if !(4..=crate::shared::OSM_MAX_SLICES).contains(&s.slices) {
            return Err(Error::Input(format!(
                "shadows.slices must be between 4 and {}, got {}",
                crate::shared::OSM_MAX_SLICES,
                s.slices
            )));
        }
        if !(16..=4096).contains(&s.resolution) {
            return Err(Error::Input(format!(
                "shadows.resolution must be between 16 and 4096, got {}",
                s.resolution
            )));
        }
        check_range("shadows.sigma", s.sigma, 0.0, 100.0)?;
        check_range("shadows.deep_layer_mm", s.deep_layer_mm, 0.25, 50.0)?;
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
        if !(1..=MAX_LIGHTS).contains(&s.lights) {
            return Err(Error::Input(format!(
                "shadows.lights must be between 1 and {MAX_LIGHTS}, got {}",
                s.lights
            )));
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
    for (what, [lo, hi]) in [("u", r.u), ("v", r.v)] {
        check_range(&format!("{p}.region.{what}"), lo, 0.0, 1.0)?;
        check_range(&format!("{p}.region.{what}"), hi, 0.0, 1.0)?;
        if hi <= lo {
            return Err(Error::Input(format!(
                "{p}.region.{what}: give [from, to] with from < to, got [{lo}, {hi}]"
            )));
        }
    }
    check_range(&format!("{p}.region.feather"), r.feather, 0.0, 0.5)
}

fn validate_imported(p: &str, h: &ImportedHair) -> Result<()> {
    check_range(&format!("{p}.scale"), h.scale, 1e-6, 1000.0)?;
    check_vec(
        &format!("{p}.offset_mm"),
        h.offset * 1000.0,
        -5000.0,
        5000.0,
    )?;
    check_range(&format!("{p}.width_mm"), h.width * 1000.0, 0.001, 10.0)?;
    if h.every == 0 || h.every > 1_000_000 {
        return Err(Error::Input(format!(
            "{p}.every must be between 1 and 1000000, got {}",
            h.every
        )));
    }
    if h.file.as_os_str().is_empty() {
        return Err(Error::Input(format!(
            "{p}.file: give the path of a .hair file"
        )));
    }
    Ok(())
}

fn validate_braids(p: &str, b: &BraidHair) -> Result<()> {
    let c = &b.curve;
    for (what, v, lo, hi) in [
        ("r_mm", c.r * 1000.0, 0.2, 50.0),
        ("k_mm", c.k * 1000.0, 0.1, 100.0),
        ("f", c.f, 0.2, 10.0),
        ("wisp_radius_mm", c.wisp_radius * 1000.0, 0.2, 50.0),
        ("taper_start", c.taper_start, 0.0, 0.99),
    ] {
        check_range(&format!("{p}.{what}"), v, lo, hi)?;
    }
    if !(2..=8).contains(&c.wisps) {
        return Err(Error::Input(format!(
            "{p}.wisps must be between 2 and 8, got {}",
            c.wisps
        )));
    }
    match &b.layout {
        Layout::Cornrows {
            rows,
            wave,
            feed_in,
            tail,
        } => {
            if *rows == 0 || *rows > 60 {
                return Err(Error::Input(format!(
                    "{p}.rows must be between 1 and 60, got {rows}"
                )));
            }
            check_range(&format!("{p}.wave"), *wave, -0.2, 0.2)?;
            check_range(&format!("{p}.feed_in"), *feed_in, 0.1, 1.0)?;
            check_range(&format!("{p}.tail_cm"), *tail * 100.0, 0.0, 150.0)?;
        }
        Layout::Hanging {
            rows,
            columns,
            length,
        } => {
            if *rows == 0 || *columns == 0 || rows * columns > 2000 {
                return Err(Error::Input(format!(
                    "{p}.rows × {p}.columns must be between 1 and 2000, got {rows} × {columns}"
                )));
            }
            check_range(&format!("{p}.length_cm"), *length * 100.0, 1.0, 150.0)?;
        }
        Layout::Free(spines) => {
            for (i, s) in spines.iter().enumerate() {
                if s.len() < 2 || s.len() > 1000 {
                    return Err(Error::Input(format!(
                        "{p}.spines[{i}] needs 2 to 1000 points, got {}",
                        s.len()
                    )));
                }
                for p in s {
                    check_vec(&format!("{p}.spines[{i}]"), *p, -2.0, 2.0)?;
                }
            }
        }
    }
    Ok(())
}

fn validate_curly(p: &str, c: &CurlyParams) -> Result<()> {
    for (what, v, lo, hi) in [
        ("coil_radius_mm", c.coil_radius, 0.05, 10.0),
        ("pitch_mm", c.pitch, 0.2, 50.0),
        ("thickness_mm", c.thickness, 0.01, 0.5),
        ("density", c.density, 1.0, 1000.0),
        ("tile_mm", c.tile, 2.0, 40.0),
        ("height_mm", c.height, 1.0, 150.0),
        ("randomness", c.randomness, 0.0, 1.0),
        ("spongy_mm", c.spongy, 0.0, 50.0),
        ("clumping", c.clumping, 0.0, 1.0),
        ("clump_size", c.clump_size, 1.0, 100.0),
        ("skip", c.skip, 0.0, 1.0),
        ("switchback", c.switchback, 0.0, 1.0),
        ("shadow_floor", c.shadow_floor, 0.0, 1.0),
        ("shadow_gamma", c.shadow_gamma, 0.05, 10.0),
    ] {
        check_range(&format!("{p}.{what}"), v, lo, hi)?;
    }
    if c.shells == 0 || c.shells > crate::shared::MAX_SHELLS {
        return Err(Error::Input(format!(
            "{p}.shells must be between 1 and {}, got {}",
            crate::shared::MAX_SHELLS,
            c.shells
        )));
    }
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
    if h.comb.count == 0 || h.comb.count > 10_000 {
        return Err(Error::Input(format!(
            "{p}.control_hairs must be between 1 and 10000, got {}",
            h.comb.count
        )));
    }
    if h.strands == 0 || h.strands > MAX_STRANDS {
        return Err(Error::Input(format!(
            "{p}.strands must be between 1 and {MAX_STRANDS}, got {}",
            h.strands
        )));
    }
    check_range(&format!("{p}.length_cm"), h.comb.length * 100.0, 0.5, 150.0)?;
    check_range(&format!("{p}.part"), h.comb.part, 0.0, 1.0)?;
    check_range(&format!("{p}.lift"), h.comb.lift, 0.0, 1.0)?;
    check_range(&format!("{p}.gravity"), h.comb.gravity, 0.0, 1.0)?;
    check_range(&format!("{p}.width_mm"), h.width * 1000.0, 0.001, 10.0)?;
    check_range(&format!("{p}.length_jitter"), h.length_jitter, 0.0, 0.5)?;
    check_range(&format!("{p}.frizz_mm"), h.frizz * 1000.0, 0.0, 50.0)?;
    check_range(&format!("{p}.taper_start"), h.taper_start, 0.0, 0.99)?;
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
            check_range(&format!("{p}.control[{i}].root"), v, 0.0, 1.0)?;
        }
        if c.offsets.is_empty() || c.offsets.len() > 64 {
            return Err(Error::Input(format!(
                "{p}.control[{i}].points_mm: give 1 to 64 points after the root, got {}",
                c.offsets.len()
            )));
        }
        for o in &c.offsets {
            check_vec(
                &format!("{p}.control[{i}].points_mm"),
                *o * 1000.0,
                -2000.0,
                2000.0,
            )?;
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
        if mv.point == 0 || mv.point >= CONTROL_POINTS {
            return Err(Error::Input(format!(
                    "{p}.move[{i}].point: cannot move point {} of strand {}: points run from 1 to {} (the root, 0, stays on the scalp)",
                    mv.point,
                    mv.strand,
                    CONTROL_POINTS - 1
                )));
        }
        check_vec(
            &format!("{p}.move[{i}].offset_mm"),
            mv.offset * 1000.0,
            -500.0,
            500.0,
        )?;
    }
    Ok(())
}
