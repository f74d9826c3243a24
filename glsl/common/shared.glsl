// Values shared by Rust and GLSL. build.rs turns each "#define NAME value" into a Rust
// constant in afrohair::shared; the comment line above a define becomes its rustdoc.
#ifndef AFROHAIR_SHARED_GLSL
#define AFROHAIR_SHARED_GLSL

// Points of a control hair (the paper's control curves).
#define CONTROL_POINTS 16
// Neighbouring control hairs blended into each strand (Daldegan-style interpolation).
#define CONTROL_NEIGHBOURS 8
// Points of each expanded strand.
#define STRAND_POINTS 32
// Texels per side of the scalp map (position and normal by scalp coordinates).
#define SCALP_MAP_RES 256
// Compute local size of the strand expansion pass.
#define EXPAND_LOCAL_SIZE 64
// Most lights in a scene.
#define MAX_LIGHTS 4
// The frame's uniforms are fetched by the shaders as RGBA32F texels (glsl/common/frame.glsl):
// the first texel of each field of FrameUniforms (src/render/uniforms.rs, which asserts them).
#define FRAME_VIEW_PROJ 0
// Texel of the eye position.
#define FRAME_EYE 4
// First texel of the light directions, one per light.
#define FRAME_LIGHT_DIR 5
// First texel of the light colours, one per light.
#define FRAME_LIGHT_COLOR 9
// Texel of the ambient light and light count.
#define FRAME_AMBIENT 13
// Texel of the hair colour.
#define FRAME_HAIR_COLOR 14
// Texel of the specular colour.
#define FRAME_SPEC_COLOR 15
// Texel of the first material vector.
#define FRAME_MATERIAL0 16
// Texel of the second material vector.
#define FRAME_MATERIAL1 17
// Texel of the skin colour.
#define FRAME_SKIN_COLOR 18
// Texel of the viewport size.
#define FRAME_VIEWPORT 19
// Texel of the options.
#define FRAME_OPTIONS 20
// First texel of the lights' view-projections, four per light.
#define FRAME_LIGHT_VIEW_PROJ 21
// Texel of the opacity-map settings.
#define FRAME_OSM 37
// Texel of the shadow settings.
#define FRAME_SHADOW 38
// Texels of the whole frame.
#define FRAME_TEXELS 39
// The frame's uniforms again, as texels (glsl/common/frame.glsl; BIND_FRAME holds them as a
// storage buffer).
#define BIND_FRAME_TEXELS 9
// Most stray-strand point moves in a style.
#define MAX_STRAND_EDITS 256

// Descriptor bindings of the strand expansion pass.
#define BIND_EXPAND_CONTROLS 0
// Control points buffer of the expansion pass.
#define BIND_EXPAND_POINTS 1
// Scalp map buffer of the expansion pass.
#define BIND_EXPAND_SCALP 2
// Deleted-strand bit mask of the expansion pass.
#define BIND_EXPAND_DELETED 3
// Stray-strand edits of the expansion pass.
#define BIND_EXPAND_EDITS 4
// Output strands of the expansion pass.
#define BIND_EXPAND_STRANDS 5

// Per-frame uniforms, bound in every raster pass.
#define BIND_FRAME 0
// Strand points read by the strand raster pass.
#define BIND_STRANDS 1

// A head vertex's surface code (Mesh::surface) above which it is an eye: 2 + the cosine
// of its angle from the gaze. Skin is 0, down to -1 on the lips.
#define SURFACE_EYE_MIN 0.5
// A head vertex's surface code on a bust's flat cut: drawn as skin, and not part of the body
// that hair keeps clear of (braids may hang past it).
#define SURFACE_CUT 5.0

// Length under which a cross product or L+V of unit vectors counts as zero.
#define ILLUM_DEGENERATE 0.000001

// Sides of the tubes drawn for Lambert/Phong (Fig. 6a).
#define TUBE_SIDES 6

