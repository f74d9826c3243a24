//! The tables of a style file and their keys, each written once (see [`super::table`]):
//! serde reads and writes the tables (`style/file.rs` lays them over a preset,
//! `style/print.rs` fills them), and every numeric key carries its meaning and the values
//! it allows. Validation checks against those ranges, `render --help` quotes them, and
//! docs/STYLE_FORMAT.md's "meaning" and "allowed" columns are generated from them
//! (`tests/style_format.rs` fails when the document and this table disagree, and rewrites
//! it with `AFROHAIR_BLESS=1`).
//!
//! A numeric key's constant is named as the key is spelled (`keys::camera::pitch`).

use super::table::tables;
pub use super::table::Key;
use super::{Light, Look, Region, Shadows};
use crate::model::head::Head;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use serde::{Deserialize, Serialize};

pub use region::RegionTable;

tables! {
    /// `[head]`.
    head {
        /// `[head]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        HeadTable for Head {
            scale: Option<f32> = "overall head size" 0.5..=2.0 => scale,
            /// `female`, `male` (built-in busts) or `procedural` (the mannequin).
            model: Option<String>,
            /// A head mesh (Wavefront OBJ) in place of the built-in one, relative to the file.
            obj: Option<String>,
            /// Greyscale scalp mask over the OBJ's texture coordinates.
            scalp_mask: Option<String>,
            obj_scale: Option<f32> = "metres per OBJ unit" 0.000001..=1000.0,
            obj_offset_mm: Option<[f32; 3]> = "moves the mesh after scaling" (-5000.0)..=5000.0 each,
            /// `y` or `z`: the OBJ's up axis.
            obj_up: Option<String>,
        }
    }
    /// `[camera]`.
    camera {
        /// `[camera]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        CameraTable for Camera {
            yaw: Option<f32> = "degrees about the vertical; 0 faces the face, 180 the back" (-3600.0)..=3600.0 => yaw,
            pitch: Option<f32> = "degrees above the horizontal" (-89.0)..=89.0 => pitch,
            distance: Option<f32> = "metres from the head" 0.1..=20.0 => distance,
            fov: Option<f32> = "vertical field of view, degrees" 1.0..=150.0 => fov,
            target: Option<[f32; 3]> = "the point looked at, metres (+y up, +z the face)" (-5.0)..=5.0 each => target,
        }
    }
    /// `[illumination]`.
    illumination {
        /// `[illumination]`: the combined model's parameters and the mode.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        IlluminationTable for Illumination {
            /// `hair`, `kajiya-kay`, `lambert-phong` or `unlit`.
            mode: Option<String>,
            ka: Option<f64> = "ambient coefficient" 0.0..=16.0 => ka,
            kd: Option<f64> = "diffuse coefficient" 0.0..=16.0 => kd,
            ks: Option<f64> = "specular coefficient" 0.0..=16.0 => ks,
            n: Option<f64> = "Phong exponent of the specular term" 0.0..=10000.0 => n,
            k: Option<f64> = "excess-brightness exponent of the diffuse term" 0.0..=100.0 => k,
            rho_reflect: Option<f64> = "backward scattering" 0.0..=1.0 => rho_reflect,
            rho_transmit: Option<f64> = "forward scattering" 0.0..=1.0 => rho_transmit,
            multiple: Option<f64> = "multiple scattering: the share of the light blocked by the hair in front that still arrives, diffuse (0: the paper's model)" 0.0..=1.0 => multiple,
        }
    }
    /// `[color]` (its `hair` is checked as [`HAIR_RGB`] or [`MELANIN`]).
    color {
        /// `[color]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ColorTable for Look {
            /// Hair colour.
            hair: Option<HairColor>,
            specular: Option<[f32; 3]> = "specular colour" 0.0..=16.0 each => spec_color,
            skin: Option<SkinColor> = "skin albedo: a tone (`light-brown`, `medium-brown`, `brown`, `dark-brown`, `deep`, `ebony`) or linear `[r, g, b]`" 0.0..=1.0 each,
            background: Option<[f32; 3]> = "background" 0.0..=1.0 each => background,
            scalp_tint: Option<f32> = "how much the scalp under hair takes the hair colour" 0.0..=1.0 => scalp_tint,
        }
    }
    /// `[[lights]]`.
    lights {
        /// `[[lights]]`.
        #[derive(Debug, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        LightTable for Light {
            /// `directional` (default) or `point`.
            kind: Option<String>,
            direction: [f32; 3] = "towards the light, or the point light's position in metres" (-1000.0)..=1000.0 each ("(not zero for a directional light)"),
            color: Option<[f32; 3]> = "RGB intensity" 0.0..=1000.0 each => color,
        }
    }
    /// `[shadows]`.
    shadows {
        /// `[shadows]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ShadowsTable for Shadows {
            /// `osm`, `shadow-map`, `deep-opacity` or `none`.
            mode: Option<String>,
            slices: Option<u32> = "K (`osm`)" 4..=(crate::shared::OSM_MAX_SLICES) => slices,
            resolution: Option<u32> = "the most texels per side of each opacity map (`osm`, `deep-opacity`); an image uses about one per pixel at the hair of the default view, the nearest power of two (512 for 360 rows, 1024 from 720)" 16..=4096 => resolution,
            sigma: Option<f32> = "extinction per unit of accumulated opacity" 0.0..=100.0 => sigma,
            deep_layer_mm: Option<f32> = "thickness of each deep opacity layer, mm" 0.25..=50.0 => deep_layer_mm,
            lights: Option<u32> = "how many lights cast hair shadows (each costs its own map passes, and a lookup in every shaded fragment)" 1..=(crate::shared::MAX_LIGHTS) => lights,
        }
    }
    /// A layer's `region` (its keys are written `region.u` and so on).
    region {
        /// `region = { u = [from, to], v = [from, to], feather = .. }`: where a layer grows.
        #[derive(Debug, Default, Deserialize, Serialize, Clone, Copy)]
        #[serde(deny_unknown_fields)]
        RegionTable for Region {
            u: Option<[f32; 2]> = "`[from, to]` along u" 0.0..=1.0 each ("(from < to)") => u,
            v: Option<[f32; 2]> = "`[from, to]` along v" 0.0..=1.0 each ("(from < to)") => v,
            feather: Option<f32> = "width of the soft edge, scalp units, each side of a bound inside (0, 1)" 0.0..=0.5 => feather,
        }
    }
    /// `[straight]`, `[[straight.move]]` and `[[straight.control]]`.
    straight {
        /// `[straight]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        StraightTable for () {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            control_hairs: Option<u32> = "control hairs, spread evenly inside the hairline" 1..=10000,
            strands: Option<u32> = "strands grown from the control hairs on the GPU" 1..=(crate::render::scene::MAX_STRANDS),
            length_cm: Option<f32> = "hair length" 0.5..=150.0,
            part: Option<f32> = "scalp v of the parting (0.5 is the centre)" 0.0..=1.0,
            lift: Option<f32> = "how far roots stand off before the hair falls" 0.0..=1.0,
            gravity: Option<f32> = "pull of gravity against stiffness" 0.0..=1.0,
            width_mm: Option<f32> = "drawn strand width (each stands for several real strands)" 0.001..=10.0,
            length_jitter: Option<f32> = "relative length variation" 0.0..=0.5,
            frizz_mm: Option<f32> = "looseness at the tips" 0.0..=50.0,
            taper_start: Option<f32> = "where along the strand the tip taper begins" 0.0..=0.99,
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
        MoveTable for () {
            /// Strand index.
            strand: u32,
            point: u32 = "control point" 1..=(crate::shared::CONTROL_POINTS - 1) ("(the root, 0, stays on the scalp)"),
            offset_mm: [f32; 3] = "offset" (-500.0)..=500.0 each,
        }
        /// `[[straight.control]]`: one control hair.
        #[derive(Debug, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ControlTable for () {
            root: [f32; 2] = "`[u, v]` in scalp coordinates: u from the forehead (0) to the nape (1), v from the left ear (0) to the right (1)" 0.0..=1.0 each,
            points_mm: Vec<[f32; 3]> = "the curve's points after the root, as offsets from the root in mm (+x the head's left, +y up, +z the face); resampled to 16 points evenly along the curve" (-2000.0)..=2000.0 each ("(1 – 64 points)"),
        }
    }
    /// `[curly]`.
    curly {
        /// `[curly]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        CurlyTable for () {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            /// `4a`, `4b` or `4c`: starts from that pattern's measured coils and density.
            coil: Option<String>,
            /// `short`, `afro`, `tapered`, `high-top`, `fade`, `puff` or `puffs`.
            shape: Option<String>,
            /// `unlit`, `self-shadow` or `full` (Fig. 7).
            shading: Option<String>,
            coil_radius_mm: Option<f32> = "coil radius" 0.05..=10.0,
            pitch_mm: Option<f32> = "height per turn" 0.2..=50.0,
            thickness_mm: Option<f32> = "strand diameter" 0.01..=0.5,
            density: Option<f32> = "strands per cm²" 1.0..=1000.0 ("(and ≤ 20,000 per tile)"),
            tile_mm: Option<f32> = "side of the tileable texture" 2.0..=40.0,
            height_mm: Option<f32> = "hair height (thickest point)" 1.0..=150.0,
            randomness: Option<f32> = "variation of radius, pitch and lean" 0.0..=1.0,
            spongy_mm: Option<f32> = "looser coil over this height near the scalp" 0.0..=50.0,
            clumping: Option<f32> = "phase locking within clumps" 0.0..=1.0,
            clump_size: Option<f32> = "strands per clump" 1.0..=100.0,
            skip: Option<f32> = "chance a strand skips half a period (frizz)" 0.0..=1.0,
            switchback: Option<f32> = "chance a strand's curl reverses" 0.0..=1.0,
            shells: Option<u32> = "number of shells (the paper needs ≥ 12)" 1..=(crate::shared::MAX_SHELLS),
            shadow_floor: Option<f32> = "brightness of the innermost shell (self-shadowing ramp)" 0.0..=1.0,
            shadow_gamma: Option<f32> = "ramp exponent: brightness = mix(floor, 1, ((i+1)/N)^gamma)" 0.05..=10.0,
            frizz: Option<f32> = "stray coils per cm² standing out past the outer shell (a frizz halo; at most 4,000 in all)" 0.0..=20.0,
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
    /// `[braids]`.
    braids {
        /// `[braids]`.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        BraidsTable for () {
            /// Where on the scalp this hair grows (default: all of it).
            region: Option<RegionTable>,
            /// `cornrows`, `hanging` (box braids or twists), `knots` (Bantu knots) or `free`.
            layout: Option<String>,
            /// `braid` (eq. 3, three wisps) or `twist` (eq. 2, two wisps).
            curve: Option<String>,
            /// Width of one braid, mm (sets r, k and the wisp radius in proportion).
            width_mm: Option<f32>,
            r_mm: Option<f32> = "control-curve radius r" 0.2..=50.0,
            k_mm: Option<f32> = "tightness k, z = kθ (smaller is tighter)" 0.1..=100.0,
            f: Option<f32> = "flattening of eq. (3)" 0.2..=10.0,
            wisps: Option<u32> = "wisps per braid" 2..=8,
            wisp_radius_mm: Option<f32> = "radius of each wisp" 0.2..=50.0,
            taper_start: Option<f32> = "where a tapered end begins, along the braid" 0.0..=0.99,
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
        AccessoryTable for () {
            /// `bead`, `tube-bead`, `cuff` (metal) or `band` (round the braid, or round a
            /// ponytail's base).
            kind: Option<String>,
            at: Option<f32> = "accessory: where the first sits along the braid, from the root (0) to the tip (1)" 0.0..=1.0,
            every: Option<u32> = "accessory: on every n-th braid" 1..=1000,
            count: Option<u32> = "accessory: how many are threaded one after another, towards the tip" 1..=20,
            size_mm: Option<f32> = "accessory: a bead's diameter; a tube bead's, cuff's or band's length along the braid" 1.0..=60.0,
            color: Option<[f32; 3]> = "accessory: linear RGB colour (a cuff's metal colour)" 0.0..=1.0 each,
        }
    }
    /// `[layer.imported]`.
    imported {
        /// `[layer.imported]`: strands read from a `.hair` file.
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        ImportedTable for () {
            /// The `.hair` file, relative to the style file.
            file: Option<String>,
            scale: Option<f32> = "metres per file unit" 0.000001..=1000.0,
            /// `y` or `z`: the file's up axis.
            up: Option<String>,
            offset_mm: Option<[f32; 3]> = "moves the hair after scaling" (-5000.0)..=5000.0 each,
            width_mm: Option<f32> = "drawn strand width; a file's per-point thickness (in file units) scales it" 0.001..=10.0,
            every: Option<u32> = "keep every n-th strand" 1..=1000000,
            /// Keep strands rooted in this region of the scalp.
            region: Option<RegionTable>,
        }
    }
}

