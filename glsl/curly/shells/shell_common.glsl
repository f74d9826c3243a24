// What the shell and fin passes share: inputs, the self-shadowing ramp and the shading.
#ifndef AFROHAIR_SHELL_COMMON_GLSL
#define AFROHAIR_SHELL_COMMON_GLSL
#include "../../common/frame.glsl"
#include "../../common/illumination.glsl"
#include "../../common/osm.glsl"

layout(binding = BIND_SHELL_OPACITY) uniform sampler2DArray opacity_map;
layout(binding = BIND_SHELL_TANGENT) uniform sampler2DArray tangent_map;

layout(push_constant) uniform ShellDraw {
    uint shells;
    uint shading;        // SHELL_UNLIT, SHELL_SELF_SHADOW or SHELL_FULL
    float shadow_floor;  // brightness of the innermost shell
    float shadow_gamma;  // ramp exponent
    uint fins;           // 1: fins take over at grazing angles
    uint drawn;          // shells drawn, spread evenly over `shells` (level of detail)
    uint seed;           // of the fins' clumps
    float tile;          // tile side, mm
    vec4 coils;          // as fins draw them, mm: coil radius, pitch, clump width, clump spacing
    float randomness;    // 0..1
    uint inside;         // 1: the shells seen from inside, outermost first
    float height;        // the style's hair height, mm
} draw;

// How many shells each drawn one stands for: its opacity is raised to this power.
float shells_per_drawn() {
    return float(draw.shells) / float(max(draw.drawn, 1u));
}

// How much of its full density curly hair of local height `h` (m) shows: short hair is
// sparse, so fades show a gradient to the skin and a soft hairline thins out.
float short_hair_cover(float h) {
    return smoothstep(0.125 * SHORT_HAIR_M, SHORT_HAIR_M, h);
}

// Self-shadowing (§4.1): layers nearer the scalp are darker. `frac` is 0 at the scalp and
// 1 at the outermost shell.
float self_shadow(float frac) {
    return mix(draw.shadow_floor, 1.0, pow(clamp(frac, 0.0, 1.0), draw.shadow_gamma));
}

// Premultiplied colour of hair with opacity `o`, strand tangent `t`, at `p`, where each
// light's hair shadow lets `shadows[i]` through.
vec4 shade_hair(vec3 p, vec3 t, float o, float frac, vec4 shadows) {
    vec3 base = frame.hair_color.rgb;
    if (draw.shading == SHELL_UNLIT) return vec4(base * o, o);
    float ramp = self_shadow(frac);
    if (draw.shading == SHELL_SELF_SHADOW) return vec4(base * ramp * o, o);
    HairMaterial m = frame_material();
    vec3 v = normalize(frame.eye.xyz - p);
    vec3 color = m.ka * frame.ambient.rgb * base;
    for (int i = 0; i < int(frame.ambient.w); ++i) {
        vec2 ds = hair_direct(m, t, light_vector(i, p), v);
        float s = shadows[min(i, 3)];
        color += ((ds.x * base + ds.y * frame.spec_color.rgb) * s
                  + hair_multiple(m, frame.hair_color.w, s) * base) * frame_light_color(i).rgb;
    }
    return vec4(color * ramp * o, o);
}

// The coil volume at tile coordinates st and shell `layer`: tangent (tile frame) and
// opacity. Two lookups, the second rotated and scaled, hide the tile's repetition; each
// carries half the strands (see ShellGenParams), so together they give the full density.
// `dx` and `dy` are st's screen derivatives, taken before any discard (after one they are
// undefined), so that the lookups may follow an early exit.
const mat2 SECOND_TILE = mat2(0.7308, 0.4993, -0.4993, 0.7308);  // 0.885 × rotation by 0.6
const float SECOND_TILE_LOD = -0.1763;  // log2(0.885)
// The mip level for screen gradients `dx`, `dy` of tile coordinates: what textureGrad
// picks for isotropic filtering, computed once for the lookups that share it (lavapipe
// pays more for explicit gradients than for an explicit level).
float coil_lod(vec2 dx, vec2 dy) {
    float texels = float(SHELL_TEXELS);
    return log2(max(max(length(dx), length(dy)) * texels, 1e-8));
}

vec4 coil_volume_grad(vec2 st, float layer, vec2 dx, vec2 dy) {
    // The tangent map's alpha is the opacity (and its mips the opacity map's), so one
    // lookup per tile gives both. The second tile is scaled by 0.885: its level differs.
    float lod = coil_lod(dx, dy);
    vec4 a = textureLod(tangent_map, vec3(st, layer), lod);
    a.xyz = a.xyz * 2.0 - 1.0;
    vec3 b_at = vec3(SECOND_TILE * st + vec2(0.37, 0.61), layer);
    vec4 b = textureLod(tangent_map, b_at, lod + SECOND_TILE_LOD);
    b.xyz = b.xyz * 2.0 - 1.0;
    // The second tile is rotated: turn its tangents back into the surface frame.
    b.xy = transpose(SECOND_TILE) * b.xy / 0.885;
    float o = 1.0 - (1.0 - a.w) * (1.0 - b.w);
    return vec4(a.w >= b.w ? a.xyz : b.xyz, o);
}

// The coil volume's opacity alone, from the smaller opacity map.
float coil_opacity_grad(vec2 st, float layer, vec2 dx, vec2 dy) {
    float lod = coil_lod(dx, dy);
    float a = textureLod(opacity_map, vec3(st, layer), lod).r;
    vec3 b_at = vec3(SECOND_TILE * st + vec2(0.37, 0.61), layer);
    float b = textureLod(opacity_map, b_at, lod + SECOND_TILE_LOD).r;
    return 1.0 - (1.0 - a) * (1.0 - b);
}

// Texture gradients with their anisotropy limited to `max_ratio`: the longer one is
// shortened, so a shell seen obliquely keeps its coils sharp along the short axis instead of
// blurring into a smooth, plastic band (a cheap stand-in for anisotropic filtering).
void limit_anisotropy(inout vec2 dx, inout vec2 dy, float max_ratio) {
    float lx = length(dx), ly = length(dy);
    float limit = max_ratio * max(min(lx, ly), 1e-8);
    if (lx > limit) dx *= limit / lx;
    if (ly > limit) dy *= limit / ly;
}

// A unit vector from its octahedral code (oct_encode in src/model/curly.rs).
vec3 oct_decode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = max(-n.z, 0.0);
    n.xy -= t * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

// The shells' surface normal `frac` of the way up the hair: ShellVertex::surface blended.
vec3 shell_surface_normal(vec4 surface, float frac) {
    return normalize(mix(oct_decode(surface.xy), oct_decode(surface.zw), frac));
}

// A tile-frame tangent turned into the world frame (tu along u, n out of the scalp).
vec3 world_tangent(vec3 t, vec3 tu, vec3 n) {
    vec3 tv = cross(n, tu);
    vec3 w = t.x * tu + t.y * tv + t.z * n;
    return length(w) > 1e-4 ? normalize(w) : n;
}

#endif
