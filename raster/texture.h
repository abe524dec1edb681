// 2D textures and their samplers, as OpenGL 4.5 samples them:
//   §8.14.1  scale factor ρ and level of detail λ
//   §8.14.2  coordinate wrapping and texel selection (NEAREST, LINEAR)
//   §8.14.3  mipmapping (level selection for *_MIPMAP_NEAREST and *_MIPMAP_LINEAR)
//   §8.15    magnification
//
// The sampling path is split so that other samplers reuse its pieces: a texel's integer
// coordinates come from nearest_texel / bilinear_footprint (wrapping and weights only, no
// texel values), fetch_texel reads one texel or the border, select_mip turns λ into levels and
// a filter. A depth-comparison sampler (GL's COMPARE_REF_TO_TEXTURE, §8.23: compare each fetched
// texel with the reference, then filter the 0/1 results) is select_mip + bilinear_footprint +
// fetch_texel with a comparison between fetch and weighting.
//
// Texture coordinates (s, t) are normalized: (0, 0) is the lower-left corner of texel (0, 0) —
// row 0 of Image2D is t = 0, the bottom row — and (1, 1) the upper-right corner of the last
// texel. Texel centres are at s = (i + ½) / W.
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rk {

// TEXTURE_WRAP_S / TEXTURE_WRAP_T (GL 4.5 §8.14.2).
enum class Wrap : std::uint8_t { repeat, mirrored_repeat, clamp_to_edge, clamp_to_border };

// TEXTURE_MIN_FILTER takes any of these; TEXTURE_MAG_FILTER only nearest or linear.
enum class Filter : std::uint8_t {
    nearest,
    linear,
    nearest_mipmap_nearest,
    linear_mipmap_nearest,
    nearest_mipmap_linear,
    linear_mipmap_linear,
};

// Sampler state (a GL sampler object, §8.2). Defaults are GL's initial sampler state.
struct Sampler {
    Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
    Filter min_filter = Filter::nearest_mipmap_linear;
    Filter mag_filter = Filter::linear;
    glm::vec4 border_color{0.0f};  // TEXTURE_BORDER_COLOR
    float min_lod = -1000.0f, max_lod = 1000.0f, lod_bias = 0.0f;  // TEXTURE_MIN/MAX_LOD, TEXTURE_LOD_BIAS
    // The minification/magnification switch-over point c (§8.15): GL lets an implementation
    // either always use c = 0 or use c = 0.5 when the magnification filter is LINEAR and the
    // minification filter is NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR ("to ensure that a
    // minified texture does not appear sharper than a magnified texture"). true selects that
    // rule; false is c = 0 always, which is what Mesa llvmpipe (the oracle) does — and so
    // rasterkit's default, so frames can be diffed against it.
    bool half_switch_over = false;
};

// LINEAR_MIPMAP_LINEAR minification and LINEAR magnification ("trilinear", GL 4.5 §8.14.2,
// §8.15) with the given wrap modes: how a mipmapped texture is read without aliasing.
inline Sampler trilinear_sampler(Wrap wrap_s, Wrap wrap_t) {
    Sampler s;
    s.wrap_s = wrap_s;
    s.wrap_t = wrap_t;
    s.min_filter = Filter::linear_mipmap_linear;
    s.mag_filter = Filter::linear;
    return s;
}

// A 2D texture: levels[0] is the base level (TEXTURE_BASE_LEVEL = 0), levels[d] level d, each
// an Image2D with row 0 = t = 0. The levels are taken as given (no completeness check): q, the
// last level mipmapping may select, is levels.size() − 1, so a mipmapped filter on a
// one-level texture samples level 0 (GL would call the texture incomplete). An empty texture
// samples as (0, 0, 0, 1), like GL's incomplete texture (§11.1.3.5).
// Texel = glm::vec4 (RGBA32F) or float (R32F, also depth).
template <class Texel>
struct Texture2D {
    std::vector<Image2D<Texel>> levels;

    bool empty() const { return levels.empty() || levels.front().empty(); }
    int level_count() const { return static_cast<int>(levels.size()); }
    int width() const { return levels.empty() ? 0 : levels.front().width; }
    int height() const { return levels.empty() ? 0 : levels.front().height; }
};

// ---- Texel formats --------------------------------------------------------------------------------

// What a shader sees for a texel (GL 4.5 §15.2.1, table 15.1): RGBA as is; a RED texel as
// (R, 0, 0, 1).
inline glm::vec4 texel_to_rgba(const glm::vec4& t) { return t; }
inline glm::vec4 texel_to_rgba(float r) { return {r, 0.0f, 0.0f, 1.0f}; }

// The border colour as a texel of the texture's format (§8.14.2: TEXTURE_BORDER_COLOR is
// interpreted to match the internal format; a RED or depth texture takes its first component).
template <class Texel>
Texel border_texel(const glm::vec4& border);
template <>
inline glm::vec4 border_texel<glm::vec4>(const glm::vec4& border) { return border; }
template <>
inline float border_texel<float>(const glm::vec4& border) { return border.r; }

// ---- Wrapping and texel selection (GL 4.5 §8.14.2) ---------------------------------------------

// ⌊u⌋ as an int. Coordinates beyond ±2^30 texels (and NaN, which goes to −2^30) are clamped
// there first: GL leaves such precision-free coordinates to the implementation.
inline int texel_floor(float u) {
    constexpr float limit = 1073741824.0f;  // 2^30
    const float f = std::floor(u);
    if (f >= limit) return 1 << 30;
    if (f > -limit) return static_cast<int>(f);
    return -(1 << 30);
}

// The wrap-mode table of §8.14.2, applied to an integer texel coordinate i of a level `size` texels wide:
//   REPEAT           i mod size
//   MIRRORED_REPEAT  (size − 1) − mirror((i mod (2·size)) − size),  mirror(a) = a ≥ 0 ? a : −(1 + a)
//   CLAMP_TO_EDGE    clamp(i, 0, size − 1)
//   CLAMP_TO_BORDER  clamp(i, −1, size)       (−1 and size are border texels)
// where x mod n = x − n·⌊x / n⌋ is never negative.
inline int wrap_texel(Wrap wrap, int i, int size) {
    const auto mod = [](int x, int n) {
        const int m = x % n;
        return m < 0 ? m + n : m;
    };
    switch (wrap) {
        case Wrap::repeat: return mod(i, size);
        case Wrap::mirrored_repeat: {
            const int a = mod(i, 2 * size) - size;
            const int mirror = a >= 0 ? a : -(1 + a);
            return (size - 1) - mirror;
        }
        case Wrap::clamp_to_edge: return std::clamp(i, 0, size - 1);
        case Wrap::clamp_to_border: return std::clamp(i, -1, size);
    }
    return 0;
}

// NEAREST (§8.14.2): u = s·W, v = t·H; (i, j) = (wrap(⌊u⌋), wrap(⌊v⌋)).
inline glm::ivec2 nearest_texel(glm::ivec2 size, Wrap wrap_s, Wrap wrap_t, glm::vec2 st) {
    const float u = st.x * static_cast<float>(size.x);
    const float v = st.y * static_cast<float>(size.y);
    return {wrap_texel(wrap_s, texel_floor(u), size.x), wrap_texel(wrap_t, texel_floor(v), size.y)};
}

// The four texels LINEAR reads and their weights. Texel coordinates are already wrapped; with
// CLAMP_TO_BORDER they can be −1 or the size, meaning the border colour (fetch_texel does that).
struct BilinearFootprint {
    glm::ivec2 texel[4];  // (i0, j0), (i1, j0), (i0, j1), (i1, j1)
    float weight[4];      // (1 − α)(1 − β), α(1 − β), (1 − α)β, αβ; they sum to 1
};

// LINEAR (§8.14.2):
//   i0 = wrap(⌊u − ½⌋), i1 = wrap(⌊u − ½⌋ + 1), α = frac(u − ½)   (likewise j0, j1, β from v)
//   τ = (1 − α)(1 − β)·τ_i0j0 + α(1 − β)·τ_i1j0 + (1 − α)β·τ_i0j1 + αβ·τ_i1j1
// i1 wraps ⌊u − ½⌋ + 1, not i0 + 1: at the edge CLAMP_TO_EDGE and MIRRORED_REPEAT give
// i0 = i1 = 0 there, i.e. the edge texel with full weight.
inline BilinearFootprint bilinear_footprint(glm::ivec2 size, Wrap wrap_s, Wrap wrap_t, glm::vec2 st) {
    const float u = st.x * static_cast<float>(size.x) - 0.5f;
    const float v = st.y * static_cast<float>(size.y) - 0.5f;
    const int iu = texel_floor(u), iv = texel_floor(v);
    const float alpha = u - std::floor(u), beta = v - std::floor(v);
    const int i0 = wrap_texel(wrap_s, iu, size.x), i1 = wrap_texel(wrap_s, iu + 1, size.x);
    const int j0 = wrap_texel(wrap_t, iv, size.y), j1 = wrap_texel(wrap_t, iv + 1, size.y);
    BilinearFootprint f;
    f.texel[0] = {i0, j0};
    f.texel[1] = {i1, j0};
    f.texel[2] = {i0, j1};
    f.texel[3] = {i1, j1};
    f.weight[0] = (1.0f - alpha) * (1.0f - beta);
    f.weight[1] = alpha * (1.0f - beta);
    f.weight[2] = (1.0f - alpha) * beta;
    f.weight[3] = alpha * beta;
    return f;
}

// The texel at (i, j), or `border` for a border texel (i or j outside the level, §8.14.2).
template <class Texel>
inline Texel fetch_texel(const Image2D<Texel>& level, glm::ivec2 ij, const Texel& border) {
    if (ij.x < 0 || ij.y < 0 || ij.x >= level.width || ij.y >= level.height) return border;
    return level.at(ij.x, ij.y);
}

// NEAREST and LINEAR filtering within one level.
template <class Texel>
inline Texel sample_nearest(const Image2D<Texel>& level, const Sampler& s, glm::vec2 st) {
    const glm::ivec2 ij = nearest_texel({level.width, level.height}, s.wrap_s, s.wrap_t, st);
    return fetch_texel(level, ij, border_texel<Texel>(s.border_color));
}

template <class Texel>
inline Texel sample_bilinear(const Image2D<Texel>& level, const Sampler& s, glm::vec2 st) {
    const BilinearFootprint f = bilinear_footprint({level.width, level.height}, s.wrap_s, s.wrap_t, st);
    const Texel border = border_texel<Texel>(s.border_color);
    Texel sum = f.weight[0] * fetch_texel(level, f.texel[0], border);
    for (int k = 1; k < 4; ++k) sum += f.weight[k] * fetch_texel(level, f.texel[k], border);
    return sum;
}

// ---- Level of detail (GL 4.5 §8.14.1) ---------------------------------------------------------

// MAX_TEXTURE_LOD_BIAS (GL requires at least 2; llvmpipe reports 16).
inline constexpr float max_texture_lod_bias = 16.0f;

// λ_base = log2 ρ, with u = s·W, v = t·H of the base level and
//   ρ = max( sqrt((∂u/∂x)² + (∂v/∂x)²), sqrt((∂u/∂y)² + (∂v/∂y)²) )
// (the exact form; GL also permits approximations, this implementation does not use them).
// ρ = 0 gives −∞, which the λ clamp turns into min_lod.
inline float lod_from_derivatives(glm::ivec2 size, glm::vec2 dst_dx, glm::vec2 dst_dy) {
    const glm::vec2 wh(static_cast<float>(size.x), static_cast<float>(size.y));
    const glm::vec2 duv_dx = dst_dx * wh, duv_dy = dst_dy * wh;
    const float rho = std::max(std::sqrt(duv_dx.x * duv_dx.x + duv_dx.y * duv_dx.y),
                               std::sqrt(duv_dy.x * duv_dy.x + duv_dy.y * duv_dy.y));
    return std::log2(rho);
}

// λ' = λ_base + clamp(bias_sampler + bias_shader, −MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS),
// λ = clamp(λ', min_lod, max_lod). The sampler bias applies to explicit-LOD lookups too
// (textureLod's lod is λ_base). NaN and −∞ become min_lod.
inline float texture_lambda(const Sampler& s, float lambda_base, float shader_bias = 0.0f) {
    float lambda = lambda_base + std::clamp(s.lod_bias + shader_bias, -max_texture_lod_bias, max_texture_lod_bias);
    if (!(lambda >= s.min_lod)) lambda = s.min_lod;
    if (lambda > s.max_lod) lambda = s.max_lod;
    return lambda;
}

// The switch-over point c of §8.15 (see Sampler::half_switch_over): λ ≤ c is magnification.
inline float magnification_switch_point(const Sampler& s) {
    const bool nearest_mip = s.min_filter == Filter::nearest_mipmap_nearest || s.min_filter == Filter::nearest_mipmap_linear;
    return s.half_switch_over && s.mag_filter == Filter::linear && nearest_mip ? 0.5f : 0.0f;
}

// *_MIPMAP_NEAREST level (§8.14.3), with level_base = 0 and q the last level:
//   d = 0              if λ ≤ ½
//   d = ⌈λ + ½⌉ − 1    if ½ < λ ≤ q + ½
//   d = q              if λ > q + ½
// i.e. λ rounded to the nearest level, halves rounding down.
inline int mip_level_nearest(float lambda, int q) {
    if (lambda <= 0.5f) return 0;
    if (lambda > static_cast<float>(q) + 0.5f) return q;
    return static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
}

// Which levels a lookup reads and how (§8.14, §8.14.3, §8.15).
struct MipSelection {
    bool magnified = false;     // λ ≤ c: the magnification filter on level 0
    bool linear = false;        // texel filter within a level: LINEAR, else NEAREST
    int level0 = 0, level1 = 0;  // the levels read (equal when one level is read)
    float level1_weight = 0.0f;  // *_MIPMAP_LINEAR: τ = (1 − frac λ)·τ_level0 + frac λ·τ_level1
};

// *_MIPMAP_LINEAR (§8.14.3): d1 = ⌊λ⌋, d2 = d1 + 1, weight frac(λ); both are q when λ ≥ q.
inline MipSelection select_mip(const Sampler& s, int level_count, float lambda) {
    MipSelection m;
    const int q = std::max(level_count - 1, 0);
    if (lambda <= magnification_switch_point(s)) {
        m.magnified = true;
        m.linear = s.mag_filter == Filter::linear;
        return m;
    }
    switch (s.min_filter) {
        case Filter::nearest: break;
        case Filter::linear: m.linear = true; break;
        case Filter::nearest_mipmap_nearest:
        case Filter::linear_mipmap_nearest:
            m.linear = s.min_filter == Filter::linear_mipmap_nearest;
            m.level0 = m.level1 = mip_level_nearest(lambda, q);
            break;
        case Filter::nearest_mipmap_linear:
        case Filter::linear_mipmap_linear:
            m.linear = s.min_filter == Filter::linear_mipmap_linear;
            if (lambda >= static_cast<float>(q)) {
                m.level0 = m.level1 = q;
            } else {
                const float d1 = std::floor(lambda);  // λ > c ≥ 0 here
                m.level0 = static_cast<int>(d1);
                m.level1 = m.level0 + 1;
                m.level1_weight = lambda - d1;
            }
            break;
    }
    return m;
}

// ---- Lookups ------------------------------------------------------------------------------------

// The filtered value at (s, t) for an already clamped λ (texture_lambda).
template <class Texel>
inline glm::vec4 texture_at_lambda(const Texture2D<Texel>& tex, const Sampler& s, glm::vec2 st, float lambda) {
    if (tex.empty()) return {0.0f, 0.0f, 0.0f, 1.0f};
    const MipSelection m = select_mip(s, tex.level_count(), lambda);
    const auto sample_level = [&](int d) {
        const Image2D<Texel>& level = tex.levels[static_cast<std::size_t>(d)];
        return m.linear ? sample_bilinear(level, s, st) : sample_nearest(level, s, st);
    };
    Texel t = sample_level(m.level0);
    if (m.level1_weight > 0.0f) t = (1.0f - m.level1_weight) * t + m.level1_weight * sample_level(m.level1);
    return texel_to_rgba(t);
}

// GLSL textureLod(sampler, st, lod): λ_base = lod.
template <class Texel>
inline glm::vec4 texture_lod(const Texture2D<Texel>& tex, const Sampler& s, glm::vec2 st, float lod) {
    return texture_at_lambda(tex, s, st, texture_lambda(s, lod));
}

// GLSL textureGrad(sampler, st, dPdx, dPdy): λ_base from the given derivatives of (s, t).
// (A fragment shader's texture() is this with the derivatives of its 2×2 quad.)
template <class Texel>
inline glm::vec4 texture_grad(const Texture2D<Texel>& tex, const Sampler& s, glm::vec2 st, glm::vec2 dPdx,
                              glm::vec2 dPdy) {
    if (tex.empty()) return {0.0f, 0.0f, 0.0f, 1.0f};
    const float lambda_base = lod_from_derivatives({tex.width(), tex.height()}, dPdx, dPdy);
    return texture_at_lambda(tex, s, st, texture_lambda(s, lambda_base));
}

// GLSL textureProjLod(sampler, stq, lod): (s, t) = (stq.x / stq.z, stq.y / stq.z).
template <class Texel>
inline glm::vec4 texture_proj_lod(const Texture2D<Texel>& tex, const Sampler& s, glm::vec3 stq, float lod) {
    return texture_lod(tex, s, glm::vec2(stq.x / stq.z, stq.y / stq.z), lod);
}

// ---- Building textures ------------------------------------------------------------------------

// Replaces levels 1.. with a full chain down to 1×1 built from level 0 (glGenerateMipmap,
// §8.14.4; GL leaves the filter to the implementation). Level d is max(1, ⌊W / 2^d⌋) ×
// max(1, ⌊H / 2^d⌋) as §8.14.3 requires; each texel is the 2×2 box average of texels
// (2x, 2y) .. (2x + 1, 2y + 1) of the level above, with the coordinates clamped to that level.
// Clamping matters where a side is 1 (the texel is averaged with itself); for odd sides > 1 the
// last row/column of the level above is not read (⌊W / 2⌋ · 2 = W − 1) — a plain box filter,
// not the 3-tap filter an odd size would need for exact area averaging.
// Float texels are linear, so sRGB textures decoded by texture_from_rgba8 are filtered in
// linear space, as GL requires for sRGB formats.
template <class Texel>
void generate_mipmaps(Texture2D<Texel>& tex);

// A one-level RGBA texture from 8-bit RGBA data (4 bytes per texel, rows top first as image
// files store them; flipped here so that row 0 = t = 0 is the file's bottom row). With srgb,
// R, G, B are decoded sRGB → linear (§8.24, as GL does for SRGB8_ALPHA8) and alpha stays linear;
// otherwise all four are unorm8 (§2.3.5.1). Alpha is not premultiplied here (the loader does
// that: colour is premultiplied inside the pipeline, docs/conventions.md). Throws std::invalid_argument for a size outside 1..max_image_size.
Texture2D<glm::vec4> texture_from_rgba8(const std::uint8_t* data, int width, int height, bool srgb);

}  // namespace rk
