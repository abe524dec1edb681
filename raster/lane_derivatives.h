// Screen-space derivatives of lane values: GLSL's dFdx, dFdy and fwidth (GLSL 4.50 §8.14.1,
// GL 4.5 §15.2.3), computed per 2×2 quad as llvmpipe computes them ("coarse"): every lane of a
// quad gets
//     dFdx(v) = v(x+1, y) − v(x, y),   dFdy(v) = v(x, y+1) − v(x, y),
// the differences to the quad's top-left lane (y grows upwards, like gl_FragCoord).
//
// Which lanes form a quad depends on the lane type:
//   Quad (raster/scalar_lanes.h): lanes 0 1 / 2 3 are (x, y) (x+1, y) / (x, y+1) (x+1, y+1);
//   Pack: lanes 0–3 are four pixels of one row, 4–7 the row above, so lanes {0, 1, 4, 5} are one
//         quad and {2, 3, 6, 7} the next; the top-left lane of lane i is i & 2.
// Both compute the same subtraction on the same two values, so they agree bit for bit.
// Derivatives need whole quads, which is why the fragment stage never shades fewer than four
// lanes at a time (uncovered lanes are helper invocations, shaded for this and then dropped).
#pragma once

#include "raster/lane_vector.h"
#include "raster/pack.h"

namespace rk {

// The lane index of the top-left lane of lane i's quad, and of its right and upper neighbours.
template <class L>
constexpr int quad_origin(int i) {
    if constexpr (lane_width<L> == 4)
        return 0;
    else
        return i & 2;
}
template <class L>
inline constexpr int quad_right = 1;
template <class L>
inline constexpr int quad_up = lane_width<L> / 2;
// How many quads a lane value holds, and the top-left lane of quad q.
template <class L>
inline constexpr int quad_count = lane_width<L> / 4;
template <class L>
constexpr int quad_lane(int q) {
    return 2 * q;
}
// The quad that lane i belongs to.
template <class L>
constexpr int quad_of_lane(int i) {
    return lane_width<L> == 4 ? 0 : (i & 3) / 2;
}

inline Quad dFdx(Quad v) { return Quad(v[quad_right<Quad>] - v[0]); }
inline Quad dFdy(Quad v) { return Quad(v[quad_up<Quad>] - v[0]); }

#if RK_PACK_AVX2
inline Pack dFdx(Pack v) {
    const __m256i origin = _mm256_setr_epi32(0, 0, 2, 2, 0, 0, 2, 2);
    const __m256i right = _mm256_setr_epi32(1, 1, 3, 3, 1, 1, 3, 3);
    return Pack(_mm256_permutevar8x32_ps(v.v, right)) - Pack(_mm256_permutevar8x32_ps(v.v, origin));
}
inline Pack dFdy(Pack v) {
    const __m256i origin = _mm256_setr_epi32(0, 0, 2, 2, 0, 0, 2, 2);
    const __m256i up = _mm256_setr_epi32(4, 4, 6, 6, 4, 4, 6, 6);
    return Pack(_mm256_permutevar8x32_ps(v.v, up)) - Pack(_mm256_permutevar8x32_ps(v.v, origin));
}
#else
inline Pack dFdx(Pack v) {
    return Pack::map([&](int i) { return v[quad_origin<Pack>(i) + quad_right<Pack>] - v[quad_origin<Pack>(i)]; });
}
inline Pack dFdy(Pack v) {
    return Pack::map([&](int i) { return v[quad_origin<Pack>(i) + quad_up<Pack>] - v[quad_origin<Pack>(i)]; });
}
#endif

template <class L>
PackVec2<L> dFdx(const PackVec2<L>& v) {
    return {dFdx(v.x), dFdx(v.y)};
}
template <class L>
PackVec2<L> dFdy(const PackVec2<L>& v) {
    return {dFdy(v.x), dFdy(v.y)};
}
template <class L>
PackVec3<L> dFdx(const PackVec3<L>& v) {
    return {dFdx(v.x), dFdx(v.y), dFdx(v.z)};
}
template <class L>
PackVec3<L> dFdy(const PackVec3<L>& v) {
    return {dFdy(v.x), dFdy(v.y), dFdy(v.z)};
}

// fwidth(v) = |dFdx(v)| + |dFdy(v)|.
template <class L>
L fwidth(L v) {
    return abs(dFdx(v)) + abs(dFdy(v));
}

// f(q) evaluated once per quad (f returns one float for quad q; its top-left lane is
// quad_lane<L>(q)) and given to all four lanes of that quad: for what GL defines per quad, such
// as a texture lookup's level of detail from coarse derivatives, which are equal across the quad.
template <class L, class F>
L per_quad(F f) {
    float value[quad_count<L>];
    for (int q = 0; q < quad_count<L>; ++q) value[q] = f(q);
    return make_lanes<L>([&](int i) { return value[quad_of_lane<L>(i)]; });
}

}  // namespace rk
