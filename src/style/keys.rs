//! The numeric keys of a style and the values each allows, written once: validation
//! checks against them, `render --help` quotes them, and docs/STYLE_FORMAT.md's "meaning"
//! and "allowed" columns are generated from them (`tests/style_format.rs` fails when the
//! document and this table disagree, and rewrites it with `AFROHAIR_BLESS=1`).

use crate::error::{Error, Result};
use std::fmt::Display;

/// A numeric key of a style table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    /// The key as written in a style file.
    pub name: &'static str,
    /// What it sets, as docs/STYLE_FORMAT.md and `--help` say it.
    pub meaning: &'static str,
    /// Smallest value allowed.
    pub lo: f64,
    /// Largest value allowed.
    pub hi: f64,
    /// A three-component value, each component in range.
    pub each: bool,
    /// What else is required, after the range (empty for nothing).
    pub note: &'static str,
}

/// A number as the documents write it: a true minus, thousands grouped from 10,000.
fn number(v: f64) -> String {
    let digits = format!("{}", v.abs());
    let (int, frac) = digits.split_once('.').unwrap_or((&digits, ""));
    let int = match int.len() > 4 {
        true => {
            let mut grouped = String::new();
            for (i, c) in int.chars().enumerate() {
                if i > 0 && (int.len() - i) % 3 == 0 {
                    grouped.push(',');
                }
                grouped.push(c);
            }
            grouped
        }
        false => int.to_string(),
    };
    let sign = if v < 0.0 { "−" } else { "" };
    match frac {
        "" => format!("{sign}{int}"),
        f => format!("{sign}{int}.{f}"),
    }
}

impl Key {
    /// What is allowed, as the documents say it: `0.05 – 10`, `each 0 – 1`.
    pub fn allowed(&self) -> String {
        let each = if self.each { "each " } else { "" };
        let range = format!("{each}{} – {}", number(self.lo), number(self.hi));
        match self.note {
            "" => range,
            note => format!("{range} {note}"),
        }
    }

    /// The `--help` text of a flag that sets this key: its meaning and what is allowed.
    pub fn help(&self) -> String {
        format!("{}; allowed {}.", self.meaning, self.allowed())
    }

    /// `value` at the key path `path` (`layer[0].curly.height_mm`), refused unless finite
    /// and in range.
    pub fn check<T: Into<f64> + Display + Copy>(&self, path: &str, value: T) -> Result<()> {
        let v: f64 = value.into();
        if !v.is_finite() {
            return Err(Error::Input(format!(
                "{path} must be a finite number, got {value}"
            )));
        }
        if v < self.lo || v > self.hi {
            return Err(Error::Input(format!(
                "{path} must be between {} and {}, got {value}",
                self.lo, self.hi
            )));
        }
        Ok(())
    }

    /// [`Key::check`] of each component of a vector key.
    pub fn check_each(&self, path: &str, v: glam::Vec3) -> Result<()> {
        for (axis, c) in ["x", "y", "z"].iter().zip(v.to_array()) {
            self.check(&format!("{path}.{axis}"), c)?;
        }
        Ok(())
    }

    /// [`Key::check`] at `prefix.name`.
    pub fn check_in<T: Into<f64> + Display + Copy>(&self, prefix: &str, value: T) -> Result<()> {
        self.check(&format!("{prefix}.{}", self.name), value)
    }
}

