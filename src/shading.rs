//! The f64 CPU reference of the combined illumination model, twin of
//! `glsl/common/illumination.glsl`. Tests and docs use it; rendering never does.

use glam::DVec3;

/// Length below which a cross product or L+V of unit vectors counts as zero; shared with
/// `glsl/common/illumination.glsl` through `shared.glsl`.
pub const DEGENERATE: f64 = crate::shared::ILLUM_DEGENERATE as f64;

/// Absorption of eumelanin per unit concentration (pbrt-v3 `hair.cpp`).
pub const EUMELANIN_SIGMA_A: DVec3 = DVec3::new(0.419, 0.697, 1.37);
/// Absorption of pheomelanin per unit concentration (pbrt-v3 `hair.cpp`).
pub const PHEOMELANIN_SIGMA_A: DVec3 = DVec3::new(0.187, 0.4, 1.05);
/// Effective path length through the fibre, in fibre radii, for the diffuse albedo. Chosen so
/// that, under the default key light, black hair (eumelanin 8) is black, dark brown (1.3)
/// has a red albedo near 0.1 and auburn (0.6, 1.6) is a deep red-brown.
pub const MELANIN_PATH: f64 = 4.0;

/// Hair colour from melanin concentrations (beyond the paper): returns (diffuse albedo,
/// specular tint), both linear RGB. Albedo = exp(−σa·d), with σa the concentration-weighted
/// absorption and d = [`MELANIN_PATH`]; the specular tint is white for the cuticle's
/// reflection, pulled a quarter of the way towards a short-path transmission colour, so
/// lighter hair gets a slightly coloured highlight. Both fall monotonically with either
/// concentration.
pub fn melanin_color(eumelanin: f64, pheomelanin: f64) -> (DVec3, DVec3) {
    let sigma = eumelanin.max(0.0) * EUMELANIN_SIGMA_A + pheomelanin.max(0.0) * PHEOMELANIN_SIGMA_A;
    let albedo = (-sigma * MELANIN_PATH).exp();
    let tint = DVec3::ONE * 0.75 + 0.25 * (-sigma * 0.25 * MELANIN_PATH).exp();
    (albedo, tint)
}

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
    /// Multiple scattering in [0, 1]: the share of the light that the hair in front of a
    /// strand blocks (1 − its shadow) which still reaches the strand, scattered forward
    /// through the hair and diffused; a dual-scattering-style term driven by the shadow
    /// maps' depth, which gives dense dark hair depth instead of black. 0: the paper's model.
    pub multiple: f64,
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
            multiple: 0.0,
        }
    }
}

impl Illumination {
    /// Goldman's directional attenuation f_dir. κ = 1 where T×L or T×V vanishes (below
    /// [`DEGENERATE`] for unit vectors), so parallel light or view falls back to reflection.
    pub fn f_dir(&self, t: DVec3, l: DVec3, v: DVec3) -> f64 {
        let (t, l, v) = (t.normalize(), l.normalize(), v.normalize());
        let a = t.cross(l);
        let b = t.cross(v);
        let (la, lb) = (a.length(), b.length());
        let kappa = if la < DEGENERATE || lb < DEGENERATE {
            1.0
        } else {
            (a.dot(b) / (la * lb)).clamp(-1.0, 1.0)
        };
        0.5 * (1.0 + kappa) * self.rho_reflect + 0.5 * (1.0 - kappa) * self.rho_transmit
    }

    /// The diffuse and specular parts of one unit light, each already times f_dir.
    ///
    /// 1 − (T·X)² is computed as |T×X|² for unit vectors: the same value without the
    /// cancellation (and the negative results) that rounding gives near T ∥ X, where the
    /// fractional exponent k/2 would magnify it. Below [`DEGENERATE`] it is exactly 0.
    fn terms(&self, t: DVec3, l: DVec3, v: DVec3) -> (f64, f64) {
        let (t, l, v) = (t.normalize(), l.normalize(), v.normalize());
        let sin2 = |x: DVec3| {
            let s = t.cross(x).length();
            if s < DEGENERATE {
                0.0
            } else {
                s * s
            }
        };
        let diffuse = self.kd * sin2(l).powf(0.5 * self.k);
        // With the light exactly behind the hair from the eye, H is undefined: no highlight.
        let sum = l + v;
        let specular = if sum.length() < DEGENERATE {
            0.0
        } else {
            self.ks * sin2(sum.normalize()).powf(0.5 * self.n)
        };
        let f = self.f_dir(t, l, v);
        (f * diffuse, f * specular)
    }

