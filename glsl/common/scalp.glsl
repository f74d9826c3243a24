// Bilinear lookup in the scalp map; the same arithmetic as Scalp::lookup in src/model/scalp.rs.
// MAP is a samplerBuffer of two RGBA32F texels per ScalpTexel (llvmpipe fetches texels for all
// lanes at once, where it reads storage buffers lane by lane).
#ifndef AFROHAIR_SCALP_GLSL
#define AFROHAIR_SCALP_GLSL
#include "shared.glsl"

struct ScalpTexel { vec4 position_mask; vec4 normal; };

#define SCALP_TEXEL(MAP, I) ScalpTexel(texelFetch(MAP, 2 * (I)), texelFetch(MAP, 2 * (I) + 1))

#define SCALP_LOOKUP(MAP, UV, OUT)                                                    \
    {                                                                                 \
        int res_ = SCALP_MAP_RES;                                                     \
        vec2 x_ = clamp(UV, vec2(0.0), vec2(1.0)) * float(res_ - 1);                  \
        int i0_ = min(int(floor(x_.x)), res_ - 2);                                    \
        int j0_ = min(int(floor(x_.y)), res_ - 2);                                    \
        vec2 f_ = x_ - vec2(float(i0_), float(j0_));                                  \
        ScalpTexel a_ = SCALP_TEXEL(MAP, j0_ * res_ + i0_);                            \
        ScalpTexel b_ = SCALP_TEXEL(MAP, j0_ * res_ + i0_ + 1);                        \
        ScalpTexel c_ = SCALP_TEXEL(MAP, (j0_ + 1) * res_ + i0_);                      \
        ScalpTexel d_ = SCALP_TEXEL(MAP, (j0_ + 1) * res_ + i0_ + 1);                  \
        vec4 p0_ = a_.position_mask + (b_.position_mask - a_.position_mask) * f_.x;   \
        vec4 p1_ = c_.position_mask + (d_.position_mask - c_.position_mask) * f_.x;   \
        vec4 n0_ = a_.normal + (b_.normal - a_.normal) * f_.x;                        \
        vec4 n1_ = c_.normal + (d_.normal - c_.normal) * f_.x;                        \
        OUT.position_mask = p0_ + (p1_ - p0_) * f_.y;                                 \
        OUT.normal = n0_ + (n1_ - n0_) * f_.y;                                        \
    }

#endif