/// Declares each table's keys as constants in a module of its own, listed in order in
/// the module's `TABLE`.
macro_rules! keys {
    ($($(#[$doc:meta])* $module:ident { $($id:ident $name:literal $meaning:literal $lo:tt..=$hi:tt $(each $each:tt)? $(, $note:literal)?;)* })*) => {
        $(
            $(#[$doc])*
            pub mod $module {
                use super::Key;
                $(
                    #[doc = concat!("`", $name, "`: ", $meaning, ".")]
                    pub const $id: Key = Key {
                        name: $name,
                        meaning: $meaning,
                        lo: $lo as f64,
                        hi: $hi as f64,
                        each: false $(|| $each)?,
                        note: concat!("" $(, $note)?),
                    };
                )*
                /// The table's keys, in order.
                pub const TABLE: &[Key] = &[$($id),*];
            }
        )*
    };
}

keys! {
    /// Top-level keys.
    top {
        AMBIENT "ambient" "ambient light La" 0.0..=16.0 each true;
    }
    /// `[head]`.
    head {
        SCALE "scale" "overall head size" 0.5..=2.0;
        OBJ_SCALE "obj_scale" "metres per OBJ unit" 0.000001..=1000.0;
        OBJ_OFFSET_MM "obj_offset_mm" "moves the mesh after scaling" (-5000.0)..=5000.0 each true;
    }
    /// `[camera]`.
    camera {
        YAW "yaw" "degrees about the vertical; 0 faces the face, 180 the back" (-3600.0)..=3600.0;
        PITCH "pitch" "degrees above the horizontal" (-89.0)..=89.0;
        DISTANCE "distance" "metres from the head" 0.1..=20.0;
        FOV "fov" "vertical field of view, degrees" 1.0..=150.0;
        TARGET "target" "the point looked at, metres (+y up, +z the face)" (-5.0)..=5.0 each true;
    }
    /// `[illumination]`.
    illumination {
        KA "ka" "ambient coefficient" 0.0..=16.0;
        KD "kd" "diffuse coefficient" 0.0..=16.0;
        KS "ks" "specular coefficient" 0.0..=16.0;
        N "n" "Phong exponent of the specular term" 0.0..=10000.0;
        K "k" "excess-brightness exponent of the diffuse term" 0.0..=100.0;
        RHO_REFLECT "rho_reflect" "backward scattering" 0.0..=1.0;
        RHO_TRANSMIT "rho_transmit" "forward scattering" 0.0..=1.0;
    }
    /// `[color]`.
    /// `[color]` (its `hair` is [`HAIR_RGB`] or [`MELANIN`]).
    color {
        SPECULAR "specular" "specular colour" 0.0..=16.0 each true;
        SKIN "skin" "skin albedo" 0.0..=1.0 each true;
        BACKGROUND "background" "background" 0.0..=1.0 each true;
        SCALP_TINT "scalp_tint" "how much the scalp under hair takes the hair colour" 0.0..=1.0;
    }
    /// `[[lights]]`.
    lights {
        DIRECTION "direction" "towards the light, or the point light's position in metres" (-1000.0)..=1000.0 each true, "(not zero for a directional light)";
        COLOR "color" "RGB intensity" 0.0..=1000.0 each true;
    }
    /// `[shadows]`.
    shadows {
        SLICES "slices" "K (`osm`)" 4..=(crate::shared::OSM_MAX_SLICES);
        RESOLUTION "resolution" "texels per side of each opacity map (`osm`, `deep-opacity`)" 16..=4096;
        SIGMA "sigma" "extinction per unit of accumulated opacity" 0.0..=100.0;
        DEEP_LAYER_MM "deep_layer_mm" "thickness of each deep opacity layer, mm" 0.25..=50.0;
        LIGHTS "lights" "how many lights cast hair shadows (each costs its own map passes, and a lookup in every shaded fragment)" 1..=(crate::shared::MAX_LIGHTS);
    }
    /// A layer's `region`.
    region {
        U "region.u" "`[from, to]` along u" 0.0..=1.0 each true, "(from < to)";
        V "region.v" "`[from, to]` along v" 0.0..=1.0 each true, "(from < to)";
        FEATHER "region.feather" "width of the soft edge, scalp units, each side of a bound inside (0, 1)" 0.0..=0.5;
    }
    /// `[straight]`, `[[straight.move]]` and `[[straight.control]]`.
    straight {
        CONTROL_HAIRS "control_hairs" "control hairs, spread evenly inside the hairline" 1..=10000;
        STRANDS "strands" "strands grown from the control hairs on the GPU" 1..=(crate::style::MAX_STRANDS);
        LENGTH_CM "length_cm" "hair length" 0.5..=150.0;
        PART "part" "scalp v of the parting (0.5 is the centre)" 0.0..=1.0;
        LIFT "lift" "how far roots stand off before the hair falls" 0.0..=1.0;
        GRAVITY "gravity" "pull of gravity against stiffness" 0.0..=1.0;
        WIDTH_MM "width_mm" "drawn strand width (each stands for several real strands)" 0.001..=10.0;
        LENGTH_JITTER "length_jitter" "relative length variation" 0.0..=0.5;
        FRIZZ_MM "frizz_mm" "looseness at the tips" 0.0..=50.0;
        TAPER_START "taper_start" "where along the strand the tip taper begins" 0.0..=0.99;
        POINT "point" "control point" 1..=(crate::shared::CONTROL_POINTS - 1), "(the root, 0, stays on the scalp)";
        OFFSET_MM "offset_mm" "offset" (-500.0)..=500.0 each true;
        ROOT "root" "`[u, v]` in scalp coordinates: u from the forehead (0) to the nape (1), v from the left ear (0) to the right (1)" 0.0..=1.0 each true;
        POINTS_MM "points_mm" "the curve's points after the root, as offsets from the root in mm (+x the head's left, +y up, +z the face); resampled to 16 points evenly along the curve" (-2000.0)..=2000.0 each true, "(1 – 64 points)";
    }
    /// `[curly]`.
    curly {
        COIL_RADIUS_MM "coil_radius_mm" "coil radius" 0.05..=10.0;
        PITCH_MM "pitch_mm" "height per turn" 0.2..=50.0;
        THICKNESS_MM "thickness_mm" "strand diameter" 0.01..=0.5;
        DENSITY "density" "strands per cm²" 1.0..=1000.0, "(and ≤ 20,000 per tile)";
        TILE_MM "tile_mm" "side of the tileable texture" 2.0..=40.0;
        HEIGHT_MM "height_mm" "hair height (thickest point)" 1.0..=150.0;
        RANDOMNESS "randomness" "variation of radius, pitch and lean" 0.0..=1.0;
        SPONGY_MM "spongy_mm" "looser coil over this height near the scalp" 0.0..=50.0;
        CLUMPING "clumping" "phase locking within clumps" 0.0..=1.0;
        CLUMP_SIZE "clump_size" "strands per clump" 1.0..=100.0;
        SKIP "skip" "chance a strand skips half a period (frizz)" 0.0..=1.0;
        SWITCHBACK "switchback" "chance a strand's curl reverses" 0.0..=1.0;
        SHELLS "shells" "number of shells (the paper needs ≥ 12)" 1..=(crate::shared::MAX_SHELLS);
        SHADOW_FLOOR "shadow_floor" "brightness of the innermost shell (self-shadowing ramp)" 0.0..=1.0;
        SHADOW_GAMMA "shadow_gamma" "ramp exponent: brightness = mix(floor, 1, ((i+1)/N)^gamma)" 0.05..=10.0;
    }
    /// `[braids]`.
    braids {
        R_MM "r_mm" "control-curve radius r" 0.2..=50.0;
        K_MM "k_mm" "tightness k, z = kθ (smaller is tighter)" 0.1..=100.0;
        F "f" "flattening of eq. (3)" 0.2..=10.0;
        WISPS "wisps" "wisps per braid" 2..=8;
        WISP_RADIUS_MM "wisp_radius_mm" "radius of each wisp" 0.2..=50.0;
        TAPER_START "taper_start" "where a tapered end begins, along the braid" 0.0..=0.99;
        ROWS "rows" "cornrows: rows; hanging: rows of parts" 1..=60, "(hanging: rows × columns ≤ 2000)";
        WAVE "wave" "cornrows: sideways wave, in scalp v (curved rows)" (-0.2)..=0.2;
        FEED_IN "feed_in" "cornrows: width at the hairline as a fraction of the full width" 0.1..=1.0;
        TAIL_CM "tail_cm" "cornrows: braid hanging on past the nape" 0.0..=150.0;
        LENGTH_CM "length_cm" "hanging: braid length" 1.0..=150.0;
        SPINES "spines" "free: a list of spines, each a list of `[x, y, z]` points in metres" (-2.0)..=2.0 each true, "(2 – 1000 points each)";
    }
    /// `[layer.imported]`.
    imported {
        SCALE "scale" "metres per file unit" 0.000001..=1000.0;
        OFFSET_MM "offset_mm" "moves the hair after scaling" (-5000.0)..=5000.0 each true;
        WIDTH_MM "width_mm" "drawn strand width; a file's per-point thickness (in file units) scales it" 0.001..=10.0;
        EVERY "every" "keep every n-th strand" 1..=1000000;
    }
}

/// `[color]`'s `hair` as linear RGB (its row in the document lists the other ways to give it).
pub const HAIR_RGB: Key = Key {
    name: "hair",
    meaning: "hair colour",
    lo: 0.0,
    hi: 1.0,
    each: true,
    note: "",
};
/// `[color]`'s `hair` as `{ eumelanin, pheomelanin }`: each concentration.
pub const MELANIN: Key = Key {
    meaning: "melanin concentration",
    hi: 50.0,
    each: false,
    ..HAIR_RGB
};

/// Every table by the heading of its section in docs/STYLE_FORMAT.md.
pub const TABLES: &[(&str, &[Key])] = &[
    ("## Top level", top::TABLE),
    ("## `[head]`", head::TABLE),
    ("## `[camera]`", camera::TABLE),
    ("## `[illumination]`", illumination::TABLE),
    ("## `[color]`", color::TABLE),
    ("## `[[lights]]`", lights::TABLE),
    ("## `[straight]`", straight::TABLE),
    ("## `[curly]`", curly::TABLE),
    ("## `[braids]`", braids::TABLE),
    ("## Layers and regions", region::TABLE),
    ("### `[layer.imported]`", imported::TABLE),
    ("## `[shadows]`", shadows::TABLE),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_in_the_documents() {
        assert_eq!(number(-3600.0), "−3600");
        assert_eq!(number(2_000_000.0), "2,000,000");
        assert_eq!(number(10_000.0), "10,000");
        assert_eq!(number(0.000001), "0.000001");
        assert_eq!(curly::DENSITY.allowed(), "1 – 1000 (and ≤ 20,000 per tile)");
        assert_eq!(camera::TARGET.allowed(), "each −5 – 5");
    }

    #[test]
    fn a_check_names_the_path_and_the_range() {
        let e = curly::HEIGHT_MM.check("curly.height_mm", 200.0f32);
        assert_eq!(
            e.unwrap_err().to_string(),
            "curly.height_mm must be between 1 and 150, got 200"
        );
        assert!(curly::HEIGHT_MM.check("x", f32::NAN).is_err());
        assert!(curly::HEIGHT_MM.check("x", 150.0f32).is_ok());
    }
}
