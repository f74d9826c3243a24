//! Checking a scene before any GPU work: every value in range, each message naming the
//! field (or the file's key path) and what is allowed.

use super::keys;
use super::{Region, Scene};
use crate::error::{Error, Result};
use crate::shared::MAX_LIGHTS;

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
        if s.layered && self.layers.iter().any(|l| !l.hair.as_form().strands_only()) {
            return Err(Error::Input(
                "shadows: layered accumulation draws strands only; this style has other hair"
                    .into(),
            ));
        }
        for (i, layer) in self.layers.iter().enumerate() {
            let p = path(i, layer.hair.form());
            validate_region(&p, &layer.region)?;
            layer.hair.as_form().validate(&p)?;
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
