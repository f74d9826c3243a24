//! Built-in hairstyles: style files under `styles/presets/`, built into the binary, over
//! the `bald` base defined here (the defaults every style file starts from).

use super::{IlluminationMode, Light, Look, StraightHair, Style};
use crate::error::{Error, Result};
use crate::model::control_hairs::CombParams;
use crate::model::head::Head;
use crate::model::heads::HeadChoice;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use glam::Vec3;

/// One built-in hairstyle.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Its name (`--style NAME`).
    pub name: &'static str,
    /// The paper figure it reproduces, or the kind of style it is in the catalogue
    /// (`braids`, `twists`, `locs`), if any.
    pub figure: &'static str,
    /// A one-line description.
    pub about: &'static str,
    /// Its style file, `styles/presets/NAME.toml`, built in; empty for `bald`, the base
    /// every file starts from.
    pub source: &'static str,
}

/// A preset whose style is its file under `styles/presets/`.
macro_rules! file {
    ($name:literal, $figure:literal, $about:literal) => {
        Preset {
            name: $name,
            figure: $figure,
            about: $about,
            source: include_str!(concat!("../../styles/presets/", $name, ".toml")),
        }
    };
}

/// The preset defined in code: the base of every style file.
macro_rules! root {
    ($name:literal, $figure:literal, $about:literal) => {
        Preset {
            name: $name,
            figure: $figure,
            about: $about,
            source: "",
        }
    };
}

/// Every preset, in the order `afrohair presets` and the gallery list them. To add one,
/// write `styles/presets/NAME.toml` (start from `afrohair presets --show`) and add a line.
pub const PRESETS: &[Preset] = &[
    file!(
        "straight",
        "Fig. 1b, 3b, 4b",
        "Straightened (relaxed) hair from 68 control hairs × 40 copies, side parting (paper §3.2)"
    ),
    file!(
        "curly",
        "Fig. 1a, 3a, 7c",
        "Short natural 4c coils as 16 textured shells (paper §3.1)"
    ),
    file!(
        "twa",
        "",
        "A teeny weeny afro: 4c coils 25 mm long all over"
    ),
    file!(
        "afro",
        "",
        "A round afro of 4b coils, 10 cm from the crown, over the ears to the nape, as 64 shells"
    ),
    file!(
        "tapered-afro",
        "",
        "A tapered afro: 4b coils full and round on top, short at the sides and nape"
    ),
    file!(
        "high-top-fade",
        "",
        "A high-top fade: a 75 mm flat top of 4c coils over sides faded to the skin, lined up"
    ),
    file!(
        "fade",
        "",
        "A fade: 4c coils 18 mm on top, a visible gradient to the skin at the sides, lined up"
    ),
    file!(
        "afro-puffs",
        "",
        "Two afro puffs of 4b coils, one on each side of the crown"
    ),
    file!(
        "puff",
        "",
        "An afro puff of 4b coils gathered on the back of the crown"
    ),
    file!(
        "twists",
        "Fig. 1c, 5a",
        "Two-strand twists rooted in square parts, over a parted-hair cap (paper §3.3)"
    ),
    file!(
        "braids",
        "Fig. 1d, 3c, 5b",
        "Box braids, three wisps each, hanging past the shoulders"
    ),
    file!(
        "knotless-braids",
        "braids",
        "Knotless box braids: long and thin, fed in from a narrow root with no knot"
    ),
    file!(
        "braided-ponytail",
        "braids",
        "A braided ponytail: knotless box braids gathered high on the crown into a band"
    ),
    file!(
        "fulani-braids",
        "braids",
        "Fulani braids: a centre cornrow, side rows running down and forward, hanging ends with beads and cuffs"
    ),
    file!(
        "jumbo-braids",
        "braids",
        "Jumbo box braids: few, thick and heavy, from large square parts"
    ),
    file!(
        "senegalese-twists",
        "twists",
        "Senegalese (rope) twists: two smooth strands wound tight, with a silky sheen"
    ),
    file!(
        "locs",
        "locs",
        "Locs: about 70 ropy locs, swelling and thinning along their length, past the shoulders"
    ),
    file!(
        "loc-updo",
        "locs",
        "A loc updo: locs gathered over the scalp and wound into a bun on the crown"
    ),
    file!(
        "starter-locs",
        "locs",
        "Starter locs: short, dense coils twisted into locs 5 cm long"
    ),
    file!(
        "finger-coils",
        "coils",
        "Finger coils: short springy coils of natural hair all over the head, 6 cm"
    ),
    file!(
        "bantu-knots",
        "knots",
        "Bantu knots: a two-strand twist from each square part, wound into a cone on the scalp"
    ),
    file!(
        "flat-twists",
        "twists",
        "Flat twists: two-strand twists laid flat along the scalp, front to nape, parts showing"
    ),
    file!(
        "cornrows",
        "Fig. 5c",
        "Straight-back cornrows with a feed-in start, partings on the cap"
    ),
    file!(
        "cornrows-curved",
        "",
        "Cornrows curving sideways as they run back"
    ),
    file!(
        "cornrows-tails",
        "",
        "Cornrows that end in hanging braids at the nape"
    ),
    file!(
        "cornrows-puff",
        "",
        "Layers: cornrows over the front half, ending in an afro puff of 4b coils at the back"
    ),
    file!(
        "fringe-braids",
        "",
        "Layers: a straightened fringe over the forehead, box braids behind it"
    ),
    file!(
        "twists-over-curly",
        "",
        "Layers: two-strand twists hanging from a short 4c curly base"
    ),
    root!("bald", "", "The head alone, no hair"),
    file!(
        "fig4a-control-hairs",
        "Fig. 4a",
        "The straight style's 68 control hairs alone, one wide strand each"
    ),
    file!(
        "fig6a-lambert-phong",
        "Fig. 6a",
        "Straight hair from behind, standard Lambert/Phong on cylinders, no shadows"
    ),
    file!(
        "fig6b-hair-model",
        "Fig. 6b",
        "Straight hair from behind, the paper's hair model on line primitives, no shadows"
    ),
    file!(
        "fig6c-shadow-map",
        "Fig. 6c",
        "Straight hair from behind with a 2048² shadow map, as the paper did"
    ),
    file!(
        "fig7a-unlit",
        "Fig. 7a",
        "Short curly shells close up, no illumination"
    ),
    file!(
        "fig7b-self-shadow",
        "Fig. 7b",
        "Short curly shells close up, self-shadowing only"
    ),
];

