//! Cem Yuksel's `.hair` format (cyHairFile): a 128-byte little-endian header, then the
//! arrays its flags announce, in this order: segments per strand (u16), points (3 × f32),
//! thickness (f32 per point), transparency (f32 per point), colour (3 × f32 per point).
//!
//! Header: "HAIR", strand count, total point count, flags, default segments, default
//! thickness, default transparency, default colour (3 × f32), 88 bytes of information.

use crate::error::{Error, Result};
use glam::Vec3;

/// Size of the header in bytes.
pub const HEADER_BYTES: usize = 128;
/// Flag: a segment count per strand follows the header.
pub const HAS_SEGMENTS: u32 = 1;
/// Flag: the point array is present (always, for a useful file).
pub const HAS_POINTS: u32 = 2;
/// Flag: one thickness per point.
pub const HAS_THICKNESS: u32 = 4;
/// Flag: one transparency per point.
pub const HAS_TRANSPARENCY: u32 = 8;
/// Flag: one RGB colour per point.
pub const HAS_COLOR: u32 = 16;
const INFO_BYTES: usize = 88;
/// The default transparency written: in the format, 0 is opaque and 1 invisible.
pub const OPAQUE: f32 = 0.0;

/// `flat` cut into runs of `lengths`.
fn split<T>(flat: Vec<T>, lengths: &[usize]) -> Vec<Vec<T>> {
    let mut it = flat.into_iter();
    lengths
        .iter()
        .map(|&n| it.by_ref().take(n).collect())
        .collect()
}

/// A hair model: polylines, with optional per-point thickness and colour.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HairModel {
    /// Each strand's points, root first.
    pub strands: Vec<Vec<Vec3>>,
    /// Per-point thickness, strand by strand (empty: `default_thickness` everywhere).
    pub thickness: Vec<Vec<f32>>,
    /// Per-point RGB, strand by strand (empty: `default_color`).
    pub color: Vec<Vec<Vec3>>,
    /// Thickness where there is no array.
    pub default_thickness: f32,
    /// Colour where there is no array.
    pub default_color: Vec3,
    /// The header's free text.
    pub info: String,
}

impl HairModel {
    /// Total points of all strands.
    pub fn point_count(&self) -> usize {
        self.strands.iter().map(Vec::len).sum()
    }

