//! What forms drawn as strands share: how many of them a light's maps draw, and their bytes.

/// From this level of detail on, the stray hairs standing out of shells and locs are not
/// drawn: millimetres long, they are under a pixel there, and each costs a strand.
pub const NO_STRAYS_LOD: u32 = 2;

pub use crate::render::strand_pass::LIGHT_STRAND_STRIDE;

/// The same for stray hairs (loc fuzz, frizz): a few millimetres of hair a hair wide each,
/// scattered about the surface they stand out of, they add a faint even haze to the maps,
/// gathered into fewer, wider lines as well as into many (locs' images against none at
/// all in the maps: FLIP 0.0003–0.0008). They were 28 of locs' 48 ms of light maps at
/// 640×360 at four strays a line (measured at 649ca1c, 2026-12-24).
pub const LIGHT_STRAY_STRIDE: u32 = 16;

/// Fewest strands the opacity maps draw of a form, so that a sparse one (control hairs, a
/// few locks) keeps each strand's own shadow.
pub const LIGHT_MIN_STRANDS: u32 = 512;

/// One strand in how many of `count` the opacity maps draw. Each drawn is widened by the
/// stride (ribbon width times coverage is what a strand adds to a slice), so the maps hold
/// the same opacity, gathered into fewer lines: the camera reads them filtered, over
/// texels about as wide as a strand (0.625 mm at 1024 texels; straight strands are 0.6 mm),
/// and cannot tell the difference (FLIP mean 0.003–0.005 for `straight`, 640×360 and
/// 1920×1080, front, side and back), while the maps' vertex work falls by the stride.
pub fn light_strand_stride(count: u32, most: u32) -> u32 {
    let mut stride = most;
    while stride > 1 && count / stride < LIGHT_MIN_STRANDS {
        stride /= 2;
    }
    stride
}

/// Bytes of `count` expanded strands.
pub fn strand_bytes(count: u32) -> u64 {
    count as u64 * crate::shared::STRAND_POINTS as u64 * 16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_maps_keep_sparse_strands_whole() {
        // straight's 2,720 strands: one in four (680 drawn).
        let most = LIGHT_STRAND_STRIDE;
        assert_eq!(light_strand_stride(2720, most), 4);
        // 1,500 would leave 375 at four: one in two (750).
        assert_eq!(light_strand_stride(1500, most), 2);
        // Control hairs and a few locks: every one.
        assert_eq!(light_strand_stride(900, most), 1);
        assert_eq!(light_strand_stride(0, most), 1);
        // Locs' 16,000 strays: one in sixteen (1,000); 6,000 would leave 375: one in eight.
        assert_eq!(light_strand_stride(16000, LIGHT_STRAY_STRIDE), 16);
        assert_eq!(light_strand_stride(6000, LIGHT_STRAY_STRIDE), 8);
    }
}