    /// f_dir · (kd·(1−(T·L)²)^(k/2) + ks·(1−(T·H)²)^(n/2)) for one unit light, no ambient.
    /// The inputs need not be normalized.
    pub fn direct(&self, t: DVec3, l: DVec3, v: DVec3) -> f64 {
        let (d, s) = self.terms(t, l, v);
        d + s
    }

    /// The multiple-scattering weight of one light at a strand its hair shadow lets
    /// `shadow` through to: `multiple · kd · (1 − shadow)`, in the hair colour (the light
    /// has crossed hair, so it comes out tinted and without direction).
    pub fn multiple_scattering(&self, shadow: f64) -> f64 {
        self.multiple * self.kd * (1.0 - shadow.clamp(0.0, 1.0))
    }

    /// [`Illumination::shade`] under `(direction to light, intensity, hair shadow)`
    /// triples: each light's direct terms times its shadow, plus its multiple scattering.
    pub fn shade_shadowed(
        &self,
        t: DVec3,
        v: DVec3,
        colors: HairColors,
        lights: &[(DVec3, DVec3, f64)],
    ) -> DVec3 {
        let mut c = self.ka * colors.ambient * colors.hair;
        for &(l, li, shadow) in lights {
            let (d, s) = self.terms(t, l, v);
            c += ((d * colors.hair + s * colors.specular) * shadow
                + self.multiple_scattering(shadow) * colors.hair)
                * li;
        }
        c
    }

    /// Linear RGB radiance of a strand under `(direction to light, intensity)` pairs:
    /// ambient, diffuse in the hair colour, specular in the specular colour.
    pub fn shade(
        &self,
        t: DVec3,
        v: DVec3,
        colors: HairColors,
        lights: &[(DVec3, DVec3)],
    ) -> DVec3 {
        let mut c = self.ka * colors.ambient * colors.hair;
        for &(l, li) in lights {
            let (d, s) = self.terms(t, l, v);
            c += (d * colors.hair + s * colors.specular) * li;
        }
        c
    }
}

