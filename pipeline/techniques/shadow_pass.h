// Shadow mapping, pass 1 and the glue to pass 2 (slides "Shadow Mapping"; the course's first task, docs/course.md):
//   1. the light pass renders the casters' depth from the light into a depth texture, the
//      shadow map (perspective for a spot light, orthographic for a directional one);
//   2. the camera pass takes each visible point into the light's homogeneous texture space,
//      dehomogenises, and compares its light depth with the stored one (shadow_visibility,
//      with the comparison sampler of raster/shadow_sampler.h and the biases of
//      pipeline/techniques/shadow_bias.h).
//
//   ShadowMap map = make_shadow_map(1024, spot_light_matrices(light));
//   ShadowPass pass(map);                     // clears the map to depth 1
//   pass.draw(vertices, indices, model);      // every caster
//   pass.finish();                            // map.depth is now the shadow map
//   … in a fragment shader:  shadow_visibility(map.depth, sampler, pcf, q, shadow_bias(b, n_dot_l))
//      with q = map.world_to_texture() · p interpolated from the vertex shader.
#pragma once

#include "pipeline/bounds.h"
#include "pipeline/render_pass.h"
#include "pipeline/techniques/spot_light.h"
#include "pipeline/techniques/texture_space.h"
#include "raster/lane_vector.h"
#include "raster/pack.h"
#include "raster/shadow_sampler.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <span>

