#version 460
// A fin shows the slab of coil volume behind it side-on, near the silhouette where the
// shells fade out: each clump of the slab is a coil, whose side view is a wave across the
// fin. Drawn from the coils' own parameters, not from the shell maps: those are sampled
// one shell apart, and seen side-on their slices showed as blocks.
#include "shell_common.glsl"
#include "../../common/coils.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent_u;
layout(location = 3) in vec2 st;
layout(location = 4) in float mask;
layout(location = 5) in float height_frac;
layout(location = 6) in vec3 fin_normal;
layout(location = 7) in vec4 shadows;
layout(location = 8) in float hair;
layout(location = 9) in vec3 surface_normal;
layout(location = 10) flat in float skirt;
layout(location = 11) in float along;
layout(location = 12) flat in uint line;
layout(location = 0) out vec4 out_color;

// Most clumps looked at per fragment.
const int FIN_CLUMPS_MAX = 12;

// Most clumps a fin fragment looks at, at the default pixel size.
const int FIN_CLUMPS = 10;

// How far from its clump's place a coil `width` wide reaches, in hair `h` tall (mm).
float clump_reach(float h, float width) {
    float r = draw.coils.x;
    return r * (1.0 + 0.5 * draw.randomness) + coil_wander_max(r, h, draw.randomness) + width;
}

// How much of a pixel `pixel` wide a strand `width` wide covers, its centre `d` away (mm).
float line_cover(float d, float width, float pixel) {
    float w = max(width, pixel);
    return (width / w) * clamp((0.5 * (w + pixel) - d) / pixel, 0.0, 1.0);
}

// The clumps of the slab behind the fin, `width` wide in one row `spacing` apart, seen
// side-on at `a`
// along the fin and `z` up it, where the hair is `h` tall and a pixel `pixel` wide (mm).
// Each clump is a coil as coil_strand draws them (radius, pitch, wander and an uneven end,
// varied by the style's randomness). Returns the opacity; `wave` is the nearest clump's
// slope along the fin and out of it, per mm up.
float fin_coils(float a, float z, float h, float pixel, float width, float spacing, out vec2 wave) {
    float r = draw.coils.x, pitch = draw.coils.y;
    float rnd = draw.randomness;
    float wander_max = coil_wander_max(r, h, rnd);
    float reach = clump_reach(h, width) + pixel;
    // Centred on `a`: seen from far, or on the skirt, more clumps reach it than are looked
    // at (the nearest are).
    reach = min(reach, 0.5 * float(FIN_CLUMPS_MAX - 1) * spacing);
    int first = int(floor((a - reach) / spacing));
    int count = min(int(ceil(2.0 * reach / spacing)) + 1, FIN_CLUMPS_MAX);
    float clear = 1.0, nearest = 1e9;
    wave = vec2(0.0);
    uint seed = draw.seed ^ pcg(line);
    float kw = 1.0 / (WANDER_PITCHES * pitch);
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        uint s = rng_new(seed, uint(c));
        float end = h * (1.0 - COIL_TIP_SPREAD * rng_uniform(s));
        if (z > end) continue;
        float x0 = (float(c) + rng_uniform(s)) * spacing;
        float radius = r * (1.0 + rnd * (rng_uniform(s) - 0.5));
        float turn = TAU / (pitch * (1.0 + rnd * (rng_uniform(s) - 0.5)));
        float phase = TAU * rng_uniform(s);
        float wander = wander_max * rng_uniform(s);
        float wander_phase = TAU * rng_uniform(s);
        float th = turn * z + phase;
        float x = x0 + radius * sin(th) + wander * sin(kw * z + wander_phase);
        float slope = radius * turn * cos(th) + wander * kw * cos(kw * z + wander_phase);
        float d = abs(a - x) * inversesqrt(1.0 + slope * slope);
        clear *= 1.0 - line_cover(d, width, pixel);
        if (d < nearest) {
            nearest = d;
            wave = vec2(slope, -radius * turn * sin(th));
        }
    }
    return 1.0 - clear;
}

void main() {
    float z = height_frac * hair * 1000.0;
    // A pixel's footprint on the fin (mm): its area's side. Taken before any discard.
    float pixel = sqrt(abs(dFdx(along) * dFdy(z) - dFdy(along) * dFdx(z))) + 1e-4;
    vec3 n = normalize(normal);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    vec3 fn = normalize(fin_normal);
    float facing = abs(dot(normalize(surface_normal), v));
    // Only near the silhouette, and only fins seen broadside: one seen edge-on would
    // draw as a hard line across the rim.
    float broadside = smoothstep(0.25, 0.6, abs(dot(fn, v)));
    float show = (1.0 - smoothstep(0.0, FIN_FACING, facing)) * broadside * clamp(mask, 0.0, 1.0);
    // Only the outer part of a tall style's fin: deeper, the shells hide the volume.
    float depth = (1.0 - height_frac) * hair;
    show *= 1.0 - smoothstep(0.5 * FIN_DEPTH_M, FIN_DEPTH_M, depth);
    // The skirt is the volume's side at the hairline: whole, whenever seen broadside.
    // Its plane turns along the hairline, so it fades in over a wider range than a fin.
    // A coil's reach holds at most FIN_CLUMPS clumps, whatever the density: denser hair has
    // wider clumps instead, as opaque.
    float width = draw.coils.z, spacing = draw.coils.w;
    float fewest = 2.0 * clump_reach(draw.height, width) / float(FIN_CLUMPS);
    if (spacing < fewest) {
        width *= fewest / spacing;
        spacing = fewest;
    }
    // It shows the hair deeper than one slab: three times the clumps.
    if (skirt > 0.5) {
        show = smoothstep(0.05, 0.4, abs(dot(fn, v))) * clamp(mask, 0.0, 1.0);
        spacing /= 3.0;
    }
    if (show < 1.0 / 255.0) discard;
    vec2 wave;
    float o = fin_coils(along, z, hair * 1000.0, pixel, width, spacing, wave) * show;
    if (o < 1.0 / 255.0) discard;
    vec3 t = normalize(cross(fn, n) * wave.x + fn * wave.y + n);
    out_color = shade_hair(world_pos, t, o, height_frac, SHADOWS_PER_VERTEX ? shadows : light_shadows(world_pos));
}