/// The default look: black hair, white highlights, deep brown skin, three lights.
pub fn default_look() -> Look {
    Look {
        hair_color: Vec3::new(0.020, 0.013, 0.010),
        spec_color: Vec3::new(1.0, 1.0, 1.0),
        skin_color: Vec3::new(0.12, 0.062, 0.036),
        background: Vec3::new(0.50, 0.52, 0.56),
        illumination: Illumination::default(),
        mode: IlluminationMode::Hair,
        lights: vec![
            Light {
                direction: Vec3::new(0.55, 0.75, 0.65),
                point: false,
                color: Vec3::splat(2.4),
            },
            Light {
                direction: Vec3::new(-0.7, 0.25, 0.4),
                point: false,
                color: Vec3::new(0.45, 0.5, 0.6),
            },
            Light {
                direction: Vec3::new(-0.2, 0.5, -1.0),
                point: false,
                color: Vec3::splat(0.5),
            },
        ],
        ambient: Vec3::splat(0.35),
        scalp_tint: 1.0,
    }
}

/// The paper's straightened style.
pub fn straight_hair() -> StraightHair {
    StraightHair {
        comb: CombParams::default(),
        strands: 68 * 40,
        width: 0.0006,
        length_jitter: 0.08,
        frizz: 0.004,
        taper_start: 0.7,
        deleted: Vec::new(),
        moves: Vec::new(),
        controls: Vec::new(),
    }
}

/// The `bald` base: the default head (a built-in bust), camera, look and shadows, and no
/// hair (so no scalp tint where hair would grow).
pub fn bald() -> Style {
    Style {
        name: "bald".to_string(),
        head: Head::default(),
        head_mesh: super::file::builtin_head(HeadChoice::default()),
        camera: Camera::default(),
        look: Look {
            scalp_tint: 0.0,
            ..default_look()
        },
        layers: Vec::new(),
        shadows: Default::default(),
        seed: 1,
    }
}

/// Looks up a preset by name; the error lists them all.
pub fn preset(name: &str) -> Result<Style> {
    let Some(p) = PRESETS.iter().find(|p| p.name == name) else {
        let names: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
        return Err(Error::Input(format!(
            "unknown style '{name}'; the presets are: {}",
            names.join(", ")
        )));
    };
    if p.source.is_empty() {
        return Ok(bald());
    }
    super::file::parse(p.source, &format!("styles/presets/{name}.toml"))
}
