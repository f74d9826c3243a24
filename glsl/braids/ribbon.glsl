// A four-sided wisp as a ribbon facing the light: where a light's maps would draw it a
// few cells across (braid_extrude.rs, RIBBON_CELLS), the rasterized ribbons
// (braids_light.vert) and the splat (glsl/braids/splat/splat.comp) both put it here.
#ifndef AFROHAIR_RIBBON_GLSL
#define AFROHAIR_RIBBON_GLSL

// A square's mean width over its turns is its perimeter over π: 4√2 R/π for a
// circumradius R, or this fraction of 2R.
const float SQUARE_MEAN_WIDTH = 0.9003163;

// The ribbon's edge on `side` (−1 or 1) of a ring of the four-sided wisps, from one of its
// corners (with its direction from the centre and the wisp's tangent) and the next
// corner: all a square ring needs to find its centre and size. The ribbon runs across the
// wisp and the light's view, `along_light`, as wide as the square on average.
vec3 ribbon_edge(vec3 corner, vec3 normal, vec3 tangent, vec3 next_corner, float side, vec3 along_light) {
    // Neighbouring corners of a square of circumradius R lie √2 R apart.
    float radius = distance(corner, next_corner) * 0.70710678;
    vec3 centre = corner - normal * radius;
    vec3 across = cross(tangent, along_light);
    // A wisp seen end-on has no width across: any direction will do.
    across = dot(across, across) > 1e-12 ? normalize(across) : normal;
    return centre + side * SQUARE_MEAN_WIDTH * radius * across;
}

// The direction light depth grows along in a light's orthographic view_proj: its third row.
vec3 light_depth_axis(mat4 vp) { return vec3(vp[0][2], vp[1][2], vp[2][2]); }

// What a wisp adds to the opacity slices where it covers a texel, by its fray (loose ends
// open up): the opacity of both its walls, as it covers its shadow once (braids_osm.frag).
float wisp_light_opacity(float fray) { return 2.0 * (1.0 - 0.8 * fray); }

#endif
