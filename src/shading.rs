//! The f64 CPU reference of the combined illumination model, twin of
//! `glsl/common/illumination.glsl`. Tests and docs use it; rendering never does.

use glam::DVec3;

/// Parameters of the paper's combined model (§4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Illumination {
    /// Ambient coefficient.
    pub ka: f64,
    /// Diffuse coefficient.
    pub kd: f64,
    /// Specular coefficient.
    pub ks: f64,
    /// Phong exponent of the specular term.
    pub n: f64,
    /// Banks' excess-brightness exponent of the diffuse term.
    pub k: f64,
    /// Backward scattering ρ_reflect in [0, 1].
    pub rho_reflect: f64,
    /// Forward scattering ρ_transmit in [0, 1].
    pub rho_transmit: f64,
}

impl Default for Illumination {
    /// Black, opaque African hair: k = 4.7635 (Banks), ρ_reflect = 1, ρ_transmit = 0;
    /// ka = 0.15, kd = 0.6, ks = 0.3, n = 80.
    fn default() -> Self {
        Illumination {
            ka: 0.15,
            kd: 0.6,
            ks: 0.3,
            n: 80.0,
            k: 4.7635,
            rho_reflect: 1.0,
            rho_transmit: 0.0,
        }
    }
}

impl Illumination {
    /// Goldman's directional attenuation f_dir, with κ = 1 where T×L or T×V vanishes.
    pub fn f_dir(&self, t: DVec3, l: DVec3, v: DVec3) -> f64 {
        let a = t.cross(l);
        let b = t.cross(v);
        let (la, lb) = (a.length(), b.length());
        let kappa = if la < 1e-12 || lb < 1e-12 {
            1.0
        } else {
            (a.dot(b) / (la * lb)).clamp(-1.0, 1.0)
        };
        0.5 * (1.0 + kappa) * self.rho_reflect + 0.5 * (1.0 - kappa) * self.rho_transmit
    }

    /// f_dir · (kd·(1−(T·L)²)^(k/2) + ks·(1−(T·H)²)^(n/2)) for one unit light, no ambient.
    /// The inputs need not be normalized.
    pub fn direct(&self, t: DVec3, l: DVec3, v: DVec3) -> f64 {
        let (t, l, v) = (t.normalize(), l.normalize(), v.normalize());
        let h = (l + v).normalize();
        let tl = t.dot(l);
        let th = t.dot(h);
        let diffuse = self.kd * (1.0 - tl * tl).max(0.0).powf(0.5 * self.k);
        let specular = self.ks * (1.0 - th * th).max(0.0).powf(0.5 * self.n);
        self.f_dir(t, l, v) * (diffuse + specular)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perpendicular_light_and_view_give_full_terms() {
        // T = x, L = y, V = y: T·L = 0, H = y, T·H = 0, κ = 1 → kd + ks.
        let m = Illumination::default();
        let got = m.direct(DVec3::X, DVec3::Y, DVec3::Y);
        assert!((got - (m.kd + m.ks)).abs() < 1e-12, "{got}");
    }

    #[test]
    fn opposite_sides_kill_reflection_for_opaque_hair() {
        // L and V on opposite sides of the hair: T×L = −T×V, κ = −1, f_dir = ρ_transmit = 0.
        let m = Illumination::default();
        assert_eq!(m.f_dir(DVec3::X, DVec3::Y, DVec3::NEG_Y), 0.0);
        // Parallel light: κ defined as 1.
        assert_eq!(m.f_dir(DVec3::X, DVec3::X, DVec3::Y), 1.0);
    }

    #[test]
    fn diffuse_exponent_matches_hand_value() {
        // T·L = cos 60° = 0.5 → (1 − 0.25)^(k/2) = 0.75^2.38175.
        let m = Illumination {
            ks: 0.0,
            ..Default::default()
        };
        let l = DVec3::new(0.5, 3f64.sqrt() / 2.0, 0.0);
        let expected = m.kd * 0.75f64.powf(4.7635 / 2.0);
        assert!((m.direct(DVec3::X, l, l) - expected).abs() < 1e-12);
    }
}