// Texels per side of one shell texture tile.
#define SHELL_TEXELS 128
// Most shells of curly hair.
#define MAX_SHELLS 64
// Compute local size (x and y) of shell generation's store into the maps.
#define SHELLGEN_LOCAL 8
// Sub-segments per strand and slab when slicing the coils.
#define SHELLGEN_STEPS 8
// Compute local size (x) of shell generation's splatting: one strand across one slab each.
#define SHELLGEN_STRANDS_LOCAL 64
// The light's maps take every this-many-th shell (or more: at most LIGHT_SHELLS of them),
// each as opaque as the shells it stands for: the maps are soft (slices centimetres deep,
// 0.6 mm texels), and lavapipe pays for every shell's fragments. Every 4th, at most 8: 4 mm
// apart on short hair, 12 mm on a 10 cm afro, still finer than the afro's slices (about
// 2 cm deep). (Every 2nd, at most 16, cost curly's and afro's OSM pass 30-40 % more for a
// FLIP mean of 0.003-0.015 at 480×480.)
#define LIGHT_SHELL_STRIDE 4
#define LIGHT_SHELLS 8
// Curly hair shorter than this (m) is sparse: the shells thin out with it and the scalp
// under it shows its skin (a fade's gradient, the thinning at a soft hairline). Below an
// eighth of it there is no hair to see.
#define SHORT_HAIR_M 0.006
// Brightness of the scalp under hair, against the hair's own colour: it lies in the shadow
// of the roots.
#define SCALP_UNDER_HAIR 0.35
// Natural hair is uneven in length: each coiled strand ends between (1 − this) and 1 of
// the hair height, so the outer shells thin out into a soft, broken silhouette.
#define COIL_TIP_SPREAD 0.35
// Opacity array image written by shell generation.
#define BIND_SHELLGEN_OPACITY 0
// Tangent array image written by shell generation.
#define BIND_SHELLGEN_TANGENT 1
// Shell generation's texels as they are splatted: RGBA8 words, as in the tangent map.
#define BIND_SHELLGEN_TEXELS 2
// Shell opacity array sampled by the shell and fin passes.
#define BIND_SHELL_OPACITY 1
// Shell tangent array sampled by the shell pass.
#define BIND_SHELL_TANGENT 2
// The hairline mask at each vertex of the shell grid, looked up per fragment by the shells.
#define BIND_SHELL_MASK 3
// Cells per side of the shell grid over scalp coordinates.
#define SHELL_GRID 160
// Shell shading: flat colour (Fig. 7a).
#define SHELL_UNLIT 0
// Shell shading: self-shadowing ramp only (Fig. 7b).
#define SHELL_SELF_SHADOW 1
// Shell shading: illumination and self-shadowing (Fig. 7c).
#define SHELL_FULL 2
// Fins show where the shells' facing (cosine to the eye) is below this, fading in from it.
#define FIN_FACING 0.12
// How deep under the hair's outer surface (m) a fin shows: deeper, it would be drawn over
// the outer shells in front of it (blending ignores depth), as dark radial streaks.
#define FIN_DEPTH_M 0.012

// Scalp map read by the coil expansion pass.
#define BIND_COIL_SCALP 0
// Strands written by the coil expansion pass.
#define BIND_COIL_STRANDS 1

// Vertices around each wisp ring of a braid or twist.
#define BRAID_RING 8
// Vertices around each ring of the second extrusion, drawn where a wisp is at most
// SMALL_RING_PIXELS (braid_extrude.rs) across: six sides draw a quarter fewer triangles
// than eight, and look the same at that size.
#define BRAID_RING_SMALL 6
// And of the third, drawn where a wisp is at most TINY_RING_PIXELS across: four sides.
#define BRAID_RING_TINY 4
// Compute local size of the braid extrusion pass (one invocation per wisp).
#define BRAID_LOCAL_SIZE 32
// Spine points of the braids, read by extrusion.
#define BIND_BRAID_SPINES 0
// Braid records (spine range, sample range, frame hint).
#define BIND_BRAID_RECORDS 1
// Braid vertices written by extrusion.
#define BIND_BRAID_VERTICES 2
// Braid indices written by extrusion.
#define BIND_BRAID_INDICES 3
// The same wisps' six- and four-sided vertices (BRAID_RING_SMALL, BRAID_RING_TINY),
// written alongside.
#define BIND_BRAID_VERTICES_SMALL 4
#define BIND_BRAID_VERTICES_TINY 5
// A braided layer's meshes, as bits: the eight-sided wisps with their triangles, the six-
// and four-sided ones, the tubes. A frame extrudes only those it draws, each wisps' mesh
// by the extrusion specialized to it (SPEC_BRAID_SETS: llvmpipe runs a branch on a push
// constant under a lane mask, which cost box braids 20 ms a frame of the 30 it takes).
#define SPEC_BRAID_SETS 0
#define BRAID_SET_FULL 1
#define BRAID_SET_SMALL 2
#define BRAID_SET_TINY 4
#define BRAID_SET_TUBE 8
// Braid control curve: twist, eq. (2).
#define CURVE_TWIST 0
// Braid control curve: braid, eq. (3).
#define CURVE_BRAID 1
// End of a braid: tapered.
#define END_TAPERED 0
// End of a braid: sealed (blunt, capped).
#define END_SEALED 1
// End of a braid: loose, fanning out.
#define END_LOOSE 2

