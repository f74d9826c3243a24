//! The built-in heads: busts made by `tools/make-heads` from MakeHuman's CC0 base mesh with
//! its African young-adult targets (`assets/heads/`, see its NOTICE.md), built into the
//! binary. Each OBJ carries smooth normals, and per vertex a colour whose red channel is
//! the scalp mask (an anatomical hairline) and whose green channel says what the surface
//! is (0 skin, 0.5 eye, 1 the bust's flat cut).

/// Which head a style is drawn on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HeadChoice {
    /// The procedural signed-distance head (afrohair's first, a mannequin).
    Procedural,
    /// A young African woman's bust: the default.
    #[default]
    Female,
    /// A young African man's bust.
    Male,
}

impl HeadChoice {
    /// The built-in OBJ of a real head; `None` for the procedural one.
    pub fn obj(self) -> Option<&'static [u8]> {
        match self {
            HeadChoice::Procedural => None,
            HeadChoice::Female => Some(include_bytes!("../../assets/heads/female.obj")),
            HeadChoice::Male => Some(include_bytes!("../../assets/heads/male.obj")),
        }
    }
}
