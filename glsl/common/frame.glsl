// Per-frame uniforms shared by every raster pass. Mirrors FrameUniforms in
// src/render/uniforms.rs, each field at the texel shared.glsl gives (FRAME_*).
// Fetched as RGBA32F texels of a samplerBuffer, neither a uniform nor a storage buffer:
// lavapipe (Mesa 22.3) "inlines" uniform-buffer values that steer loops and branches,
// recompiling the shader at every bind and never freeing the old code (the viewer's memory
// grew by about 0.4 MB a frame), and llvmpipe reads a storage buffer lane by lane, a load
// and a branch a lane and a component, even where every lane reads the same word; it
// fetches texels for all lanes at once (the head, shell and strand passes a third faster).
#ifndef AFROHAIR_FRAME_GLSL
#define AFROHAIR_FRAME_GLSL
#include "shared.glsl"
#include "illumination.glsl"

// The frame's fields but its per-light arrays (frame_light_dir and the like fetch one
// light's), at the texels shared.glsl gives.
struct FrameData {
    mat4 view_proj;
    vec4 eye;                      // xyz eye position; w = metres per pixel at 1 m
    vec4 ambient;                  // rgb La; w = light count
    vec4 hair_color;               // rgb diffuse colour; w = multiple scattering
    vec4 spec_color;               // rgb specular colour; w = scalp tint under hair
    vec4 material0;                // ka, kd, ks, n (Phong exponent)
    vec4 material1;                // k (excess brightness), rho_reflect, rho_transmit, w unused (SPEC_ILLUMINATION)
    vec4 skin_color;               // rgb skin albedo
    vec4 viewport;                 // width, height, 1/width, 1/height
    vec4 options;                  // x = MSAA samples per pixel; y = the light drawn (light passes)
    vec4 osm;                      // x = slices K, y = σ (extinction per unit opacity), z = array layers per light, w = first slice of this pass
    vec4 shadow;                   // x unused, y = deep layer thickness (light depth units), z = depth bias, w unused (SHADOWED_LIGHTS)
};

#ifdef AFROHAIR_FRAME_STORAGE
// The same words as a storage buffer (BIND_FRAME), for a shader that defines
// AFROHAIR_FRAME_STORAGE before its includes because that measured faster for it: llvmpipe's
// costs here are per shader, not per kind of read (the wisps' fragment shader).
layout(std430, binding = BIND_FRAME) readonly buffer FrameWords { vec4 frame_words[FRAME_TEXELS]; };
vec4 frame_texel(int i) { return frame_words[i]; }
#else
layout(binding = BIND_FRAME_TEXELS) uniform samplerBuffer frame_texels;
vec4 frame_texel(int i) { return texelFetch(frame_texels, i); }
#endif
mat4 frame_mat4(int i) { return mat4(frame_texel(i), frame_texel(i + 1), frame_texel(i + 2), frame_texel(i + 3)); }

// Light i's direction: xyz towards the light (or its position); w = 1 for a point light.
vec4 frame_light_dir(int i) { return frame_texel(FRAME_LIGHT_DIR + i); }
// Light i's colour: rgb intensity.
vec4 frame_light_color(int i) { return frame_texel(FRAME_LIGHT_COLOR + i); }
// World to light i's map space (z 0..1 over the hair).
mat4 frame_light_view_proj(int i) { return frame_mat4(FRAME_LIGHT_VIEW_PROJ + 4 * i); }

// The frame's fields. Shaders write `frame.eye` and the like (the macro below): once
// inlined, the compiler keeps only the fetches of the fields a shader reads.
FrameData frame_load() {
    return FrameData(frame_mat4(FRAME_VIEW_PROJ), frame_texel(FRAME_EYE), frame_texel(FRAME_AMBIENT),
                     frame_texel(FRAME_HAIR_COLOR), frame_texel(FRAME_SPEC_COLOR),
                     frame_texel(FRAME_MATERIAL0), frame_texel(FRAME_MATERIAL1),
                     frame_texel(FRAME_SKIN_COLOR), frame_texel(FRAME_VIEWPORT),
                     frame_texel(FRAME_OPTIONS), frame_texel(FRAME_OSM), frame_texel(FRAME_SHADOW));
}
#define frame frame_load()

// The lights that shade, and how many of the first of them have hair shadows, as
// constants (SPEC_LIGHTS). frame.ambient.w holds the first count too, for the hair
// shaders' loops (see SPEC_LIGHTS in shared.glsl).
layout(constant_id = SPEC_LIGHTS) const int LIGHTS = 3;
layout(constant_id = SPEC_SHADOWED_LIGHTS) const int SHADOWED_LIGHTS = 1;
// The illumination model (ILLUM_*).
layout(constant_id = SPEC_ILLUMINATION) const int ILLUMINATION = ILLUM_HAIR;

// The hair material the frame holds.
HairMaterial frame_material() {
    return HairMaterial(frame.material0.x, frame.material0.y, frame.material0.z, frame.material0.w,
                        frame.material1.x, frame.material1.y, frame.material1.z);
}

vec3 light_vector(int i, vec3 p) {
    vec4 l = frame_light_dir(i);
    return l.w > 0.5 ? normalize(l.xyz - p) : normalize(l.xyz);
}

#endif
