#version 460
// Skin: a cheap subsurface approximation (light wraps past the terminator further in red
// than in blue, as light scattered under the skin comes out redder) and a normalized
// Blinn-Phong lobe with Schlick's Fresnel for skin's oily surface (F0 about 0.028). Under
// hair the scalp takes the hair colour, as the paper's scalp cap does, so gaps between
// strands do not show skin.
#include "../common/frame.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 world_normal;
layout(location = 2) in float hair_mask;
layout(location = 3) in vec4 shadows;
layout(location = 4) in float surface;
layout(location = 0) out vec4 out_color;

// An eye's colour by the cosine of the angle from its gaze: a wet white sclera, a dark
// brown iris, darker towards a black pupil.
vec3 eye_albedo(float c) {
    const float IRIS = 0.88, PUPIL = 0.975;
    vec3 sclera = vec3(0.60, 0.56, 0.52);
    vec3 iris = mix(vec3(0.09, 0.045, 0.022), vec3(0.035, 0.018, 0.01),
                    smoothstep(IRIS, PUPIL, c));
    vec3 col = mix(sclera, iris, smoothstep(IRIS - 0.012, IRIS + 0.004, c));
    return mix(col, vec3(0.01), smoothstep(PUPIL - 0.004, PUPIL + 0.002, c));
}

// Diffuse light through the skin, per colour channel: wrapped further in red.
vec3 skin_diffuse(float n_dot_l) {
    const vec3 WRAP = vec3(0.50, 0.24, 0.16);
    return max((vec3(n_dot_l) + WRAP) / (1.0 + WRAP), 0.0);
}

// The surface's specular reflection: normalized Blinn-Phong times Schlick's Fresnel.
float skin_specular(vec3 n, vec3 l, vec3 v, float shininess, float f0) {
    vec3 h = normalize(l + v);
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
    float lobe = (shininess + 8.0) / 25.1327 * pow(max(dot(n, h), 0.0), shininess);
    return lobe * fresnel * max(dot(n, l), 0.0);
}

void main() {
    vec3 n = length(world_normal) > 1e-6 ? normalize(world_normal) : vec3(0.0, 1.0, 0.0);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    float tint = clamp(hair_mask * frame.spec_color.w, 0.0, 1.0);
    bool eye = surface > SURFACE_EYE_MIN && surface < SURFACE_CUT - 1.0;
    // Lips: darker and a little redder than the skin, and glossier.
    float lips = clamp(-surface, 0.0, 1.0);
    vec3 skin = mix(frame.skin_color.rgb, frame.skin_color.rgb * vec3(0.62, 0.42, 0.42), lips);
    vec3 albedo = eye ? eye_albedo(surface - 2.0)
                      : mix(skin, frame.hair_color.rgb * SCALP_UNDER_HAIR, tint);
    vec3 color = albedo * frame.ambient.rgb;
    for (int i = 0; i < LIGHTS; ++i) {
        vec3 l = light_vector(i, world_pos);
        // The scalp under hair is lit as the hair's roots are, not wrapped as skin: red
        // wrap light on hair-coloured scalp glowed orange where the hair thins out.
        vec3 diffuse = eye ? vec3(max(dot(n, l), 0.0))
                           : mix(skin_diffuse(dot(n, l)), vec3(max(dot(n, l), 0.0)), tint);
        vec3 h = normalize(l + v);
        float sheen = eye ? pow(max(dot(n, h), 0.0), 600.0) * 2.0  // the cornea's glint
                          : skin_specular(n, l, v, 30.0 + 50.0 * lips, 0.028 + 0.02 * lips)
                                * (1.0 - tint);
        color += (albedo * diffuse + vec3(sheen)) * frame_light_color(i).rgb
               * (SHADOWS_PER_VERTEX ? shadows[min(i, 3)] : light_shadow(i, world_pos));
    }
    if (ILLUMINATION == ILLUM_UNLIT) color = albedo;
    out_color = vec4(color, 1.0);
}
