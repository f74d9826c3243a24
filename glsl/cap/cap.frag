#version 460
// The cap's texture: flat, parted hair, generated from the same layout as the braids'
// spines. Partings between cornrows follow the rows; box braids sit on square parts whose
// hair is combed towards the braid's root. The pattern repeats once per part, so it tiles.
#include "../common/frame.glsl"
#include "../common/illumination.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent_u;
layout(location = 3) in vec2 uv;
layout(location = 4) in float mask;
layout(location = 0) out vec4 out_color;

layout(push_constant) uniform Cap {
    uint squares;     // 0: rows along u (cornrows); 1: square parts (box braids)
    float v0, dv;     // first row or part column, and spacing, in v
    float wave;       // rows' sideways wave amplitude in v (curved cornrows)
    float u0, du;     // first part row and spacing in u (square parts)
    float parting;    // parting half-width, in part widths
    float pad;
} cap;

void main() {
    if (mask < 0.35) discard;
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
    } else {
        // Along the row, drawn in slightly towards its centre line.
        t = normalize(tu - tv * (cell.x * 0.8));
    }
    // Fine strands across the combing direction.
    float across = dot(vec2(cell.x, cell.y), vec2(-t.y, t.x));
    float stripes = 0.75 + 0.25 * sin(across * 420.0 + 13.0 * sin(uv.x * 97.0));
    // 1 inside a part, 0 on the parting line between parts.
    float part = 1.0 - smoothstep(0.5 - cap.parting, 0.5 - 0.3 * cap.parting, edge);
    HairMaterial m = HairMaterial(frame.material0.x, frame.material0.y, frame.material0.z,
                                  frame.material0.w, frame.material1.x, frame.material1.y,
                                  frame.material1.z);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    vec3 base = frame.hair_color.rgb * stripes;
    vec3 hair = m.ka * frame.ambient.rgb * base;
    vec3 skin = frame.skin_color.rgb * frame.ambient.rgb;
    for (int i = 0; i < int(frame.ambient.w); ++i) {
        vec3 l = light_vector(i, world_pos);
        vec2 ds = hair_direct(m, t, l, v);
        float lit = max(dot(n, l), 0.0) * light_shadow(i, world_pos);
        // Flat, packed hair: a third of a loose strand's highlight.
        hair += (ds.x * base + 0.35 * ds.y * stripes * frame.spec_color.rgb) * frame.light_color[i].rgb * (0.3 + 0.7 * lit) * light_shadow(i, world_pos);
        skin += frame.skin_color.rgb * lit * frame.light_color[i].rgb;
    }
    out_color = vec4(mix(skin, hair, part), 1.0);
}
