// The lane type against scalar float: every operation of raster/pack.h on every pair of a set
// of edge values (NaN, ±inf, ±0, denormals, the largest and smallest normals, values around
// integers and halves), compared bit for bit with what C++ float gives; the lane vectors'
// dot/normalize against glm; and the pixel conversions against raster/color.h.
#include "raster/lane_vector.h"
#include "raster/pack_pixels.h"
#include "raster/shadow_sampler.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace rk;

namespace {

std::uint32_t bits_of(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

// Equal bit for bit, except that any NaN equals any NaN (NaN payloads are not part of the
// contract: x86 and the C++ fallback may propagate different payloads).
bool same(float a, float b) { return (std::isnan(a) && std::isnan(b)) || bits_of(a) == bits_of(b); }

const std::vector<float>& edge_values() {
    static const std::vector<float> v = [] {
        using lim = std::numeric_limits<float>;
        std::vector<float> e = {0.0f,      -0.0f,         1.0f,           -1.0f,           0.5f,         -0.5f,
                                1.5f,      -1.5f,         2.5f,           0.49999997f,     255.0f,       0.99999994f,
                                lim::infinity(), -lim::infinity(), lim::quiet_NaN(), -lim::quiet_NaN(),
                                lim::denorm_min(), -lim::denorm_min(), 1e-40f,     -3e-39f,         lim::min(),
                                -lim::min(), lim::max(),  -lim::max(),    lim::epsilon(), 1073741824.0f, -1073741824.0f,
                                3e9f,      -3e9f,         16777217.0f,    0.1f,            -7.75f};
        return e;
    }();
    return v;
}

// Runs `pack_op` on packs built from the edge values (lane k of pair (i, j) in sequence) and
// compares each lane with `float_op`.
template <class PackOp, class FloatOp>
void check_binary(const char* name, PackOp pack_op, FloatOp float_op) {
    const std::vector<float>& e = edge_values();
    std::vector<float> a, b;
    for (float x : e)
        for (float y : e) a.push_back(x), b.push_back(y);
    while (a.size() % pack_width) a.push_back(0.0f), b.push_back(0.0f);
    for (std::size_t i = 0; i < a.size(); i += pack_width) {
        const auto r = pack_op(Pack::load(&a[i]), Pack::load(&b[i]));
        for (int k = 0; k < pack_width; ++k) {
            const auto want = float_op(a[i + k], b[i + k]);
            if constexpr (std::is_same_v<decltype(r), const PackMask>) {
                INFO(name << "(" << a[i + k] << ", " << b[i + k] << ")");
                CHECK(((r.bits() >> k) & 1u) == static_cast<unsigned>(want));
            } else {
                INFO(name << "(" << a[i + k] << ", " << b[i + k] << "): pack " << r[k] << ", float " << want);
                CHECK(same(r[k], want));
            }
        }
    }
}

}  // namespace

TEST_CASE("Pack arithmetic equals float on edge values") {
    check_binary("+", [](Pack x, Pack y) { return x + y; }, [](float x, float y) { return x + y; });
    check_binary("-", [](Pack x, Pack y) { return x - y; }, [](float x, float y) { return x - y; });
    check_binary("*", [](Pack x, Pack y) { return x * y; }, [](float x, float y) { return x * y; });
    check_binary("/", [](Pack x, Pack y) { return x / y; }, [](float x, float y) { return x / y; });
    check_binary("neg", [](Pack x, Pack) { return -x; }, [](float x, float) { return -x; });
    check_binary("sqrt", [](Pack x, Pack) { return sqrt(x); }, [](float x, float) { return std::sqrt(x); });
    check_binary("floor", [](Pack x, Pack) { return floor(x); }, [](float x, float) { return std::floor(x); });
}

TEST_CASE("Pack max, min and select follow std::max, std::min and ?: (NaN and -0 included)") {
    check_binary("max", [](Pack x, Pack y) { return max(x, y); }, [](float x, float y) { return std::max(x, y); });
    check_binary("min", [](Pack x, Pack y) { return min(x, y); }, [](float x, float y) { return std::min(x, y); });
    check_binary("select", [](Pack x, Pack y) { return select(x < y, x, y); },
                 [](float x, float y) { return x < y ? x : y; });
    check_binary("clamp01", [](Pack x, Pack) { return min(max(x, Pack(0.0f)), Pack(1.0f)); },
                 [](float x, float) { return glm::clamp(x, 0.0f, 1.0f); });
}

TEST_CASE("Pack comparisons equal float comparisons (unordered with NaN)") {
    check_binary("<", [](Pack x, Pack y) { return x < y; }, [](float x, float y) { return x < y; });
    check_binary("<=", [](Pack x, Pack y) { return x <= y; }, [](float x, float y) { return x <= y; });
    check_binary(">", [](Pack x, Pack y) { return x > y; }, [](float x, float y) { return x > y; });
    check_binary(">=", [](Pack x, Pack y) { return x >= y; }, [](float x, float y) { return x >= y; });
    check_binary("==", [](Pack x, Pack y) { return x == y; }, [](float x, float y) { return x == y; });
    check_binary("!=", [](Pack x, Pack y) { return x != y; }, [](float x, float y) { return x != y; });
    check_binary("and-not", [](Pack x, Pack y) { return (x < y) & !(x == Pack(0.0f)); },
                 [](float x, float y) { return x < y && !(x == 0.0f); });
}

TEST_CASE("PackMask bits round-trip") {
    for (unsigned b = 0; b < 256; ++b) {
        CHECK(PackMask::from_bits(b).bits() == b);
        CHECK(count(PackMask::from_bits(b)) == std::popcount(b));
    }
}

TEST_CASE("texel_floor per lane equals the scalar one, also beyond int range and for NaN") {
    check_binary("texel_floor", [](Pack x, Pack) { return to_float(detail::texel_floor(x)); },
                 [](float x, float) { return static_cast<float>(texel_floor(x)); });
}

TEST_CASE("lane vectors: dot, normalize, max, mix equal glm per lane") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    for (int n = 0; n < 2000; ++n) {
        float a[3][8], b[3][8], s[8];
        for (int k = 0; k < 8; ++k) {
            for (int c = 0; c < 3; ++c) a[c][k] = u(rng), b[c][k] = u(rng);
            s[k] = u(rng);
        }
        if (n == 0) a[0][1] = a[1][1] = a[2][1] = 0.0f;  // normalize of 0: NaN in both
        const PackVec3<Pack> pa(Pack::load(a[0]), Pack::load(a[1]), Pack::load(a[2]));
        const PackVec3<Pack> pb(Pack::load(b[0]), Pack::load(b[1]), Pack::load(b[2]));
        const Pack d = dot(pa, pb);
        const PackVec3<Pack> nrm = normalize(pa), mx = max(pa, pb), mi = mix(pa, pb, Pack::load(s));
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 ga(a[0][k], a[1][k], a[2][k]), gb(b[0][k], b[1][k], b[2][k]);
            CHECK(same(d[k], glm::dot(ga, gb)));
            const glm::vec3 gn = glm::normalize(ga), gm = glm::max(ga, gb), gx = glm::mix(ga, gb, s[k]);
            for (int c = 0; c < 3; ++c) {
                CHECK(same((&nrm.x)[c][k], gn[c]));
                CHECK(same((&mx.x)[c][k], gm[c]));
                CHECK(same((&mi.x)[c][k], gx[c]));
            }
        }
    }
}