/// A hair colour: a named preset, linear RGB, or melanin concentrations.
#[derive(Debug, Deserialize, Serialize)]
#[serde(untagged)]
pub enum HairColor {
    /// `"black"`, `"dark-brown"` or `"auburn"`.
    Named(String),
    /// Linear RGB.
    Rgb([f32; 3]),
    /// `{ eumelanin = 8.0, pheomelanin = 0.0 }`.
    Melanin {
        /// Eumelanin concentration.
        eumelanin: f64,
        /// Pheomelanin concentration.
        #[serde(default)]
        pheomelanin: f64,
    },
}

/// A skin colour: a named tone or linear RGB.
#[derive(Debug, Deserialize, Serialize)]
#[serde(untagged)]
pub enum SkinColor {
    /// One of [`SKIN_TONES`].
    Named(String),
    /// Linear RGB albedo.
    Rgb([f32; 3]),
}

/// The named skin tones, lightest to darkest: linear RGB albedo of light brown to very
/// dark skin under afrohair's default three-light rig; `brown` is the presets' default.
pub const SKIN_TONES: &[(&str, [f32; 3])] = &[
    ("light-brown", [0.22, 0.11, 0.06]),
    ("medium-brown", [0.16, 0.08, 0.045]),
    ("brown", [0.12, 0.062, 0.036]),
    ("dark-brown", [0.075, 0.036, 0.021]),
    ("deep", [0.045, 0.022, 0.013]),
    ("ebony", [0.025, 0.013, 0.008]),
];

