#version 460
// A wisp textured as many thin strands running along it (following its twist), lit with
// the combined model. Each strand's tangent is tilted a little, so every wisp shows the
// broken anisotropic highlight of real braids; grooves between strands are darker.
// The frame from its storage buffer, not as texels: measured faster for this shader alone
// (box braids' pass 453 against 567 ms, measured at 484f20c, 2026-12-24).
#define AFROHAIR_FRAME_STORAGE
#include "../common/frame.glsl"
#include "../common/illumination.glsl"
#include "../common/hash.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent;
layout(location = 3) in vec2 coord;
layout(location = 4) flat in float wisp;
layout(location = 5) in float fray;
layout(location = 6) in vec4 shadows;
layout(location = 0) out vec4 out_color;

const float STRANDS = 18.0;  // strands visible around one wisp

// Whether any wisp drawn frays (SPEC_DISCARDS): without, the shader never discards.
layout(constant_id = SPEC_DISCARDS) const bool FRAYS = true;

void main() {
    vec3 n = normalize(normal);
    vec3 t = normalize(tangent);
    vec3 b = cross(n, t);
    // Strands wander slightly around the wisp as they run along it.
    float around = coord.x * STRANDS + 0.6 * sin(coord.y * 900.0 + wisp * 2.1);
    float id = floor(around);
    float f = fract(around);
    uint h = pcg(uint(id + 64.0) * 747u + uint(wisp) * 31u);
    float jitter = float(h & 0xffffu) / 65535.0 - 0.5;
    // A loose end frays: the gaps between its strands open up towards the tip.
    if (FRAYS && fray > 0.0 && abs(f - 0.5) > 0.5 - 0.42 * fray) discard;
    float groove = smoothstep(0.0, 0.3, f) * smoothstep(1.0, 0.7, f);
    vec3 ts = normalize(t + b * (0.35 * jitter) + n * (0.25 * (groove - 0.5)));
    HairMaterial m = frame_material();
    vec3 v = normalize(frame.eye.xyz - world_pos);
    vec3 base = frame.hair_color.rgb * (0.55 + 0.45 * groove);
    vec3 color = m.ka * frame.ambient.rgb * base;
    for (int i = 0; i < int(frame.ambient.w); ++i) {
        vec3 l = light_vector(i, world_pos);
        vec2 ds = ILLUMINATION == ILLUM_LAMBERT_PHONG ? lambert_phong(m, n, l, v) : hair_direct(m, ts, l, v);
        // The wisp's own body shadows the side turned from the light.
        float body = 0.35 + 0.65 * smoothstep(-0.3, 0.4, dot(n, l));
        float s = SHADOWS_PER_VERTEX ? shadows[min(i, 3)] : light_shadow(i, world_pos);
        color += ((ds.x * base + ds.y * groove * frame.spec_color.rgb) * body * s
                  + hair_multiple(m, frame.hair_color.w, s) * base) * frame_light_color(i).rgb;
    }
    if (ILLUMINATION == ILLUM_UNLIT) color = frame.hair_color.rgb;
    out_color = vec4(color, 1.0);
}
