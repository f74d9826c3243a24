//! Style files and presets: TOML read, laid over a preset, checked and located line by
//! line, and written back; each resolves into a [`crate::render::Scene`], the
//! renderer's input. Presets live in [`presets`]; [`preset`] reads one.

mod diagnostics;
pub mod file;
pub mod presets;
pub mod print;
mod scene_tables;
pub mod tables;
pub mod values;

use crate::error::{Error, Result};
use crate::render::Scene;

/// Looks up a preset by name; the error lists them all.
pub fn preset(name: &str) -> Result<Scene> {
    let Some(p) = presets::PRESETS.iter().find(|p| p.name == name) else {
        let names: Vec<&str> = presets::PRESETS.iter().map(|p| p.name).collect();
        return Err(Error::Input(format!(
            "unknown style '{name}'; the presets are: {}",
            names.join(", ")
        )));
    };
    if p.source.is_empty() {
        return Ok(presets::bald());
    }
    file::parse(p.source, &format!("styles/presets/{name}.toml"))
}
