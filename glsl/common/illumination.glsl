// The paper's combined hair illumination model (§4), the only implementation on the GPU.
// src/shading.rs is its f64 CPU twin.
//
//   I = ka·La + Σ f_dir·(kd·(1−(T·L)²)^(k/2) + ks·(1−(T·H)²)^(n/2))·Li
//   f_dir = ((1+κ)/2)·ρ_reflect + ((1−κ)/2)·ρ_transmit,  κ = cos∠(T×L, T×V)
#ifndef AFROHAIR_ILLUMINATION_GLSL
#define AFROHAIR_ILLUMINATION_GLSL

struct HairMaterial {
    float ka, kd, ks, n, k, rho_reflect, rho_transmit;
};

// Goldman's directional attenuation; κ = 1 when T×L or T×V vanishes.
float hair_f_dir(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    vec3 a = cross(t, l), b = cross(t, v);
    float la = length(a), lb = length(b);
    float kappa = (la < 1e-6 || lb < 1e-6) ? 1.0 : clamp(dot(a, b) / (la * lb), -1.0, 1.0);
    return 0.5 * (1.0 + kappa) * m.rho_reflect + 0.5 * (1.0 - kappa) * m.rho_transmit;
}

// Diffuse and specular parts of one unit light, before colours: x = diffuse, y = specular.
vec2 hair_direct(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    t = normalize(t); l = normalize(l); v = normalize(v);
    vec3 h = normalize(l + v);
    float tl = dot(t, l), th = dot(t, h);
    float diffuse = m.kd * pow(max(1.0 - tl * tl, 0.0), 0.5 * m.k);
    float specular = m.ks * pow(max(1.0 - th * th, 0.0), 0.5 * m.n);
    return hair_f_dir(m, t, l, v) * vec2(diffuse, specular);
}

// Kajiya-Kay, eq. (1): kd·sin θ + ks·cos^n(φ+θ−π), with θ, φ the angles from T to L and V.
vec2 kajiya_kay(HairMaterial m, vec3 t, vec3 l, vec3 v) {
    t = normalize(t); l = normalize(l); v = normalize(v);
    float tl = clamp(dot(t, l), -1.0, 1.0), tv = clamp(dot(t, v), -1.0, 1.0);
    float sin_tl = sqrt(max(1.0 - tl * tl, 0.0)), sin_tv = sqrt(max(1.0 - tv * tv, 0.0));
    // cos(φ+θ−π) = −cos(φ+θ) = sinθ sinφ − cosθ cosφ, with θ = ∠(T,L), φ = ∠(T,V).
    float c = max(sin_tl * sin_tv - tl * tv, 0.0);
    return vec2(m.kd * sin_tl, m.ks * pow(c, m.n));
}

#endif
