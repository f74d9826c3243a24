// The paper's combined hair illumination model (§4), the only implementation on the GPU.
// src/shading.rs is its f64 CPU twin; the parity test holds them together.
//
//   I = ka·La + Σ f_dir·(kd·(1−(T·L)²)^(k/2) + ks·(1−(T·H)²)^(n/2))·Li
//   f_dir = ((1+κ)/2)·ρ_reflect + ((1−κ)/2)·ρ_transmit,  κ = cos∠(T×L, T×V)
#ifndef AFROHAIR_ILLUMINATION_GLSL
#define AFROHAIR_ILLUMINATION_GLSL
#include "shared.glsl"

struct HairMaterial {
    float ka, kd, ks, n, k, rho_reflect, rho_transmit;
};

// Goldman's directional attenuation for unit t, l, v; κ = 1 when T×L or T×V vanishes.
float hair_f_dir(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    vec3 a = cross(t, l), b = cross(t, v);
    float la = length(a), lb = length(b);
    float kappa = (la < ILLUM_DEGENERATE || lb < ILLUM_DEGENERATE) ? 1.0 : clamp(dot(a, b) / (la * lb), -1.0, 1.0);
    return 0.5 * (1.0 + kappa) * m.rho_reflect + 0.5 * (1.0 - kappa) * m.rho_transmit;
}

// 1 − (T·X)² for unit vectors, computed as |T×X|² to avoid cancellation near T ∥ X (and
// negative values); exactly 0 below ILLUM_DEGENERATE. Twin of Illumination::terms.
float hair_sin2(vec3 t, vec3 x) {
    float s = length(cross(t, x));
    return s < ILLUM_DEGENERATE ? 0.0 : s * s;
}

// The parts of one light that vary slowly along a strand: the diffuse term times f_dir
// (x) and f_dir itself (y), for unit t, l and v.
vec2 hair_direct_smooth(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    float f_dir = hair_f_dir(m, t, l, v);
    return vec2(f_dir * (m.kd * pow(hair_sin2(t, l), 0.5 * m.k)), f_dir);
}

// T·H, the cosine the highlight's lobe is a function of, for unit t, l and v: 1 (no
// highlight) where L = −V exactly and H is undefined.
float hair_half_cos(vec3 t, vec3 l, vec3 v) {
    vec3 sum = l + v;
    return length(sum) < ILLUM_DEGENERATE ? 1.0 : dot(t, normalize(sum));
}

// The specular term before f_dir, ks·(1−(T·H)²)^(n/2), from sin2 = 1−(T·H)². Its lobe is
// narrow: unlike the rest it must be evaluated where it is seen.
float hair_highlight(HairMaterial m, float sin2) {
    return m.ks * pow(sin2, 0.5 * m.n);
}

// Diffuse (x) and specular (y) parts of one unit light, each times f_dir. Inputs need not
// be normalized. With L = −V exactly, H is undefined and there is no highlight.
vec2 hair_direct(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    t = normalize(t); l = normalize(l); v = normalize(v);
    vec2 smooth_part = hair_direct_smooth(m, t, l, v);
    vec3 sum = l + v;
    float sin2 = length(sum) < ILLUM_DEGENERATE ? 0.0 : hair_sin2(t, normalize(sum));
    return vec2(smooth_part.x, smooth_part.y * hair_highlight(m, sin2));
}

// Multiple scattering (twin of Illumination::multiple_scattering): of the light the hair in
// front blocks (1 − shadow), the share `multiple` still arrives, scattered forward through
// the hair, diffuse and in the hair colour. Driven by the shadow maps' depth, it gives dense
// dark hair depth; `multiple` = 0 is the paper's model.
float hair_multiple(HairMaterial m, float multiple, float shadow) {
    return multiple * m.kd * (1.0 - clamp(shadow, 0.0, 1.0));
}

// Kajiya-Kay, eq. (1): kd·sin θ + ks·cos^n(φ+θ−π), θ = ∠(T,L), φ = ∠(T,V); its highlight
// is brightest where V lies on the cone of mirror directions of L about the strand.
vec2 kajiya_kay(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    t = normalize(t); l = normalize(l); v = normalize(v);
    float tl = clamp(dot(t, l), -1.0, 1.0), tv = clamp(dot(t, v), -1.0, 1.0);
    float sin_tl = sqrt(max(1.0 - tl * tl, 0.0)), sin_tv = sqrt(max(1.0 - tv * tv, 0.0));
    // cos(φ+θ−π) = sin θ sin φ − cos θ cos φ.
    float c = max(sin_tl * sin_tv - tl * tv, 0.0);
    return vec2(m.kd * sin_tl, m.ks * pow(c, m.n));
}

// Lambert/Phong on a real surface normal n (the tubes of Fig. 6a).
vec2 lambert_phong(HairMaterial m, vec3 n, vec3 l, vec3 v) {
    n = normalize(n); l = normalize(l); v = normalize(v);
    float diffuse = m.kd * max(dot(n, l), 0.0);
    vec3 r = reflect(-l, n);
    float specular = dot(n, l) > 0.0 ? m.ks * pow(max(dot(r, v), 0.0), m.n) : 0.0;
    return vec2(diffuse, specular);
}

#endif
