//! Enums named in style files and on the command line, with one table of names per enum,
//! so the file parser, the printer and the CLI's `--help` read the same names.

use super::{IlluminationMode, ShadowMode};
use crate::model::curly::{CurlyShape, ShellShading};

/// An enum whose values have names (`kajiya-kay`, `shadow-map`).
pub trait Named: Copy + PartialEq + 'static {
    /// Every value: its name, the value, and a line of help.
    const ALL: &'static [(&'static str, Self, &'static str)];

    /// The value's name.
    fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, v, _)| *v == self)
            .map_or("", |(n, _, _)| n)
    }

    /// The value named `name`, if any.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _, _)| *n == name).map(|e| e.1)
    }

    /// Every name, comma-separated, for messages.
    fn names() -> String {
        let names: Vec<&str> = Self::ALL.iter().map(|e| e.0).collect();
        names.join(", ")
    }
}

impl Named for IlluminationMode {
    const ALL: &'static [(&'static str, Self, &'static str)] = &[
        (
            "hair",
            Self::Hair,
            "the paper's combined model (§4), the default",
        ),
        (
            "kajiya-kay",
            Self::KajiyaKay,
            "the original Kajiya-Kay model, eq. (1)",
        ),
        (
            "lambert-phong",
            Self::LambertPhong,
            "Lambert/Phong on tubes (Fig. 6a)",
        ),
        ("unlit", Self::Unlit, "flat colour, no lighting"),
    ];
}

impl Named for ShadowMode {
    const ALL: &'static [(&'static str, Self, &'static str)] = &[
        ("osm", Self::Osm, "opacity shadow maps (Kim & Neumann 2001)"),
        (
            "shadow-map",
            Self::ShadowMap,
            "a classic 2048² depth shadow map with 3×3 PCF, as the paper used",
        ),
        (
            "deep-opacity",
            Self::DeepOpacity,
            "deep opacity maps (Yuksel & Keyser 2008)",
        ),
        ("none", Self::None, "no hair shadows"),
    ];
}

impl Named for ShellShading {
    const ALL: &'static [(&'static str, Self, &'static str)] = &[
        ("unlit", Self::Unlit, "flat colour (Fig. 7a)"),
        (
            "self-shadow",
            Self::SelfShadow,
            "lower layers darkened, no lighting (Fig. 7b)",
        ),
        (
            "full",
            Self::Full,
            "illumination model and self-shadowing (Fig. 7c)",
        ),
    ];
}

impl Named for CurlyShape {
    const ALL: &'static [(&'static str, Self, &'static str)] = &[
        ("short", Self::Short, "a short natural cut of even height"),
        ("afro", Self::Afro, "a rounded afro"),
        (
            "fade",
            Self::Fade,
            "full on top, down to a few millimetres at the sides",
        ),
        (
            "puff",
            Self::Puff,
            "hair gathered into a ball on the back of the crown",
        ),
    ];
}
