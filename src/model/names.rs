//! Enums named in style files and on the command line, with one table of names per enum,
//! so the file parser, the printer and the CLI's `--help` read the same names.

use super::curly::{CurlyShape, ShellShading};
use super::heads::HeadChoice;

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

    /// The value `key` names `name` (`shadows.mode = "shadow-map"`), or an error for `key`
    /// that lists the names allowed.
    fn from_key(key: &str, name: &str) -> crate::error::Result<Self> {
        Self::from_name(name).ok_or_else(|| {
            crate::error::Error::Input(format!(
                "{key}: '{name}' is not allowed; use one of {}",
                Self::names()
            ))
        })
    }

    /// Every name, comma-separated, for messages.
    fn names() -> String {
        let names: Vec<&str> = Self::ALL.iter().map(|e| e.0).collect();
        names.join(", ")
    }
}

/// Implements [`Named`] from one line per value: `"name" => Variant: "help"`.
macro_rules! named {
    ($($ty:ident { $($name:literal => $value:ident: $help:literal;)* })*) => {
        $(
            impl $crate::model::names::Named for $ty {
                const ALL: &'static [(&'static str, Self, &'static str)] =
                    &[$(($name, Self::$value, $help)),*];
            }
        )*
    };
}
pub(crate) use named;

named! {
    ShellShading {
        "unlit" => Unlit: "flat colour (Fig. 7a)";
        "self-shadow" => SelfShadow: "lower layers darkened, no lighting (Fig. 7b)";
        "full" => Full: "illumination model and self-shadowing (Fig. 7c)";
    }
    HeadChoice {
        "female" => Female: "a young African woman's bust (MakeHuman, CC0)";
        "male" => Male: "a young African man's bust (MakeHuman, CC0)";
        "procedural" => Procedural: "the procedural mannequin head";
    }
    CurlyShape {
        "short" => Short: "a short natural cut of even height (a TWA at 2–3 cm)";
        "afro" => Afro: "a round afro, down over the ears to the nape";
        "tapered" => Tapered: "full and round on top, tapering to short at the sides and nape";
        "high-top" => HighTop: "a tall flat top over sides faded to the skin";
        "fade" => Fade: "full on top, with a visible gradient to the skin at the sides and nape";
        "puff" => Puff: "hair gathered into a ball on the back of the crown";
        "puffs" => Puffs: "two puffs, one on each side of the crown";
    }
}