/// The top level's `ambient`.
pub const AMBIENT: Key = Key {
    name: "ambient",
    meaning: "ambient light La",
    lo: 0.0,
    hi: 16.0,
    each: true,
    note: "",
};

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

/// Every table's keys by the heading of its section in docs/STYLE_FORMAT.md, and the prefix
/// its keys are written with there.
pub const TABLES: &[(&str, &str, &[Key])] = &[
    ("## Top level", "", &[AMBIENT]),
    ("## `[head]`", "", head::TABLE),
    ("## `[camera]`", "", camera::TABLE),
    ("## `[illumination]`", "", illumination::TABLE),
    ("## `[color]`", "", color::TABLE),
    ("## `[[lights]]`", "", lights::TABLE),
    ("## `[straight]`", "", straight::TABLE),
    ("## `[curly]`", "", curly::TABLE),
    ("## `[braids]`", "", braids::TABLE),
    ("## Layers and regions", "region.", region::TABLE),
    ("### `[layer.imported]`", "", imported::TABLE),
    ("## `[shadows]`", "", shadows::TABLE),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::table::BoundTable;

    #[test]
    fn ranges_read_as_in_the_documents() {
        assert_eq!(curly::density.allowed(), "1 – 1000 (and ≤ 20,000 per tile)");
        assert_eq!(camera::target.allowed(), "each −5 – 5");
    }

    #[test]
    fn a_check_names_the_path_and_the_range() {
        let e = curly::height_mm.check("curly.height_mm", 200.0f32);
        assert_eq!(
            e.unwrap_err().to_string(),
            "curly.height_mm must be between 1 and 150, got 200"
        );
        assert!(curly::height_mm.check("x", f32::NAN).is_err());
        assert!(curly::height_mm.check("x", 150.0f32).is_ok());
    }

    #[test]
    fn a_bound_key_is_read_written_and_checked_in_its_units() {
        let mut camera = Camera::default();
        let t = camera::CameraTable {
            pitch: Some(12.5),
            target: Some([0.0, 0.1, 0.2]),
            ..Default::default()
        };
        t.lay_over(&mut camera);
        assert_eq!((camera.pitch, camera.target.y), (12.5, 0.1));
        let mut back = camera::CameraTable::default();
        back.fill(&camera);
        assert_eq!(back.pitch, Some(12.5));
        camera.pitch = 95.0;
        let e = camera::CameraTable::check(&camera, "camera").unwrap_err();
        assert_eq!(
            e.to_string(),
            "camera.pitch must be between -89 and 89, got 95"
        );
    }
}