TEST_CASE("pixel packs: the RGBA32F pixel layout holds whole pixels, RGBA8 conversions equal raster/color.h") {
    glm::vec4 row0[4], row1[4];
    for (int i = 0; i < 4; ++i)
        row0[i] = glm::vec4(i, 10 + i, 20 + i, 30 + i), row1[i] = glm::vec4(100 + i, 110 + i, 120 + i, 130 + i);
    const auto pixel = [&](int k) { return k < 4 ? row0[k] : row1[k - 4]; };
    // Pack k, lanes 4j..4j+3, is block lane 2k + j's r g b a.
    const auto check_layout = [&](const PixelPacks& px) {
        for (int k = 0; k < 8; ++k)
            for (int c = 0; c < 4; ++c) CHECK(px.p[k / 2][4 * (k % 2) + c] == pixel(k)[c]);
    };
    const PixelPacks loaded = load_pixels(row0, row1);
    check_layout(loaded);
    float channel[4][8];
    for (int k = 0; k < 8; ++k)
        for (int c = 0; c < 4; ++c) channel[c][k] = pixel(k)[c];
    check_layout(to_pixel_layout(
        PackRgba(Pack::load(channel[0]), Pack::load(channel[1]), Pack::load(channel[2]), Pack::load(channel[3]))));
    for (int k = 0; k < 4; ++k) {
        const Pack a = alpha_broadcast(loaded.p[k]);
        for (int i = 0; i < 8; ++i) CHECK(a[i] == pixel(2 * k + i / 4).w);
    }
    glm::vec4 out0[4], out1[4];
    store_pixels(out0, out1, loaded);
    CHECK(std::memcmp(out0, row0, sizeof row0) == 0);
    CHECK(std::memcmp(out1, row1, sizeof row1) == 0);
    // select_pixels takes whole pixels by their lane bit.
    PixelPacks zero;
    for (Pack& q : zero.p) q = Pack(0.0f);
    for (unsigned bits : {0x00u, 0xffu, 0x01u, 0x80u, 0x5au, 0xa5u, 0x3cu}) {
        const PixelPacks sel = select_pixels(bits, loaded, zero);
        for (int k = 0; k < 8; ++k)
            for (int c = 0; c < 4; ++c)
                CHECK(sel.p[k / 2][4 * (k % 2) + c] == ((bits >> k) & 1u ? pixel(k)[c] : 0.0f));
    }

    // Every byte decodes as unorm8_to_float; edge floats encode as float_to_unorm8.
    for (int base = 0; base < 256; base += 8) {
        Rgba8 r0[4], r1[4];
        for (int k = 0; k < 8; ++k) {
            const auto c = static_cast<std::uint8_t>(base + k);
            (k < 4 ? r0[k] : r1[k - 4]) = Rgba8{c, static_cast<std::uint8_t>(255 - c), c, c};
        }
        const PackRgba d = load_rgba8_rows(r0, r1);
        for (int k = 0; k < 8; ++k) {
            const Rgba8 px = k < 4 ? r0[k] : r1[k - 4];
            CHECK(same(d.x[k], unorm8_to_float(px.r)));
            CHECK(same(d.y[k], unorm8_to_float(px.g)));
            CHECK(same(d.z[k], unorm8_to_float(px.b)));
            CHECK(same(d.w[k], unorm8_to_float(px.a)));
        }
    }
    const std::vector<float>& e = edge_values();
    std::vector<float> f(e);
    for (int i = 0; i <= 2550; ++i) f.push_back(static_cast<float>(i) / 2550.0f);  // every half step
    while (f.size() % 8) f.push_back(0.0f);
    for (std::size_t i = 0; i < f.size(); i += 8) {
        const Pack v = Pack::load(&f[i]);
        Rgba8 r0[4], r1[4];
        store_rgba8_rows(r0, r1, PackRgba(v, v, v, v));
        for (int k = 0; k < 8; ++k) {
            INFO("float_to_unorm8(" << f[i + k] << ")");
            CHECK((k < 4 ? r0[k] : r1[k - 4]).r == float_to_unorm8(f[i + k]));
        }
    }
}