/// Colours that [`Illumination::shade`] needs, linear RGB.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HairColors {
    /// Hair colour (multiplies ambient and diffuse).
    pub hair: DVec3,
    /// Specular colour.
    pub specular: DVec3,
    /// Ambient light La.
    pub ambient: DVec3,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiple_scattering_returns_the_blocked_light_in_the_hair_colour() {
        // multiple 0.5, kd 0.6, shadow 0.2: 0.5 · 0.6 · 0.8 = 0.24 of the light, tinted.
        let m = Illumination {
            multiple: 0.5,
            ..Default::default()
        };
        assert!((m.multiple_scattering(0.2) - 0.24).abs() < 1e-12);
        // Out-of-range shadows clamp; unshadowed hair gets none.
        assert_eq!(m.multiple_scattering(1.5), 0.0);
        assert!((m.multiple_scattering(-1.0) - 0.3).abs() < 1e-12);
        let colors = HairColors {
            hair: DVec3::new(0.2, 0.1, 0.05),
            specular: DVec3::ONE,
            ambient: DVec3::splat(0.3),
        };
        let (t, v, l) = (DVec3::X, DVec3::Z, DVec3::new(0.0, 1.0, 1.0));
        let li = DVec3::splat(2.0);
        // Unshadowed, it is the paper's model.
        let lit = m.shade_shadowed(t, v, colors, &[(l, li, 1.0)]);
        assert!((lit - m.shade(t, v, colors, &[(l, li)])).length() < 1e-12);
        // Fully shadowed: ambient plus multiple · kd of the light, in the hair colour.
        let dark = m.shade_shadowed(t, v, colors, &[(l, li, 0.0)]);
        let expected = m.ka * colors.ambient * colors.hair + 0.3 * colors.hair * li;
        assert!((dark - expected).length() < 1e-12, "{dark} vs {expected}");
    }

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
    fn tangent_parallel_to_light_gives_no_diffuse() {
        // T ∥ L: 1 − (T·L)² = 0 → no diffuse; κ = 1 by definition. V ⟂ T: H = (L+V)/√2,
        // T·H = 1/√2 → specular ks·(1/2)^(n/2) = ks/4 for n = 4.
        let m = Illumination {
            n: 4.0,
            ..Default::default()
        };
        let got = m.direct(DVec3::X, DVec3::X * 3.0, DVec3::Y);
        let expected = m.ks * 0.25;
        assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
        assert_eq!(m.f_dir(DVec3::X, DVec3::X, DVec3::Y), 1.0);
    }

    #[test]
    fn transmission_matters_when_light_and_view_are_on_opposite_sides() {
        // T = x, L = (0, 1, 1)/√2, V = (0, −1, 0): T×L = (0, −1, 1)/√2, T×V = (0, 0, −1),
        // κ = −1/√2 < 0. With ρ_reflect = 0.2, ρ_transmit = 0.9:
        // f_dir = (1 − 1/√2)/2 · 0.2 + (1 + 1/√2)/2 · 0.9.
        let m = Illumination {
            rho_reflect: 0.2,
            rho_transmit: 0.9,
            ..Default::default()
        };
        let l = DVec3::new(0.0, 1.0, 1.0);
        let v = DVec3::NEG_Y;
        let r = 1.0 / 2f64.sqrt();
        let f = (1.0 - r) / 2.0 * 0.2 + (1.0 + r) / 2.0 * 0.9;
        assert!((m.f_dir(DVec3::X, l, v) - f).abs() < 1e-12);
        // T ⟂ L and T ⟂ V: both terms are full, so direct = f_dir · (kd + ks·(1 − 0)^(n/2)).
        assert!((m.direct(DVec3::X, l, v) - f * (m.kd + m.ks)).abs() < 1e-12);
        // Opaque black hair transmits nothing here.
        let black = Illumination::default();
        assert!(black.f_dir(DVec3::X, l, v) < 0.15);
    }

    #[test]
    fn equal_rhos_make_direction_irrelevant() {
        // ρ_reflect = ρ_transmit = 0.5: f_dir = 0.5 whatever κ is.
        let m = Illumination {
            rho_reflect: 0.5,
            rho_transmit: 0.5,
            ..Default::default()
        };
        for (l, v) in [
            (DVec3::Y, DVec3::Y),
            (DVec3::Y, DVec3::NEG_Y),
            (DVec3::Z, DVec3::Y),
        ] {
            assert!((m.f_dir(DVec3::X, l, v) - 0.5).abs() < 1e-15);
        }
        assert!((m.direct(DVec3::X, DVec3::Y, DVec3::Y) - 0.5 * (m.kd + m.ks)).abs() < 1e-12);
    }

    #[test]
    fn degenerate_inputs_stay_finite() {
        let m = Illumination {
            rho_transmit: 0.3,
            ..Default::default()
        };
        for (t, l, v) in [
            (DVec3::X, DVec3::X, DVec3::X),
            (DVec3::X, DVec3::Y, DVec3::NEG_Y),
            (DVec3::X, DVec3::NEG_X, DVec3::X),
            (DVec3::new(1.0, 1e-9, 0.0), DVec3::X, DVec3::Y),
        ] {
            let d = m.direct(t, l, v);
            assert!(d.is_finite() && d >= 0.0, "{t} {l} {v} → {d}");
        }
    }

    #[test]
    fn melanin_is_monotone_and_presets_read_right() {
        let (black, _) = melanin_color(8.0, 0.0);
        let (brown, _) = melanin_color(1.3, 0.0);
        assert!(black.max_element() < 0.01, "black {black}");
        assert!(
            brown.x > brown.y && brown.y > brown.z && (0.05..0.2).contains(&brown.x),
            "brown {brown}"
        );
        let mut last = DVec3::splat(2.0);
        for c in [0.0, 0.5, 1.0, 2.0, 4.0, 8.0] {
            let (a, s) = melanin_color(c, 0.3);
            assert!(a.cmplt(last).all() && s.max_element() <= 1.0);
            last = a;
        }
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