namespace rk {

// A light's view and projection (the camera the light pass renders from).
struct LightMatrices {
    glm::mat4 view{1.0f}, projection{1.0f};
    bool perspective = true;
    float near_plane = 1.0f, far_plane = 100.0f;  // of the projection, for linearising depth
};

// A light that shines from a point into a cone (a spot light, or one face of a point light's
// cube, cube_shadow.h): view = lookAt(pos, pos + dir, up), projection = perspective(fov, 1, n, f)
// with fov in radians — a square shadow map whose frustum holds the outer cone when
// fov ≥ 2·outer angle. `up` is any vector not parallel to `direction` (light_up picks one).
LightMatrices spot_light_matrices(const glm::vec3& position, const glm::vec3& direction, const glm::vec3& up,
                                  float fov_radians, float near_plane, float far_plane);

// The course's spot light, whose frustum it carries.
inline LightMatrices spot_light_matrices(const SpotLight& light) {
    return spot_light_matrices(light.position, light.direction, light.up, glm::radians(light.fov_degrees),
                               light.near_plane, light.far_plane);
}

// An up vector for a light looking along unit `axis`: +y, or +z when the axis is nearly vertical
// (the map's orientation is its own business: the lookup uses the same matrices).
inline glm::vec3 light_up(const glm::vec3& axis) {
    return std::abs(axis.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
}

// Directional light propagating along `direction`: all its rays are parallel, so the
// projection is orthographic, fitted tightly around the eight corners of `scene` as the light
// sees them (so no texel is wasted on empty space and nothing in the box is clipped).
LightMatrices directional_light_matrices(const glm::vec3& direction, const Bounds& scene);

// The shadow map: the light pass's depth attachment, read back as a depth texture, and the
// matrices it was rendered with.
struct ShadowMap {
    Image2D<float> depth;  // window depth z_w of the nearest caster per texel (cleared to 1)
    LightMatrices light;

    glm::mat4 view_projection() const { return light.projection * light.view; }
    // World → homogeneous shadow-map space: T(½)·S(½)·P_light·V_light (texture_space.h).
    glm::mat4 world_to_texture() const { return shadow_texture_space() * view_projection(); }
};

// A size × size map, cleared to depth 1 (GL_DEPTH_COMPONENT32F).
ShadowMap make_shadow_map(int size, const LightMatrices& light);

// The width in world units of one shadow-map texel at world point p (for normal offset):
//   perspective: 2·z_v·tan(fov/2)/W = 2·z_v / (P₀₀·W),  z_v = p's distance along the light's axis
//   orthographic: (right − left)/W = 2 / (P₀₀·W)
float shadow_texel_world_size(const ShadowMap& map, const glm::vec3& p);

// Linearised light depth: a window depth z_w of the map turned back into the light's view
// distance z_v, mapped to [0, 1] from near to far — (z_v − n)/(f − n), what the course shows on
// the frustum's near face. A perspective light's z_w is hyperbolic in z_v, so
//   z_v / f = 2n / (f + n − z_ndc·(f − n)),  z_ndc = 2·z_w − 1   (the course's formula)
// and then (z_v − n)/(f − n). An orthographic light's z_w is already (z_v − n)/(f − n).
float linear_light_depth(const LightMatrices& light, float window_depth);

// The camera pass's shadow test (fragment-shader half), for a receiver whose homogeneous
// shadow-map coordinate q = world_to_texture()·p was interpolated from the vertex shader:
//   (s, t, D_ref) = q.xyz / q.w,  visibility = pcf(map, sampler, (s, t, D_ref − bias), pcf_size)
// 1 = lit, 0 = shadowed, in between = partly (PCF). The division must come after the
// interpolation (texture_space.h says why). A point behind a perspective light (q.w ≤ 0) is
// outside its frustum, like a point outside the map's sides: lit. D_ref is clamped to 1 first,
// as GL clamps it for a fixed-point depth texture (GL 4.5 §8.23.1): a receiver beyond the light's
// far plane has no caster behind it, and D_ref > 1 against an empty texel (1) would fail.
//
// One body for every lane type (shadow_visibility_with): one fragment (L = float, glm::vec4 q),
// or the lanes of a lane shader (L = Quad or Pack, PackVec4<L> q; lanes with q.w ≤ 0 get 1).
// The lookup is shadow_pcf with a run-time sampler and kernel size (lanes: per lane), or
// texture_shadow with a FixedShadowSampler, whose filter is the kernel (NEAREST = pcf 1, LINEAR =
// pcf 2, the same bits as shadow_pcf with those sizes) and which lanes evaluate in vector registers.
namespace detail {
template <class V4, class L, class Pcf>
[[gnu::always_inline]] inline L shadow_visibility_with(const V4& q, L bias, const Pcf& pcf) {
    const Mask<L> in_front = q.w > L(0.0f);
    if (!any(in_front)) return L(1.0f);
    const auto p = xyz(q) / q.w;  // dehomogenize
    return select(in_front, pcf(p.x, p.y, min(p.z, L(1.0f)) - bias), L(1.0f));
}
}  // namespace detail

inline float shadow_visibility(const Image2D<float>& map, const ShadowSampler& sampler, int pcf_size,
                               const glm::vec4& q, float bias) {
    return detail::shadow_visibility_with(q, bias, [&](float s, float t, float d_ref) {
        return shadow_pcf(map, sampler, glm::vec3(s, t, d_ref), pcf_size);
    });
}
// shadow_visibility, reporting its lookup to this thread's LookupTrace for its current lane
// (raster/lookup_trace.h): what a per-fragment shader's `traced` body calls. Same bits.
inline float shadow_visibility_traced(const Image2D<float>& map, const ShadowSampler& sampler, int pcf_size,
                                      const glm::vec4& q, float bias) {
    return detail::shadow_visibility_with(q, bias, [&](float s, float t, float d_ref) {
        const float r = shadow_pcf(map, sampler, glm::vec3(s, t, d_ref), pcf_size);
        if (LookupTrace* trace = active_lookup_trace(); trace && trace->current >= 0) {
            const unsigned lanes = trace->lanes;
            trace->lanes = 1u << trace->current;
            trace_shadow_lookup(map, sampler, Quad(s), Quad(t), Quad(d_ref), Quad(r), pcf_size);
            trace->lanes = lanes;
        }
        return r;
    });
}
template <class L>
L shadow_visibility(const Image2D<float>& map, const ShadowSampler& sampler, int pcf_size, const PackVec4<L>& q,
                    L bias) {
    return detail::shadow_visibility_with(q, bias, [&](L s, L t, L d_ref) {
        const L r = make_lanes<L>([&](int i) {
            return shadow_pcf(map, sampler, glm::vec3(lane(s, i), lane(t, i), lane(d_ref, i)), pcf_size);
        });
        if constexpr (std::is_same_v<L, Quad>) trace_shadow_lookup(map, sampler, s, t, d_ref, r, pcf_size);
        return r;
    });
}
template <Filter F, Wrap WrapS, Wrap WrapT, CompareFunc Func, class V4, class L>
L shadow_visibility(const Image2D<float>& map, const FixedShadowSampler<F, WrapS, WrapT, Func>& sampler, const V4& q,
                    L bias) {
    return detail::shadow_visibility_with(q, bias, [&](L s, L t, L d_ref) {
        return texture_shadow(map, sampler, s, t, d_ref);
    });
}

// Pass 1: the casters' depth as the light sees it. Position-only vertex shader; the fragment
// shader is DepthOnly, so the pipeline skips fragment shading entirely — no varyings are
// interpolated and no shader runs; only coverage and the depth test/write remain. That is why
// GPUs render shadow maps so fast (often at twice the rate of colour passes).
class ShadowPass {
public:
    // Clears map.depth to 1. polygon_offset is glPolygonOffset for the whole pass (a bias
    // variant, pipeline/techniques/shadow_bias.h); cull = CullFace::front renders back faces only
    // (another remedy for acne on closed casters; the course culls nothing).
    explicit ShadowPass(ShadowMap& map, const PolygonOffset& polygon_offset = {}, CullFace cull = CullFace::none,
                        int threads = 0);

    // One caster: any vertex type with a glm::vec3 `position`, drawn with model matrix `model`.
    template <class Vertex>
    void draw(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
              const glm::mat4& model = glm::mat4(1.0f));

    void finish() { pass_.finish(); }
    const PassStats& stats() const { return pass_.stats(); }

    // The next frame of a pass kept from frame to frame (its record storage and bins are then
    // allocated once): clears the map to 1 again and zeroes the counters. Each draw reads the
    // light's matrices from the map, so a light that moved only needs map.light set first.
    void begin_frame() {
        pass_.clear_depth(1.0f);
        pass_.reset_stats();
    }

private:
    template <class Vertex>
    struct DepthVertexShader {
        using Varyings = NoVaryings;
        glm::mat4 light_mvp;
        void operator()(const Vertex& in, VertexOut<Varyings>& out) const {
            out.position = light_mvp * glm::vec4(in.position, 1.0f);
        }
    };

    ShadowMap& map_;
    RenderPass pass_;
    RenderState state_;
};

template <class Vertex>
void ShadowPass::draw(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
                      const glm::mat4& model) {
    pass_.draw(vertices, indices, DepthVertexShader<Vertex>{map_.view_projection() * model}, DepthOnly{}, state_);
}

}  // namespace rk
