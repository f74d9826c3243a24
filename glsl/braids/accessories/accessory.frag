#version 460
// An accessory's surface, lit by the scene's lights under the hair's shadows. Beads are a
// glossy dielectric (Schlick's Fresnel from F0 0.04, a tight normalized Blinn-Phong lobe);
// cuffs are metal: their colour is their specular, with little diffuse, and each light and
// a sky-over-ground ambient are reflected in broad lobes, or a cuff would be black away from
// its highlight; bands are matte fabric with a faint sheen. The hair's shadow is looked up
// once per accessory, just outside it towards the light: the braid through it and the
// maps' centimetre-deep slices would otherwise shadow its lit side in blotches.
#include "../../common/frame.glsl"
#include "../../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
layout(location = 3) flat in uint material;
layout(location = 4) flat in vec4 centre_reach;
layout(location = 0) out vec4 out_color;

float blinn(vec3 n, vec3 h, float shininess) {
    return (shininess + 8.0) / 25.1327 * pow(max(dot(n, h), 0.0), shininess);
}

void main() {
    vec3 n = normalize(normal);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    if (dot(n, v) < 0.0) n = -n;  // the inside of a hole, seen past the braid
    bool metal = material == ACCESSORY_METAL;
    bool fabric = material == ACCESSORY_FABRIC;
    vec3 diffuse = metal ? 0.04 * color : color;
    vec3 f0 = metal ? color : vec3(fabric ? 0.02 : 0.04);
    float shininess = metal ? 80.0 : (fabric ? 6.0 : 160.0);
    vec3 r = reflect(-v, n);
    float fr = pow(1.0 - max(dot(n, v), 0.0), 5.0);
    vec3 f_view = f0 + (1.0 - f0) * fr;
    vec3 env = frame.ambient.rgb * (0.05 + 2.5 * smoothstep(0.2, 0.9, r.y));
    vec3 out_rgb = diffuse * frame.ambient.rgb + (metal ? f_view * env : vec3(0.0));
    for (int i = 0; i < int(frame.ambient.w); ++i) {
        vec3 l = light_vector(i, world_pos);
        vec3 h = normalize(l + v);
        float nl = max(dot(n, l), 0.0);
        vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
        vec3 spec = fresnel * blinn(n, h, shininess) * nl;
        // A metal also mirrors the light's surroundings: a broad lobe round it.
        if (metal) spec += f_view * 0.6 * pow(max(dot(r, l), 0.0), 16.0);
        float s = light_shadow(i, centre_reach.xyz + l * (1.3 * centre_reach.w));
        out_rgb += (diffuse * nl + spec) * frame_light_color(i).rgb * s;
    }
    if (ILLUMINATION == ILLUM_UNLIT) out_rgb = color;
    out_color = vec4(out_rgb, 1.0);
}
