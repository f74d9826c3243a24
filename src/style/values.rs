//! The command line's compound values, parsed into style types. Errors are text for the
//! argument parser to print beside the flag's name.

use crate::render::forms::straight::PointMove;
use crate::render::scene::Light;
use glam::Vec3;

/// `x,y,z`: three finite numbers (`--light-dir`, `--ambient`, colours).
pub fn parse_vec3(s: &str) -> std::result::Result<Vec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected three numbers x,y,z, got '{s}'"));
    }
    let mut v = [0.0f32; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p
            .trim()
            .parse()
            .map_err(|_| format!("'{p}' is not a number"))?;
        if !slot.is_finite() {
            return Err(format!("'{p}' is not a finite number"));
        }
    }
    Ok(Vec3::from(v))
}

/// `KIND:x,y,z[:r,g,b]` with KIND `dir` (or `directional`) or `point` (`--light`).
pub fn parse_light(s: &str) -> std::result::Result<Light, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let point = match parts[0] {
        "dir" | "directional" => false,
        "point" => true,
        k => {
            return Err(format!(
                "light kind '{k}' is not dir or point (dir:x,y,z[:r,g,b])"
            ))
        }
    };
    if parts.len() < 2 || parts.len() > 3 {
        return Err(format!("expected KIND:x,y,z[:r,g,b], got '{s}'"));
    }
    let direction = parse_vec3(parts[1])?;
    let color = parts
        .get(2)
        .map_or(Ok(Vec3::splat(2.0)), |c| parse_vec3(c))?;
    Ok(Light {
        direction,
        point,
        color,
    })
}

/// `STRAND:POINT:dx,dy,dz`, the offset in millimetres (`--move-point`).
pub fn parse_move(s: &str) -> std::result::Result<PointMove, String> {
    let mut it = s.splitn(3, ':');
    let (Some(strand), Some(point), Some(offset)) = (it.next(), it.next(), it.next()) else {
        return Err(format!("expected STRAND:POINT:dx,dy,dz, got '{s}'"));
    };
    Ok(PointMove {
        strand: strand
            .trim()
            .parse()
            .map_err(|_| format!("strand '{strand}' is not an index"))?,
        point: point
            .trim()
            .parse()
            .map_err(|_| format!("point '{point}' is not an index"))?,
        offset: parse_vec3(offset)? / 1000.0,
    })
}