    /// The file's bytes: segment counts, points, and thickness and colour when present.
    /// Every strand needs 1 to 65,536 points (segment counts are u16).
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        if let Some(i) = self
            .strands
            .iter()
            .position(|s| s.is_empty() || s.len() > 65_536)
        {
            return Err(Error::Input(format!(
                ".hair export: strand {i} has {} points; the format allows 1 to 65536",
                self.strands[i].len()
            )));
        }
        let mut flags = HAS_SEGMENTS | HAS_POINTS;
        if !self.thickness.is_empty() {
            flags |= HAS_THICKNESS;
        }
        if !self.color.is_empty() {
            flags |= HAS_COLOR;
        }
        let mut out = Vec::with_capacity(HEADER_BYTES + self.point_count() * 28);
        out.extend_from_slice(b"HAIR");
        for v in [self.strands.len() as u32, self.point_count() as u32, flags] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        let default_segments = self.strands.first().map_or(0, |s| s.len() as u32 - 1);
        out.extend_from_slice(&default_segments.to_le_bytes());
        for v in [self.default_thickness, OPAQUE]
            .into_iter()
            .chain(self.default_color.to_array())
        {
            out.extend_from_slice(&v.to_le_bytes());
        }
        let mut info = [0u8; INFO_BYTES];
        let text = self.info.as_bytes();
        let n = text.len().min(INFO_BYTES - 1);
        info[..n].copy_from_slice(&text[..n]);
        out.extend_from_slice(&info);
        debug_assert_eq!(out.len(), HEADER_BYTES);
        for s in &self.strands {
            out.extend_from_slice(&((s.len() - 1) as u16).to_le_bytes());
        }
        for p in self.strands.iter().flatten() {
            for c in p.to_array() {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        for t in self.thickness.iter().flatten() {
            out.extend_from_slice(&t.to_le_bytes());
        }
        for c in self.color.iter().flatten() {
            for v in c.to_array() {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
        Ok(out)
    }

    /// Reads a file's bytes; `origin` names it in errors. Checks the signature, that the
    /// counts agree, and that the arrays the flags announce are all there.
    // Long: the header fields and arrays in the order the format lays them out.
    pub fn from_bytes(bytes: &[u8], origin: &str) -> Result<HairModel> {
        let bad = |what: String| Error::Input(format!("{origin}: not a valid .hair file: {what}"));
        if bytes.len() < HEADER_BYTES {
            return Err(bad(format!(
                "{} bytes, shorter than the 128-byte header",
                bytes.len()
            )));
        }
        if &bytes[..4] != b"HAIR" {
            return Err(bad("the file does not start with \"HAIR\"".into()));
        }
        let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let f32_at = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let (strands, points, flags, default_segments) = (
            u32_at(4) as usize,
            u32_at(8) as usize,
            u32_at(12),
            u32_at(16) as usize,
        );
        let default_thickness = f32_at(20);
        let default_color = Vec3::new(f32_at(28), f32_at(32), f32_at(36));
        let info_raw = &bytes[40..HEADER_BYTES];
        let info_end = info_raw.iter().position(|&b| b == 0).unwrap_or(INFO_BYTES);
        let info = String::from_utf8_lossy(&info_raw[..info_end]).into_owned();
        if flags & HAS_POINTS == 0 {
            return Err(bad("the header's flags say there are no points".into()));
        }
        let mut need = HEADER_BYTES as u64;
        if flags & HAS_SEGMENTS != 0 {
            need += 2 * strands as u64;
        }
        need += 12 * points as u64;
        for (flag, per_point) in [(HAS_THICKNESS, 4), (HAS_TRANSPARENCY, 4), (HAS_COLOR, 12)] {
            if flags & flag != 0 {
                need += per_point * points as u64;
            }
        }
        if (bytes.len() as u64) < need {
            return Err(bad(format!(
                "the header announces {strands} strands and {points} points ({need} bytes), the file has {}",
                bytes.len()
            )));
        }
        let mut at = HEADER_BYTES;
        let lengths: Vec<usize> = if flags & HAS_SEGMENTS != 0 {
            let l = (0..strands)
                .map(|i| {
                    u16::from_le_bytes([bytes[at + 2 * i], bytes[at + 2 * i + 1]]) as usize + 1
                })
                .collect();
            at += 2 * strands;
            l
        } else {
            // Without a segment array every strand has the default length: check the
            // counts agree before allocating one length per strand.
            if strands as u64 * (default_segments as u64 + 1) != points as u64 {
                return Err(bad(format!(
                    "{strands} strands of {} points each are not the header's {points} points",
                    default_segments + 1
                )));
            }
            vec![default_segments + 1; strands]
        };
        let total: usize = lengths.iter().sum();
        if total != points {
            return Err(bad(format!(
                "the segment counts add up to {total} points, the header says {points}"
            )));
        }
        let vec3s = |at: &mut usize| {
            let v: Vec<Vec3> = (0..points)
                .map(|k| {
                    let o = *at + 12 * k;
                    Vec3::new(f32_at(o), f32_at(o + 4), f32_at(o + 8))
                })
                .collect();
            *at += 12 * points;
            v
        };
        let floats = |at: &mut usize| {
            let v: Vec<f32> = (0..points).map(|k| f32_at(*at + 4 * k)).collect();
            *at += 4 * points;
            v
        };
        let flat_points = vec3s(&mut at);
        if let Some(k) = flat_points.iter().position(|p| !p.is_finite()) {
            return Err(bad(format!("point {k} is not a finite number")));
        }
        let thickness = if flags & HAS_THICKNESS != 0 {
            split(floats(&mut at), &lengths)
        } else {
            Vec::new()
        };
        if flags & HAS_TRANSPARENCY != 0 {
            at += 4 * points;
        }
        let color = if flags & HAS_COLOR != 0 {
            split(vec3s(&mut at), &lengths)
        } else {
            Vec::new()
        };
        Ok(HairModel {
            strands: split(flat_points, &lengths),
            thickness,
            color,
            default_thickness,
            default_color,
            info,
        })
    }

    /// Reads a `.hair` file.
    pub fn load(path: &std::path::Path) -> Result<HairModel> {
        let bytes = std::fs::read(path).map_err(|source| Error::Io {
            action: "read",
            path: path.to_path_buf(),
            source,
        })?;
        HairModel::from_bytes(&bytes, &path.display().to_string())
    }
}
