//! `[curly]`: natural curly hair's table, its keys, and how it is read over a base, written
//! back and checked.

use crate::error::{Error, Result};
use crate::model::curly::{shells_for_height, CoilType, CurlyParams, CurlyShape, ShellShading};
use crate::model::names::Named;
use crate::render::forms::FormTable;
use crate::render::scene::keys::RegionTable;
use crate::render::scene::table::{tables, BoundTable, Key};
use serde::{Deserialize, Serialize};

tables! {
    /// `[curly]`.
    keys {
        /// `[curly]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        CurlyTable for CurlyParams {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            /// `4a`, `4b` or `4c`: starts from that pattern's measured coils and density.
            coil: Option<String>,
            /// `short`, `afro`, `tapered`, `high-top`, `fade`, `puff` or `puffs`.
            shape: Option<String>,
            /// `unlit`, `self-shadow` or `full` (Fig. 7).
            shading: Option<String>,
            coil_radius_mm: Option<f32> = "coil radius" 0.05..=10.0 => coil_radius,
            pitch_mm: Option<f32> = "height per turn" 0.2..=50.0 => pitch,
            thickness_mm: Option<f32> = "strand diameter" 0.01..=0.5 => thickness,
            density: Option<f32> = "strands per cm²" 1.0..=1000.0 ("(and ≤ 20,000 per tile)") => density,
            tile_mm: Option<f32> = "side of the tileable texture" 2.0..=40.0 => tile,
            height_mm: Option<f32> = "hair height (thickest point)" 1.0..=150.0 => height,
            randomness: Option<f32> = "variation of radius, pitch and lean" 0.0..=1.0 => randomness,
            spongy_mm: Option<f32> = "looser coil over this height near the scalp" 0.0..=50.0 => spongy,
            clumping: Option<f32> = "phase locking within clumps" 0.0..=1.0 => clumping,
            clump_size: Option<f32> = "strands per clump" 1.0..=100.0 => clump_size,
            skip: Option<f32> = "chance a strand skips half a period (frizz)" 0.0..=1.0 => skip,
            switchback: Option<f32> = "chance a strand's curl reverses" 0.0..=1.0 => switchback,
            shells: Option<u32> = "number of shells (the paper needs ≥ 12)" 1..=(crate::shared::MAX_SHELLS),
            shadow_floor: Option<f32> = "brightness of the innermost shell (self-shadowing ramp)" 0.0..=1.0 => shadow_floor,
            shadow_gamma: Option<f32> = "ramp exponent: brightness = mix(floor, 1, ((i+1)/N)^gamma)" 0.05..=10.0 => shadow_gamma,
            frizz: Option<f32> = "stray coils per cm² standing out past the outer shell (a frizz halo; at most 4,000 in all)" 0.0..=20.0 => frizz,
            /// Silhouette fins.
            fins: Option<bool>,
            /// A crisp line-up at the hairline (fades) instead of a soft edge.
            line_up: Option<bool>,
            /// Laid edges: baby hairs smoothed flat in swirls along the front hairline.
            edges: Option<bool>,
            /// Draw as explicit coiled strands.
            explicit: Option<bool>,
        }
    }
}

pub use keys::CurlyTable;

impl FormTable for CurlyTable {
    type Hair = CurlyParams;
    const KEYS: &'static [Key] = keys::TABLE;

    /// Curly hair from its table, over `base` (or the 4c pattern); `p` is the table's key path.
    fn read(self, base: Option<&CurlyParams>, p: &str) -> Result<CurlyParams> {
        let t = self;
        let mut c = match t.coil.as_deref() {
            None => base.copied().unwrap_or_else(|| CoilType::T4c.params()),
            Some(name) => {
                let coil = match name {
                    "4a" => CoilType::T4a,
                    "4b" => CoilType::T4b,
                    "4c" => CoilType::T4c,
                    _ => {
                        return Err(Error::Input(format!(
                            "{p}.coil: '{name}' is not a coil type; use 4a, 4b or 4c"
                        )))
                    }
                };
                // A coil type sets the coils; the base keeps its cut.
                let base = base.copied().unwrap_or_else(|| coil.params());
                CurlyParams {
                    shape: base.shape,
                    height: base.height,
                    shells: base.shells,
                    ..coil.params()
                }
            }
        };
        if let Some(shape) = &t.shape {
            c.shape = CurlyShape::from_key(&format!("{p}.shape"), shape)?;
        }
        if let Some(shading) = &t.shading {
            c.shading = ShellShading::from_key(&format!("{p}.shading"), shading)?;
        }
        t.lay_over(&mut c);
        // A height without a shell count gets shells about 1 mm apart, between the paper's 16
        // and the cap; the level of detail draws fewer where they would be under a pixel apart.
        c.shells = match (t.shells, t.height_mm) {
            (Some(n), _) => n,
            (None, Some(h)) => shells_for_height(h),
            (None, None) => c.shells,
        };
        c.fins = t.fins.unwrap_or(c.fins);
        c.line_up = t.line_up.unwrap_or(c.line_up);
        c.edges = t.edges.unwrap_or(c.edges);
        c.explicit = t.explicit.unwrap_or(c.explicit);
        Ok(c)
    }

    /// The table of `c`, with its layer's `region`.
    fn write(c: &CurlyParams, region: Option<RegionTable>) -> CurlyTable {
        let mut t = CurlyTable {
            region,
            coil: None,
            shape: Some(c.shape.name().into()),
            shading: Some(c.shading.name().into()),
            shells: Some(c.shells),
            fins: Some(c.fins),
            line_up: Some(c.line_up),
            edges: Some(c.edges),
            explicit: Some(c.explicit),
            ..CurlyTable::default()
        };
        t.fill(c);
        t
    }

    fn take_region(&mut self) -> Option<RegionTable> {
        self.region.take()
    }

    /// Checks `c`, naming each key under `p`.
    fn validate(c: &CurlyParams, p: &str) -> Result<()> {
        CurlyTable::check(c, p)?;
        keys::shells.check_in(p, c.shells)?;
        let strands = c.strands_per_tile();
        if strands > 20_000 {
            return Err(Error::Input(format!(
                "{p}.density {} over a {} mm tile gives {strands} strands per tile; at most 20000 are allowed (lower the density or the tile)",
                c.density, c.tile
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_read_as_in_the_documents() {
        assert_eq!(keys::density.allowed(), "1 – 1000 (and ≤ 20,000 per tile)");
    }
}