TEST_CASE("the compiled shadow sampler equals texture_shadow per lane") {
    Image2D<float> map(13, 7);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f), st(-0.3f, 1.3f);
    for (float& t : map.texels) t = u(rng);
    const auto check = [&](const auto& fixed) {
        for (int n = 0; n < 500; ++n) {
            float s[8], t[8], r[8];
            for (int k = 0; k < 8; ++k) s[k] = st(rng), t[k] = st(rng), r[k] = u(rng);
            if (n == 0) s[3] = std::numeric_limits<float>::quiet_NaN(), t[5] = 1e30f;
            const Pack got = texture_shadow(map, fixed, Pack::load(s), Pack::load(t), Pack::load(r));
            for (int k = 0; k < 8; ++k) {
                const float want = texture_shadow(map, fixed.runtime(), glm::vec3(s[k], t[k], r[k]));
                INFO("(" << s[k] << ", " << t[k] << ", " << r[k] << "): pack " << got[k] << ", scalar " << want);
                CHECK(same(got[k], want));
                CHECK(same(texture_shadow(map, fixed, s[k], t[k], r[k]), want));
            }
        }
    };
    check(FixedShadowSampler<Filter::linear, Wrap::clamp_to_edge, Wrap::clamp_to_edge, CompareFunc::lequal>{});
    check(FixedShadowSampler<Filter::nearest, Wrap::clamp_to_edge, Wrap::clamp_to_edge, CompareFunc::lequal>{});
    check(FixedShadowSampler<Filter::linear, Wrap::clamp_to_border, Wrap::clamp_to_border, CompareFunc::less>{0.5f});
    check(FixedShadowSampler<Filter::nearest, Wrap::clamp_to_border, Wrap::repeat, CompareFunc::greater>{});
    check(FixedShadowSampler<Filter::linear, Wrap::mirrored_repeat, Wrap::repeat, CompareFunc::gequal>{});
    // Clamp to edge in s takes both columns from one pair load per row; a map one texel wide
    // (no pair inside a row) takes the texel loads.
    check(FixedShadowSampler<Filter::linear, Wrap::clamp_to_edge, Wrap::repeat, CompareFunc::less>{});
    map = Image2D<float>(1, 7);
    for (float& t : map.texels) t = u(rng);
    check(FixedShadowSampler<Filter::linear, Wrap::clamp_to_edge, Wrap::clamp_to_edge, CompareFunc::lequal>{});
    map = Image2D<float>(2, 3);
    for (float& t : map.texels) t = u(rng);
    check(FixedShadowSampler<Filter::linear, Wrap::clamp_to_edge, Wrap::clamp_to_edge, CompareFunc::lequal>{});
}
