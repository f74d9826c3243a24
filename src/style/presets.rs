//! Built-in hairstyles: style files under `styles/presets/`, built into the binary, over
//! the `bald` base defined here (the defaults every style file starts from).

use crate::model::head::Head;
use crate::model::heads::HeadChoice;
use crate::render::camera::Camera;
use crate::render::scene::{Look, Scene};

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

/// The `bald` base: the default head (a built-in bust), camera, look and shadows, and no
/// hair (so no scalp tint where hair would grow).
pub fn bald() -> Scene {
    Scene {
        name: "bald".to_string(),
        head: Head::default(),
        head_mesh: crate::model::obj_head::HeadMesh::builtin(HeadChoice::default()),
        camera: Camera::default(),
        look: Look {
            scalp_tint: 0.0,
            ..Look::default()
        },
        layers: Vec::new(),
        shadows: Default::default(),
        seed: 1,
    }
}