// The light's opacity slices of braid ribbons, splatted by compute (glsl/braid_splat,
// src/render/braid_splat.rs): the four-sided wisps' vertices as texels, the ribbons'
// index buffer, its runs of segments along a wisp, and the slices' opacity in fixed point.
#define BIND_SPLAT_VERTICES 0
#define BIND_SPLAT_SEGMENTS 1
#define BIND_SPLAT_RUNS 2
#define BIND_SPLAT_OPACITY 3
// The splatted slices as RGBA32UI texels, read by the pass that adds them to the maps.
#define BIND_SPLAT_TEXELS 1
// Compute local size of the splat (one invocation per run of segments).
#define SPLAT_LOCAL_SIZE 32
// Most segments in one run (one invocation walks them, each ring computed once).
#define SPLAT_RUN 16
// Fixed-point units of opacity per 1.0 in the splatted slices: finer than the RGBA16F
// maps they are added to, and room for 65,536 layers of 1.0 in a texel's 32 bits.
#define SPLAT_SCALE 65536.0

// The store floor's output buffer (glsl/floors/store.comp).
#define BIND_FLOOR_STORE 0

// Opacity shadow maps sampled by every raster pass that receives hair shadows.
#define BIND_OSM 7
// Opacity slices packed per RGBA attachment.
#define OSM_PER_TARGET 4
// Most opacity slices (16 RGBA16F targets, drawn in passes of OSM_TARGETS_PER_PASS).
#define OSM_MAX_SLICES 64
// Colour attachments per opacity accumulation pass.
#define OSM_TARGETS_PER_PASS 4
// The key light's hair depth map (classic shadow maps and deep opacity maps).
#define BIND_SHADOW_DEPTH 8
// Specialization constant of every raster pipeline: its SHADOW_* mode.
#define SPEC_SHADOW_MODE 0
// Specialization constant of every raster pipeline: which view it draws (LIGHT_PASS_*). A
// constant, not a uniform, so that light passes carry no shadow lookups and the opacity
// passes no discard.
#define SPEC_LIGHT_PASS 1
// Specialization constant of every raster pipeline: whether its fragments may discard:
// wisps that fray (loose ends, braids.frag), the scalp cap near its hairline (cap.frag).
// Only then: a shader that may discard is shaded before its depth test on llvmpipe,
// hidden fragments too (a quarter of jumbo-braids' braids pass).
#define SPEC_DISCARDS 2
// The hairline mask below which the braids' scalp cap is not drawn (cap.frag discards).
#define CAP_MASK_EDGE 0.35
// Specialization constants of every raster pipeline: how many lights shade it, and how
// many of them cast hair shadows (shadowed_lights in src/render/uniforms.rs). Constants,
// not uniforms, where a loop over them gains from being unrolled: llvmpipe reads an array
// indexed by a loop counter lane by lane. The skin's loop (a sixth of fig4a's head pass)
// and the per-vertex shadow lookups use them; the hair shaders' loops do not, as unrolled
// three times their code grew and the strands and wisps drew a third slower.
#define SPEC_LIGHTS 3
#define SPEC_SHADOWED_LIGHTS 4
// Specialization constant of every raster pipeline: its ILLUM_* mode. A constant, not a
// uniform: llvmpipe runs both sides of a branch, so a mode chosen at run time shaded every
// fragment with every model; and the strands draw lit per vertex only with the combined
// model (strand_common.glsl).
#define SPEC_ILLUMINATION 5
// The camera's view.
#define LIGHT_PASS_NONE 0
// A light's opacity slices (additive).
#define LIGHT_PASS_SLICES 1
// A light's depth map.
#define LIGHT_PASS_DEPTH 2
// Shadow modes (SPEC_SHADOW_MODE).
#define SHADOW_NONE 0
#define SHADOW_OSM 1
#define SHADOW_MAP 2
#define SHADOW_DEEP 3
// Texels per side of the classic shadow map (the paper's 2048²).
#define SHADOW_MAP_RES 2048
// A fragment writes the light's depth map where it is at least this opaque.
#define SHADOW_DEPTH_ALPHA 0.1
// Depth-map texels either side of the centre in the classic map's PCF (a 3×3 kernel).
#define SHADOW_PCF_RADIUS 1

// Illumination modes (the paper's comparison figures).
#define ILLUM_HAIR 0
// Kajiya-Kay, eq. (1).
#define ILLUM_KAJIYA_KAY 1
// Lambert/Phong on tubes (Fig. 6a).
#define ILLUM_LAMBERT_PHONG 2
// Flat colour.
#define ILLUM_UNLIT 3

// Accessory materials (AccessoryKind): beads are glossy dielectrics, cuffs metal (their
// colour is their specular), bands and ties matte fabric.
#define ACCESSORY_BEAD 0
// A metal cuff.
#define ACCESSORY_METAL 1
// A fabric band or tie.
#define ACCESSORY_FABRIC 2

#endif
