// Exposure and tone mapping (pipeline/techniques/pbr/tone_mapping.h): PBR Neutral's identity
// region and constants, monotonicity and range of every curve, grey staying grey, AgX's mid grey.
#include "pipeline/techniques/pbr/tone_mapping.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace rk::pbr;

TEST_CASE("exposure: ×2^EV") {
    CHECK(exposure_scale(0.0f) == 1.0f);
    CHECK(exposure_scale(3.0f) == 8.0f);
    CHECK(exposure_scale(-2.0f) == 0.25f);
    CHECK(tone_map(ToneMap::none, glm::vec3(0.5f, 1.0f, 3.0f), 1.0f) == glm::vec3(1.0f, 2.0f, 6.0f));
}

TEST_CASE("PBR Neutral: below the knee the output is the input minus the Fresnel offset") {
    // min ≥ 0.08: offset 0.04 exactly.
    const glm::vec3 a = tone_map_khronos_neutral({0.5f, 0.3f, 0.1f});
    CHECK(a.r == doctest::Approx(0.46f));
    CHECK(a.g == doctest::Approx(0.26f));
    CHECK(a.b == doctest::Approx(0.06f));
    // min = 0.04 < 0.08: offset 0.04 − 0.04²·6.25 = 0.03.
    const glm::vec3 b = tone_map_khronos_neutral({0.7f, 0.04f, 0.2f});
    CHECK(b.g == doctest::Approx(0.01f));
    CHECK(b.r == doctest::Approx(0.67f));
    // Black stays black, and the offset is C¹ at x = 0.08: (x − 6.25x²)' = 1 − 12.5x = 0 there.
    CHECK(tone_map_khronos_neutral(glm::vec3(0.0f)) == glm::vec3(0.0f));
    // Grey 0.8 → peak 0.76 = K_s: still the straight line.
    CHECK(tone_map_khronos_neutral(glm::vec3(0.8f)).r == doctest::Approx(0.76f));
    // Above the knee, hand-computed for grey 1.04: p = 1, p_n = 1 − 0.0576/0.48 = 0.88 (grey stays grey, g irrelevant).
    const glm::vec3 c = tone_map_khronos_neutral(glm::vec3(1.04f));
    CHECK(c.r == doctest::Approx(0.88f).epsilon(1e-6));
    CHECK(c.r == c.b);
    // Colour above the knee moves towards grey: (2, 0.5, 0.5) → p = 1.96, ratio of channels shrinks.
    const glm::vec3 d = tone_map_khronos_neutral({2.0f, 0.5f, 0.5f});
    CHECK(d.r / d.g < 1.96f / 0.46f);
    CHECK(d.r < 1.0f);
}

TEST_CASE("every curve: monotone on grey and on scaled colours, in [0, 1], black to black") {
    const glm::vec3 hues[] = {glm::vec3(1.0f), {1.0f, 0.2f, 0.05f}, {0.1f, 0.6f, 1.0f}, {0.3f, 1.0f, 0.3f}};
    for (ToneMap op : {ToneMap::khronos_neutral, ToneMap::aces, ToneMap::agx}) {
        CAPTURE(int(op));
        const glm::vec3 black = tone_map(op, glm::vec3(0.0f), 0.0f);
        CHECK(black.r < 1e-3f);  // AgX's fit gives 0 after clamping; ACES's fit −3.8e-4 clamped to 0
        for (const glm::vec3& hue : hues) {
            float last_lum = -1.0f;
            for (float ev = -12.0f; ev <= 14.0f; ev += 0.125f) {
                const glm::vec3 out = tone_map(op, hue, ev);
                for (int i = 0; i < 3; ++i) {
                    CHECK(out[i] >= 0.0f);
                    CHECK(out[i] <= 1.0f);
                }
                const float lum = glm::dot(out, glm::vec3(0.2126f, 0.7152f, 0.0722f));
                // AgX near white: a clamped channel is pulled down by the outset's cross terms, the luminance
                // falls by up to 7.3e-5 per ⅛ stop (observed); margin 1e-4.
                CHECK(lum >= last_lum - (op == ToneMap::agx ? 1e-4f : 0.0f));
                last_lum = lum;
            }
            // Very bright light reaches near white.
            CHECK(last_lum > 0.9f);
        }
    }
}

TEST_CASE("grey stays grey; AgX puts 0.18 at its sigmoid's middle") {
    for (ToneMap op : {ToneMap::khronos_neutral, ToneMap::aces, ToneMap::agx})
        for (float g : {0.01f, 0.18f, 1.0f, 20.0f}) {
            CAPTURE(int(op));
            CAPTURE(g);
            const glm::vec3 out = tone_map(op, glm::vec3(g), 0.0f);
            // Neutral: exact; ACES's matrix rows sum to 1 within 1e-5; AgX's only within 1.7e-4, so
            // observed 4.8e-4 relative after the 2.2 power; margin ×2.
            const double eps = op == ToneMap::agx ? 1e-3 : 1e-5;
            CHECK(out.r == doctest::Approx(out.g).epsilon(eps));
            CHECK(out.b == doctest::Approx(out.g).epsilon(eps));
        }
    // log2(0.18) + 12.47393 = 10 → x = 10/16.5; the polynomial there is 0.49674 by hand, 0.4967^2.2 linear.
    CHECK(agx_curve(10.0f / 16.5f) == doctest::Approx(0.49674f).epsilon(1e-4));
    CHECK(tone_map_agx(glm::vec3(0.18f)).g == doctest::Approx(std::pow(0.49674f, 2.2f)).epsilon(1e-3));
    // ACES's fit maps 0.18 darker than PBR Neutral (its filmic toe); Neutral keeps 0.14 = 0.18 − 0.04.
    CHECK(tone_map_khronos_neutral(glm::vec3(0.18f)).g == doctest::Approx(0.14f));
    CHECK(tone_map_aces_hill(glm::vec3(0.18f)).g < 0.14f);
}
