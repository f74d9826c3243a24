#version 460
// The cap's texture: flat, parted hair, generated from the same layout as the braids'
// spines. Partings between cornrows follow the rows; box braids sit on square parts whose
// hair is combed towards the braid's root. The pattern repeats once per part, so it tiles.
#include "../../common/frame.glsl"
#include "../../common/illumination.glsl"
#include "../../common/osm.glsl"
#include "../../common/hairline_mask.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent_u;
layout(location = 3) in vec2 uv;
layout(location = 0) out vec4 out_color;

layout(push_constant) uniform Cap {
    uint squares;     // 0: rows along u (cornrows); 1: square parts (box braids); 2: Fulani
    float v0, dv;     // first row or part column, and spacing, in v
    float wave;       // rows' sideways wave amplitude in v (curved cornrows)
    float u0, du;     // first part row and spacing in u (square parts)
    float parting;    // parting half-width, in part widths
    float reach;      // Fulani: how far from the middle the side rows run; else padding
} cap;

// Whether this draw reaches the hairline (SPEC_DISCARDS): the cap's inner triangles are
// drawn by a pipeline without the discard, after the wisps, so that what they hide of it
// is not shaded (CapBuffers).
layout(constant_id = SPEC_DISCARDS) const bool EDGE = true;

void main() {
    // The mask per fragment: the cap may be drawn over a coarser grid (CapBuffers).
    if (EDGE && hairline_mask(uv) < CAP_MASK_EDGE) discard;
    vec3 n = normalize(normal);
    vec3 tu = normalize(tangent_u);
    vec3 tv = cross(n, tu);
    float pv = (uv.y - cap.wave * sin(3.1415927 * uv.x) - cap.v0) / cap.dv + 0.5;
    vec2 cell = vec2(fract(pv) - 0.5, 0.0);
    vec3 t = tu;
    float edge = abs(cell.x);
    if (cap.squares == 1u) {
        float pu = (uv.x - cap.u0) / cap.du + 0.5;
        cell = vec2(fract(pv) - 0.5, fract(pu) - 0.5);
        edge = max(abs(cell.x), abs(cell.y));
        // Combed in towards the part's centre, where the braid is rooted.
        vec2 dir = length(cell) > 1e-3 ? -normalize(cell) : vec2(0.0, 1.0);
        t = normalize(dir.y * tu + dir.x * tv);
    } else if (cap.squares == 2u) {
        // Fulani: a centre row v0 either side of the middle, and rows running from it down
        // each side, slanting forward by `wave` (the spines' FULANI_* layout).
        float side = abs(uv.y - 0.5);
        if (side < cap.v0) {
            cell = vec2((uv.y - 0.5) / (2.0 * cap.v0), 0.0);
            edge = abs(cell.x);
        } else {
            float run = (side - cap.v0) / (0.5 - cap.v0);
            float pu = (uv.x + cap.wave * run - cap.u0) / cap.du + 0.5;
            cell = vec2(fract(pu) - 0.5, 0.0);
            // The parting along the centre row's edge continues the row's own.
            edge = max(abs(cell.x), 0.5 - (side - cap.v0) / (2.0 * cap.v0));
            vec3 out_v = tv * sign(uv.y - 0.5);
            t = normalize(out_v - tu * cap.wave - tu * (cell.x * 0.8));
            // Past the rows' ends the hair is combed down under the hanging braids.
            if (side > cap.reach) {
                edge = 0.0;
                t = normalize(out_v - tu * cap.wave);
            }
        }
        if (side < cap.v0) t = normalize(tu - tv * (cell.x * 0.8));
    } else {
        // Along the row, drawn in slightly towards its centre line.
        t = normalize(tu - tv * (cell.x * 0.8));
    }
    // Fine strands across the combing direction.
    float across = dot(vec2(cell.x, cell.y), vec2(-t.y, t.x));
    float stripes = 0.75 + 0.25 * sin(across * 420.0 + 13.0 * sin(uv.x * 97.0));
    // 1 inside a part, 0 on the parting line between parts.
    float part = 1.0 - smoothstep(0.5 - cap.parting, 0.5 - 0.3 * cap.parting, edge);
    HairMaterial m = frame_material();
    vec3 v = normalize(frame.eye.xyz - world_pos);
    vec3 base = frame.hair_color.rgb * stripes;
    vec3 hair = m.ka * frame.ambient.rgb * base;
    vec3 skin = frame.skin_color.rgb * frame.ambient.rgb;
    for (int i = 0; i < int(frame.ambient.w); ++i) {
        vec3 l = light_vector(i, world_pos);
        vec2 ds = hair_direct(m, t, l, v);
        float lit = max(dot(n, l), 0.0) * light_shadow(i, world_pos);
        // Flat, packed hair: a third of a loose strand's highlight.
        hair += (ds.x * base + 0.35 * ds.y * stripes * frame.spec_color.rgb) * frame_light_color(i).rgb * (0.3 + 0.7 * lit) * light_shadow(i, world_pos);
        skin += frame.skin_color.rgb * lit * frame_light_color(i).rgb;
    }
    out_color = vec4(mix(skin, hair, part), 1.0);
}
