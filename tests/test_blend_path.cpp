// The specialised blend paths must be bit-identical to the general blend unit.
#include "pipeline/blend_path.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <cstring>
#include <random>

using namespace rk;
using rk::test::random_vec;

namespace {

template <BlendPath P>
void check_path(const BlendState& state) {
    REQUIRE(classify_blend(state) == P);
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-0.5f, 2.0f);
    for (int i = 0; i < 20000; ++i) {
        const glm::vec4 s0 = random_vec<4>(u, rng), s1 = random_vec<4>(u, rng), d = random_vec<4>(u, rng);
        const glm::vec4 general = blend_float_path<BlendPath::general>(state, s0, s1, d);
        const glm::vec4 fast = blend_float_path<P>(state, s0, s1, d);
        REQUIRE(std::memcmp(&general, &fast, sizeof(glm::vec4)) == 0);
    }
}

// 8-bit targets: every destination byte value, sources beyond [0, 1] too, RGBA8 and sRGB8.
template <BlendPath P>
void check_unorm8_path(const BlendState& state) {
    REQUIRE(classify_blend(state) == P);
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> u(-0.25f, 1.25f);
    std::uniform_int_distribution<int> byte(0, 255);
    int differ = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec4 s0 = random_vec<4>(u, rng), s1 = random_vec<4>(u, rng);
        const std::uint8_t c = static_cast<std::uint8_t>(i % 256);  // every byte in every channel
        const Rgba8 d{c, static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(255 - c),
                      static_cast<std::uint8_t>(byte(rng))};
        for (const bool srgb : {false, true}) {
            const Rgba8 general = blend_unorm8_path<BlendPath::general>(state, s0, s1, d, srgb);
            const Rgba8 fast = blend_unorm8_path<P>(state, s0, s1, d, srgb);
            differ += !(general == fast);
        }
    }
    CHECK(differ == 0);
}

}  // namespace

TEST_CASE("each fast 8-bit blend path equals blend_unorm8 bit for bit") {
    check_unorm8_path<BlendPath::replace>(BlendState{});
    check_unorm8_path<BlendPath::additive>(blend_additive());
    check_unorm8_path<BlendPath::premultiplied_over>(blend_premultiplied_alpha());
    check_unorm8_path<BlendPath::alpha_over>(blend_alpha());
}

TEST_CASE("each fast blend path equals blend_float bit for bit") {
    check_path<BlendPath::replace>(BlendState{});
    check_path<BlendPath::additive>(blend_additive());
    check_path<BlendPath::premultiplied_over>(blend_premultiplied_alpha());
    check_path<BlendPath::alpha_over>(blend_alpha());
}

TEST_CASE("anything else takes the general path") {
    BlendState masked = blend_additive();
    masked.write_mask.a = false;
    CHECK(classify_blend(masked) == BlendPath::general);
    BlendState separate = blend_alpha();
    separate.dst_factor_alpha = BlendFactor::one;
    CHECK(classify_blend(separate) == BlendPath::general);
    CHECK(classify_blend(blend_dual_source_water()) == BlendPath::general);
    CHECK(classify_blend(blend_weighted_additive()) == BlendPath::general);
    BlendState sub = blend_additive();
    sub.equation_rgb = sub.equation_alpha = BlendEquation::subtract;
    CHECK(classify_blend(sub) == BlendPath::general);
}
