// KHR_lights_punctual (pipeline/techniques/pbr/punctual_light.h): units, the range window, the
// spot cone, against values computed by hand.
#include "pipeline/techniques/pbr/punctual_light.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace rk::pbr;

TEST_CASE("directional light: l is minus the direction of travel, E = colour × lux, no falloff") {
    PunctualLight sun;
    sun.direction = glm::normalize(glm::vec3(0, -1, -1));
    sun.intensity = 3.0f;
    sun.color = {1.0f, 0.5f, 0.25f};
    for (glm::vec3 p : {glm::vec3(0), glm::vec3(1000, -5, 7)}) {
        const LightSample s = sample_punctual(sun, p);
        CHECK(s.l.y == doctest::Approx(std::sqrt(0.5f)));
        CHECK(s.l.z == doctest::Approx(std::sqrt(0.5f)));
        CHECK(s.illuminance == glm::vec3(3.0f, 1.5f, 0.75f));
    }
}

TEST_CASE("point light: candela / d², exactly the inverse square without range") {
    PunctualLight bulb;
    bulb.type = PunctualType::point;
    bulb.position = {0, 4, 0};
    bulb.intensity = 32.0f;  // cd
    const LightSample s = sample_punctual(bulb, {0, 0, 0});
    CHECK(s.l == glm::vec3(0, 1, 0));
    CHECK(s.illuminance.x == 2.0f);  // 32/16, exact in binary
    CHECK(sample_punctual(bulb, {0, 2, 0}).illuminance.x == 8.0f);
    // A fragment at the light's position gets nothing rather than infinity or NaN.
    CHECK(sample_punctual(bulb, bulb.position).illuminance == glm::vec3(0.0f));
}

TEST_CASE("range window: (1 − (d/r)⁴)/d², zero at and beyond the range") {
    // d = 1, r = 2: (1 − 1/16)/1 = 0.9375 exactly.
    CHECK(range_attenuation(1.0f, 2.0f) == 0.9375f);
    // d = 3, r = 4: (1 − 81/256)/9 = 175/2304 ≈ 0.0759549.
    CHECK(range_attenuation(3.0f, 4.0f) == doctest::Approx(175.0 / 2304.0).epsilon(1e-6));
    CHECK(range_attenuation(4.0f, 4.0f) == 0.0f);
    CHECK(range_attenuation(5.0f, 4.0f) == 0.0f);
    CHECK(range_attenuation(3.0f, 0.0f) == doctest::Approx(1.0 / 9.0).epsilon(1e-7));
    // The window only ever darkens the inverse square and is monotone in d.
    float last = range_attenuation(0.01f, 10.0f);
    for (float d = 0.02f; d < 10.0f; d += 0.01f) {
        const float a = range_attenuation(d, 10.0f);
        CHECK(a <= last);
        CHECK(a <= 1.0f / (d * d));
        last = a;
    }
}

TEST_CASE("spot cone: full inside inner, dark outside outer, squared linear ramp in cos θ between") {
    const float inner = 0.2f, outer = 0.6f;
    CHECK(spot_attenuation(1.0f, inner, outer) == 1.0f);
    CHECK(spot_attenuation(std::cos(0.1f), inner, outer) == 1.0f);
    CHECK(spot_attenuation(std::cos(0.7f), inner, outer) == 0.0f);
    // Halfway in cos θ: ramp ½, cone ¼.
    const float mid = 0.5f * (std::cos(inner) + std::cos(outer));
    CHECK(spot_attenuation(mid, inner, outer) == doctest::Approx(0.25f).epsilon(1e-5));
    // inner = outer: the 0.001 guard gives a hard edge instead of a division by zero.
    CHECK(spot_attenuation(std::cos(0.5f) + 0.002f, 0.5f, 0.5f) == 1.0f);
    CHECK(spot_attenuation(std::cos(0.5f) - 0.0001f, 0.5f, 0.5f) == 0.0f);

    PunctualLight spot;
    spot.type = PunctualType::spot;
    spot.position = {0, 0, 2};
    spot.direction = {0, 0, -1};
    spot.intensity = 8.0f;
    spot.inner_cone_angle = inner;
    spot.outer_cone_angle = outer;
    // On the axis at d = 2: 8/4 = 2 lux.
    CHECK(sample_punctual(spot, {0, 0, 0}).illuminance.x == doctest::Approx(2.0f));
    // 45° off the axis (outside outer = 0.6 rad ≈ 34°): dark.
    CHECK(sample_punctual(spot, {2, 0, 0}).illuminance.x == 0.0f);
    // At an angle θ in the ramp: 8/d² · ((cos θ − cos outer)/(cos inner − cos outer))².
    const float theta = 0.4f, x = 2.0f * std::tan(theta);
    const float d2 = 4.0f + x * x;
    const float ramp = (std::cos(theta) - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
    CHECK(sample_punctual(spot, {x, 0, 0}).illuminance.x == doctest::Approx(8.0f / d2 * ramp * ramp).epsilon(1e-5));
}
