//! `[layer.imported]`: imported hair's table, its keys, and how it is read over a base,
//! written back and checked.

use super::ImportedHair;
use crate::error::{Error, Result};
use crate::render::forms::FormTable;
use crate::render::scene::keys::RegionTable;
use crate::render::scene::table::{tables, BoundTable, Key};
use serde::{Deserialize, Serialize};

tables! {
    /// `[layer.imported]`.
    keys {
        /// `[layer.imported]`: strands read from a `.hair` file.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ImportedTable for ImportedHair {
            /// The `.hair` file, relative to the style file.
            file: Option<String>,
            scale: Option<f32> = "metres per file unit" 0.000001..=1000.0 => scale,
            /// `y` or `z`: the file's up axis.
            up: Option<String>,
            offset_mm: Option<[f32; 3]> = "moves the hair after scaling" (-5000.0)..=5000.0 each => offset * 1000.0,
            width_mm: Option<f32> = "drawn strand width; a file's per-point thickness (in file units) scales it" 0.001..=10.0 => width * 1000.0,
            every: Option<u32> = "keep every n-th strand" 1..=1000000 => every,
            /// Keep strands rooted in this region of the scalp.
            region: Option<RegionTable>,
        }
    }
}

pub use keys::ImportedTable;

impl FormTable for ImportedTable {
    type Hair = ImportedHair;
    const KEYS: &'static [Key] = keys::TABLE;

    /// Imported strands from their table, over `base`; `p` is the table's key path.
    fn read(self, base: Option<&ImportedHair>, p: &str) -> Result<ImportedHair> {
        let t = self;
        let mut h = base.cloned().unwrap_or_default();
        if let Some(file) = &t.file {
            h.file = file.into();
        }
        if h.file.as_os_str().is_empty() {
            return Err(Error::Input(format!(
                "{p}.file: give the path of a .hair file"
            )));
        }
        h.z_up = match t.up.as_deref() {
            None => h.z_up,
            Some("z") => true,
            Some("y") => false,
            Some(u) => {
                return Err(Error::Input(format!(
                    "{p}.up: '{u}' is not an axis; use y or z"
                )))
            }
        };
        t.lay_over(&mut h);
        Ok(h)
    }

    /// The table of `h`, with its layer's `region`.
    fn write(h: &ImportedHair, region: Option<RegionTable>) -> ImportedTable {
        let mut t = ImportedTable {
            file: Some(h.file.display().to_string()),
            up: Some(if h.z_up { "z" } else { "y" }.into()),
            region,
            ..ImportedTable::default()
        };
        t.fill(h);
        t
    }

    fn take_region(&mut self) -> Option<RegionTable> {
        self.region.take()
    }

    /// Checks `h`, naming each key under `p`.
    fn validate(h: &ImportedHair, p: &str) -> Result<()> {
        ImportedTable::check(h, p)?;
        if h.file.as_os_str().is_empty() {
            return Err(Error::Input(format!(
                "{p}.file: give the path of a .hair file"
            )));
        }
        Ok(())
    }
}
