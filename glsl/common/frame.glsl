// Per-frame uniforms shared by every raster pass. Mirrors FrameUniforms in src/render/frame.rs.
// A read-only storage buffer, not a uniform buffer: lavapipe (Mesa 22.3) "inlines" uniform-
// buffer values that steer loops and branches, recompiling the shader at every bind and never
// freeing the old code, which grew the viewer's memory by about 0.4 MB a frame.
#ifndef AFROHAIR_FRAME_GLSL
#define AFROHAIR_FRAME_GLSL
#include "shared.glsl"
#include "illumination.glsl"

layout(std140, binding = BIND_FRAME) readonly buffer Frame {
    mat4 view_proj;
    vec4 eye;                      // xyz eye position; w = metres per pixel at 1 m
    vec4 light_dir[MAX_LIGHTS];    // xyz towards the light (or its position); w = 1 for a point light
    vec4 light_color[MAX_LIGHTS];  // rgb intensity
    vec4 ambient;                  // rgb La; w = light count
    vec4 hair_color;               // rgb diffuse colour; w = multiple scattering
    vec4 spec_color;               // rgb specular colour; w = scalp tint under hair
    vec4 material0;                // ka, kd, ks, n (Phong exponent)
    vec4 material1;                // k (excess brightness), rho_reflect, rho_transmit, w unused (SPEC_ILLUMINATION)
    vec4 skin_color;               // rgb skin albedo
    vec4 viewport;                 // width, height, 1/width, 1/height
    vec4 options;                  // x = MSAA samples per pixel; y = the light drawn (light passes)
    mat4 light_view_proj[MAX_LIGHTS]; // world to each light's map space (z 0..1 over the hair)
    vec4 osm;                      // x = slices K, y = σ (extinction per unit opacity), z = array layers per light, w = first slice of this pass
    vec4 shadow;                   // x unused, y = deep layer thickness (light depth units), z = depth bias, w unused (SHADOWED_LIGHTS)
} frame;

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
    vec4 l = frame.light_dir[i];
    return l.w > 0.5 ? normalize(l.xyz - p) : normalize(l.xyz);
}

#endif
