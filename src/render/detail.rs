//! Levels of detail: how much geometry the camera passes draw (docs/ARCHITECTURE.md).

/// A camera's wisp may skip every second ring, and a curled strand every second point,
/// where that moves its surface by at most this many pixels
/// ([`chord_error_m`](crate::render::forms::braids::rings::chord_error_m),
/// [`skip_error_m`](crate::render::strand_pass::skip_error_m)): twists and locs, whose
/// centres wind close about the spine, at 640×360 (0.2–0.45 px); `jumbo-braids` (2.6 px
/// there) would turn jagged.
pub const CHORD_ERROR_PIXELS: f32 = 0.5;

/// How much geometry a camera pass draws. Each level of detail about halves a frame's
/// triangles: one strand in 2^lod (each as wide as those it stands for); braid and twist
/// wisps with fewer rings along and sides around, and tubes in their place at the last
/// level; half the shells per level, without fins from level 2; a head mesh allowed twice
/// the error per level (`HeadBuffers::level`). The light maps are always drawn at full
/// detail.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Detail {
    /// 0: everything (what `afrohair render` draws); at most [`Detail::MAX_LOD`].
    pub lod: u32,
}

impl Detail {
    /// Full detail.
    pub const FULL: Detail = Detail { lod: 0 };
    /// The coarsest level.
    pub const MAX_LOD: u32 = 3;

    /// One strand in this many is drawn.
    pub fn strand_stride(&self) -> u32 {
        1 << self.lod.min(Self::MAX_LOD)
    }
}
