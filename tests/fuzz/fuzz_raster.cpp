// Fuzz target: the raster core behind a draw call. The input is decoded into up to four
// triangles whose clip coordinates come from a table of the values that break arithmetic —
// NaN, ±Inf, denormals, ±1e38, 0 (w = 0), negatives (w < 0) — or from the raw bytes as floats,
// and into arbitrary state: culling, front face, depth test and function, polygon offset, blend
// equations, factors and colour mask, scissor box, viewport, depth range and clamp, user clip
// planes, provoking vertex. The draw goes into a 48×40 framebuffer with an 8-pixel guard region
// (tests/guarded_draw.h) that must be untouched afterwards.
#include "guarded_draw.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace {

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
    int range(int lo, int hi) { return lo + int(u8()) % (hi - lo + 1); }
    float raw_float() {
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits = bits << 8 | u8();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
    // One coordinate: a special value, a small number, or any float.
    float value() {
        constexpr float inf = std::numeric_limits<float>::infinity();
        static const float special[] = {0.0f,     -0.0f,  1.0f,   -1.0f,  0.5f,    2.0f,   1e38f,  -1e38f,
                                        inf,      -inf,   std::numeric_limits<float>::quiet_NaN(),
                                        1e-45f,   -1e-45f, 1e-38f, 1e30f, -1e30f, 65536.0f, 1e-7f,
                                        std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()};
        const std::uint8_t kind = u8();
        if (kind < 96) return special[kind % (sizeof special / sizeof special[0])];
        if (kind < 192) return (int(u8()) - 128) / 32.0f;
        return raw_float();
    }
    bool done() const { return pos_ >= size_; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rk;
    Bytes in(data, size);
    RenderState s;
    const std::uint8_t flags = in.u8();
    s.raster.cull = static_cast<CullFace>(flags & 3);
    s.raster.front_face = flags & 4 ? FrontFace::cw : FrontFace::ccw;
    s.raster.depth_clamp = flags & 8;
    s.depth.test = flags & 16;
    s.depth.write = flags & 32;
    s.blend.enabled = flags & 64;
    s.provoking_first = flags & 128;
    s.depth.func = static_cast<CompareFunc>(in.range(0, 7));
    s.raster.polygon_offset = PolygonOffset{(in.u8() & 1) != 0, in.value(), in.value(), in.value()};
    s.blend.equation_rgb = static_cast<BlendEquation>(in.range(0, 4));
    s.blend.equation_alpha = static_cast<BlendEquation>(in.range(0, 4));
    s.blend.src_factor_rgb = static_cast<BlendFactor>(in.range(0, 18));
    s.blend.dst_factor_rgb = static_cast<BlendFactor>(in.range(0, 18));
    s.blend.src_factor_alpha = static_cast<BlendFactor>(in.range(0, 18));
    s.blend.dst_factor_alpha = static_cast<BlendFactor>(in.range(0, 18));
    s.blend.constant_color = glm::vec4(in.value(), in.value(), in.value(), in.value());
    const std::uint8_t mask = in.u8();
    s.blend.write_mask = glm::bvec4(mask & 1, mask & 2, mask & 4, mask & 8);
    Viewport& vp = s.raster.viewport;
    vp.x = in.range(-64, 64);
    vp.y = in.range(-64, 64);
    // Viewports up to 16384 wide (GL_MAX_VIEWPORT_DIMS) around a small framebuffer.
    vp.width = (mask & 16) ? 1 << in.range(0, 14) : in.range(0, 80);
    vp.height = (mask & 32) ? 1 << in.range(0, 14) : in.range(0, 80);
    vp.depth_near = in.value();
    vp.depth_far = in.value();
    s.clip_distance_count = in.range(0, max_clip_distances);
    const PixelRect box{in.range(-8, 56), in.range(-8, 48), in.range(-8, 56), in.range(-8, 48)};

    std::vector<test::GuardedVertex> vertices;
    const int triangles = in.range(1, 4);
    for (int t = 0; t < triangles && !in.done(); ++t)
        for (int k = 0; k < 3; ++k) {
            test::GuardedVertex v;
            v.position = glm::vec4(in.value(), in.value(), in.value(), in.value());
            v.color = glm::vec4(in.value(), in.value(), in.value(), in.value());
            for (int c = 0; c < s.clip_distance_count; ++c) v.clip_distance[c] = in.value();
            vertices.push_back(v);
        }
    vertices.resize(vertices.size() / 3 * 3);
    if (vertices.empty()) return 0;
    const test::GuardedResult r = test::guarded_draw(48, 40, 8, box, s, vertices);
    if (r.guard_violations != 0) std::abort();  // a fragment outside the scissor box
    return 0;
}
