// Particle effects: smoke and fire as camera-facing textured quads (billboards), the geometry of
// the "Fireplace" scene (the course's second task, docs/course.md) and of the slides' "Blending" section.
//
// A particle is a closed-form function of (seed, index, time): nothing is carried from frame to
// frame, so any frame of the animation can be rendered on its own and always gives the same
// image. Each particle lives `life` seconds and is then reborn (its normalised age is
// s = fract(t / life + phase)); the phases are random, so at every t the particles are spread
// over all ages — a steady flame, not a burst.
//
// What a particle writes is chosen per draw (ParticleOutput) together with the blend state, as
// the exercise pairs them:
//   smoke, alpha blending  (SRC_ALPHA, ONE_MINUS_SRC_ALPHA)  output (smoke, a)
//   fire, additive          (ONE, ONE)                        output (fire·a, a)
//   both, premultiplied     (ONE, ONE_MINUS_SRC_ALPHA)        output mix((smoke·a, a), (fire·a, 0), heat)
// where a = particle opacity × texture density, and heat goes from 1 (fire) to 0 (smoke) as a
// fire particle rises and cools.
#pragma once

#include "pipeline/render_pass.h"
#include "pipeline/shader.h"
#include "raster/lane_texture.h"
#include "raster/texture.h"

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace rk {

enum class ParticleKind : std::uint8_t { smoke, fire };

// One particle at one instant.
struct Particle {
    glm::vec3 position{0.0f};  // world-space centre of the billboard
    float size = 1.0f;         // half the side of the billboard quad, world units
    float angle = 0.0f;        // rotation of the sprite in the view plane, radians
    float alpha = 0.0f;        // opacity; a = alpha · texture density
    float heat = 0.0f;         // 1 = burning, 0 = smoke (exactly 1 while young, so α = 0 exactly)
    float shade = 1.0f;        // brightness of this puff's smoke (smoke colour × shade)
    float variant = 0.0f;      // which of the puff texture's four channels (0, 1, 2, 3)
    std::uint32_t id = 0;      // index within its emitter
};

// A source of `count` particles of one kind: a fire bed, a chimney, a rocket's nozzle. The
// particles are born in a disc around `position` that is perpendicular to `direction`, and rise
// along `direction` (world units as the fireplace's: a fire is about 20 high).
struct ParticleEmitter {
    ParticleKind kind = ParticleKind::fire;
    glm::vec3 position{0.0f};               // centre of the disc the particles are born in
    glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit vector the particles rise along
    int count = 0;
    std::uint32_t seed = 1;
};

// Appends the emitter's particles at time t (seconds) to `out`, in index order. The motion is
// computed in the emitter's frame (x, y, z) = (across, along `direction`, across) and placed with
//   world = position + x·a + y·direction + z·b,   a = normalize(direction × ẑ) (x̂ if direction ∥ ẑ),
//   b = a × direction,
// so that for direction = +y the frame is the world's (a = x̂, b = ẑ, exactly).
void simulate_particles(const ParticleEmitter& emitter, double t, std::vector<Particle>& out);

// Sorts back to front for the camera `view`: most distant view-space depth first. The sort is
// stable (equal depths keep their input order), so the order — and the image — is deterministic.
void sort_back_to_front(std::vector<Particle>& particles, const glm::mat4& view);

// ---- Billboards ---------------------------------------------------------------------------------

// One corner of a particle's quad. The quad is built in the vertex shader from the camera's
// right and up vectors, as the course framework's billboard shader does, so the CPU only
// uploads the particle (4 times, once per corner).
struct ParticleVertex {
    glm::vec3 center;
    glm::vec2 corner;  // (±1, ±1)
    float size, angle, alpha, heat, shade, variant;
};

// Four vertices and two counter-clockwise triangles (six indices) per particle, in the given
// order: the order of the index list is the draw order (GL draws primitives in order, and
// rasterkit blends them in that order per pixel).
void build_billboards(std::span<const Particle> particles, std::vector<ParticleVertex>& vertices,
                      std::vector<std::uint32_t>& indices);

template <class L>
struct ParticleVaryingsOf {
    Vec2<L> uv;                         // texture coordinates of the sprite, (0, 0) .. (1, 1)
    L alpha, heat, shade, variant;      // constant per particle
    static constexpr std::array<Interpolation, 6> interpolation = {Interpolation::smooth, Interpolation::smooth,
                                                                   Interpolation::flat,   Interpolation::flat,
                                                                   Interpolation::flat,   Interpolation::flat};
};
using ParticleVaryings = ParticleVaryingsOf<float>;

// The camera's right and up vectors in world space are the first two rows of the view
// matrix's rotation part (glm::lookAt builds it from them).
inline glm::vec3 camera_right(const glm::mat4& view) { return {view[0][0], view[1][0], view[2][0]}; }
inline glm::vec3 camera_up(const glm::mat4& view) { return {view[0][1], view[1][1], view[2][1]}; }

// world = center + size · (c'.x · right + c'.y · up), c' = the corner rotated by `angle`:
// the quad always faces the camera (it lies in a plane parallel to the image plane).
struct BillboardVertexShader {
    using Varyings = ParticleVaryings;
    glm::mat4 view_projection;
    glm::vec3 right, up;
    void operator()(const ParticleVertex& in, VertexOut<Varyings>& out) const {
        const float c = std::cos(in.angle), s = std::sin(in.angle);
        const glm::vec2 r(c * in.corner.x - s * in.corner.y, s * in.corner.x + c * in.corner.y);
        const glm::vec3 world = in.center + in.size * (r.x * right + r.y * up);
        out.position = view_projection * glm::vec4(world, 1.0f);
        out.varyings.uv = 0.5f * in.corner + 0.5f;
        out.varyings.alpha = in.alpha;
        out.varyings.heat = in.heat;
        out.varyings.shade = in.shade;
        out.varyings.variant = in.variant;
    }
};

// ---- What a particle writes ------------------------------------------------------------------

enum class ParticleOutput : std::uint8_t {
    smoke_straight,       // (smoke, a)                               with blend_alpha()
    fire_additive,        // (fire·a, a)                              with blend_additive()
    premultiplied_mix,    // mix((smoke·a, a), (fire·a, 0), heat)     with blend_premultiplied_alpha()
    premultiplied_smoke,  // (smoke·a, a)  — the same image as smoke_straight + blend_alpha()
    premultiplied_fire,   // (fire·a, 0)   — the same image as fire_additive + blend_additive()
};

// The colour of burning gas by heat: dark red embers at 0 to bright orange at 1 (linear RGB,
// matched to the exercise's figure, whose flames are orange, not white-hot).
template <class L>
Vec3<L> fire_color(L heat) {
    const glm::vec3 ember(0.30f, 0.025f, 0.0f), flame(1.0f, 0.20f, 0.012f);
    return Vec3<L>(ember) + Vec3<L>(flame - ember) * heat;
}

// The fragment colour for opacity a (= particle alpha × texture density) and the particle's
// smoke colour. mix(x, y, h) is written x·(1 − h) + y·h so that h = 1 gives y exactly (α = 0
// exactly for hot fire).
template <class L>
Vec4<L> particle_color(ParticleOutput output, L a, L heat, const Vec3<L>& smoke) {
    const Vec3<L> fire = fire_color(heat);
    switch (output) {
        case ParticleOutput::smoke_straight:
            return Vec4<L>(smoke, a);
        case ParticleOutput::fire_additive:
            return Vec4<L>(fire * a, a);
        case ParticleOutput::premultiplied_smoke:
            return Vec4<L>(smoke * a, a);
        case ParticleOutput::premultiplied_fire:
            return Vec4<L>(fire * a, L(0.0f));
        case ParticleOutput::premultiplied_mix: {
            const Vec4<L> as_alpha(smoke * a, a), as_additive(fire * a, L(0.0f));
            return as_alpha * (L(1.0f) - heat) + as_additive * heat;
        }
    }
    return Vec4<L>(L(0.0f));
}

// The sprite texture's sampler: trilinear, clamp to edge.
using PuffSampler = TrilinearSampler<Wrap::clamp_to_edge, Wrap::clamp_to_edge>;

// The texture lookup takes screen-space derivatives: GLSL's texture() takes λ from the quad's
// coarse derivatives of (s, t) (GL 4.5 §8.14.1), so a particle far away (few pixels) reads a
// coarse mip level instead of aliasing. One λ per quad, as llvmpipe does.
struct ParticleFragmentShader {
    static constexpr bool multisample = true;  // --samples
    // Drawn with straight alpha, additive and premultiplied blending (ParticleOutput).
    static constexpr BlendPaths blend_paths = {BlendPath::alpha_over, BlendPath::additive,
                                               BlendPath::premultiplied_over};
    const Texture2D<glm::vec4>* puff = nullptr;  // four density variants in R, G, B, A
    PuffSampler sampler;
    glm::vec3 smoke{0.1f};                       // smoke colour (linear), × the particle's shade
    ParticleOutput output = ParticleOutput::smoke_straight;

    template <class L>
    void operator()(const Lanes<ParticleVaryings, L>& in, LaneOut<L>& out) const {
        const Vec4<L> density = texture(*puff, sampler, in.v.uv);
        // The variant is flat, so the same for every lane of the triangle.
        const int variant = static_cast<int>(lane(in.v.variant, 0)) & 3;
        const L d = variant == 0 ? density.x : variant == 1 ? density.y : variant == 2 ? density.z : density.w;
        const L a = in.v.alpha * d;
        out.color0 = particle_color(output, a, in.v.heat, Vec3<L>(smoke) * in.v.shade);
    }
};

// ---- Drawing ------------------------------------------------------------------------------------

// Particles are tested against the opaque scene but do not write depth (glDepthMask(GL_FALSE)):
// they are transparent, and a particle must not hide the ones drawn after it behind it. Quads
// always face the camera, so culling is off.
inline RenderState particle_render_state(const BlendState& blend) {
    RenderState s;
    s.depth.test = true;
    s.depth.func = CompareFunc::less;
    s.depth.write = false;
    s.raster.cull = CullFace::none;
    s.blend = blend;
    return s;
}

// The vertex and index storage of one particle draw (reused from frame to frame).
struct ParticleBuffers {
    std::vector<ParticleVertex> vertices;
    std::vector<std::uint32_t> indices;
};

// Records one draw of `particles` in the given order (sort them first where the blend needs
// it) with the fragment shader `fs` (a ParticleFragmentShader, or one wrapping it).
template <class FS>
void draw_particles(RenderPass& pass, std::span<const Particle> particles, const glm::mat4& view,
                    const glm::mat4& view_projection, const FS& fs, const BlendState& blend, ParticleBuffers& buffers) {
    build_billboards(particles, buffers.vertices, buffers.indices);
    const BillboardVertexShader vs{view_projection, camera_right(view), camera_up(view)};
    pass.draw(std::span<const ParticleVertex>(buffers.vertices), std::span<const std::uint32_t>(buffers.indices), vs,
              fs, particle_render_state(blend));
}

// ---- The sprite texture ---------------------------------------------------------------------

// A soft round puff: density = radial falloff (1 at the centre, exactly 0 from the inscribed
// circle outwards, so the quad's edges never show) × value-noise fBm (the cauliflower lumps of
// the figure's smoke). Four independent variants in R, G, B, A; full mip chain (box filter).
Texture2D<glm::vec4> make_puff_texture(int size = 128, std::uint32_t seed = 7);

// Trilinear (LINEAR_MIPMAP_LINEAR) with clamp to edge: the edge texels are 0, so nothing
// outside [0, 1]² adds density.
inline PuffSampler puff_sampler() { return {}; }

}  // namespace rk
