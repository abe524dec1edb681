// Vectors of lanes: Vec2<L>, Vec3<L>, Vec4<L> for the lane-generic shaders and samplers.
//
// For L = float they *are* glm::vec2/vec3/vec4 (scalar helper code written once over L). For the
// lane types (Quad, the reference, and Pack) they are small structs with
// the same operations in the same order as glm 0.9.9 evaluates them (its scalar code path, no
// intrinsics), so lane code and glm code agree bit for bit:
//   dot(a, b)      = (a.x·b.x + a.y·b.y) + a.z·b.z           (glm: tmp = a·b; tmp.x + tmp.y + tmp.z)
//   length(a)      = sqrt(dot(a, a))
//   normalize(a)   = a · (1 / sqrt(dot(a, a)))               (glm: v · inversesqrt(dot(v, v)))
//   max/min(a, b)  per component with std::max/std::min semantics (glm::max is x < y ? y : x)
//   clamp(x, lo, hi) = min(max(x, lo), hi)                    (glm::clamp)
//   mix(x, y, a)   = x · (1 − a) + y · a                      (glm::mix for float a; Vec3, Vec4)
#pragma once

#include "raster/pack.h"

#include <glm/glm.hpp>

#include <type_traits>

namespace rk {

template <class L>
struct PackVec2 {
    L x, y;
    PackVec2() = default;
    PackVec2(L a, L b) : x(a), y(b) {}
    explicit PackVec2(L a) : x(a), y(a) {}
    PackVec2(const glm::vec2& v) : x(v.x), y(v.y) {}

    friend PackVec2 operator+(const PackVec2& a, const PackVec2& b) { return {a.x + b.x, a.y + b.y}; }
    friend PackVec2 operator-(const PackVec2& a, const PackVec2& b) { return {a.x - b.x, a.y - b.y}; }
    friend PackVec2 operator*(const PackVec2& a, const PackVec2& b) { return {a.x * b.x, a.y * b.y}; }
    friend PackVec2 operator/(const PackVec2& a, const PackVec2& b) { return {a.x / b.x, a.y / b.y}; }
    friend PackVec2 operator*(const PackVec2& a, L s) { return {a.x * s, a.y * s}; }
    friend PackVec2 operator*(L s, const PackVec2& a) { return {s * a.x, s * a.y}; }
    friend PackVec2 operator/(const PackVec2& a, L s) { return {a.x / s, a.y / s}; }
};

template <class L>
struct PackVec3 {
    L x, y, z;
    PackVec3() = default;
    PackVec3(L a, L b, L c) : x(a), y(b), z(c) {}
    explicit PackVec3(L a) : x(a), y(a), z(a) {}
    PackVec3(const glm::vec3& v) : x(v.x), y(v.y), z(v.z) {}

    friend PackVec3 operator+(const PackVec3& a, const PackVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend PackVec3 operator-(const PackVec3& a, const PackVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend PackVec3 operator*(const PackVec3& a, const PackVec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
    friend PackVec3 operator/(const PackVec3& a, const PackVec3& b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
    friend PackVec3 operator*(const PackVec3& a, L s) { return {a.x * s, a.y * s, a.z * s}; }
    friend PackVec3 operator*(L s, const PackVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
    friend PackVec3 operator/(const PackVec3& a, L s) { return {a.x / s, a.y / s, a.z / s}; }
    friend PackVec3 operator+(const PackVec3& a, L s) { return {a.x + s, a.y + s, a.z + s}; }
    friend PackVec3 operator-(const PackVec3& a, L s) { return {a.x - s, a.y - s, a.z - s}; }
    friend PackVec3 operator-(const PackVec3& a) { return {-a.x, -a.y, -a.z}; }
};

template <class L>
struct PackVec4 {
    L x, y, z, w;
    PackVec4() = default;
    PackVec4(L a, L b, L c, L d) : x(a), y(b), z(c), w(d) {}
    explicit PackVec4(L a) : x(a), y(a), z(a), w(a) {}
    PackVec4(const PackVec3<L>& v, L d) : x(v.x), y(v.y), z(v.z), w(d) {}
    PackVec4(const glm::vec4& v) : x(v.x), y(v.y), z(v.z), w(v.w) {}

    friend PackVec4 operator+(const PackVec4& a, const PackVec4& b) {
        return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
    }
    friend PackVec4 operator-(const PackVec4& a, const PackVec4& b) {
        return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
    }
    friend PackVec4 operator*(const PackVec4& a, const PackVec4& b) {
        return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w};
    }
    friend PackVec4 operator*(const PackVec4& a, L s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
    friend PackVec4 operator/(const PackVec4& a, L s) { return {a.x / s, a.y / s, a.z / s, a.w / s}; }
    friend PackVec4 operator*(L s, const PackVec4& a) { return {s * a.x, s * a.y, s * a.z, s * a.w}; }
};

// glm's mat4 · vec4 (0.9.9, type_mat4x4.inl) per component: (m[0]·v.x + m[1]·v.y) + (m[2]·v.z + m[3]·v.w).
template <class L>
PackVec4<L> operator*(const glm::mat4& m, const PackVec4<L>& v) {
    const auto row = [&](int r) {
        return (L(m[0][r]) * v.x + L(m[1][r]) * v.y) + (L(m[2][r]) * v.z + L(m[3][r]) * v.w);
    };
    return {row(0), row(1), row(2), row(3)};
}
// The xyz of a vec4 (glm::vec3(v)).
template <class L>
PackVec3<L> xyz(const PackVec4<L>& v) {
    return {v.x, v.y, v.z};
}
inline glm::vec3 xyz(const glm::vec4& v) { return glm::vec3(v); }

template <class L>
struct LaneVectors {
    using V2 = PackVec2<L>;
    using V3 = PackVec3<L>;
    using V4 = PackVec4<L>;
};
template <>
struct LaneVectors<float> {
    using V2 = glm::vec2;
    using V3 = glm::vec3;
    using V4 = glm::vec4;
};
template <class L>
using Vec2 = typename LaneVectors<L>::V2;
template <class L>
using Vec3 = typename LaneVectors<L>::V3;
template <class L>
using Vec4 = typename LaneVectors<L>::V4;

// Found by argument-dependent lookup for PackVec*; for glm vectors the glm functions are found.
template <class L>
L dot(const PackVec3<L>& a, const PackVec3<L>& b) {
    const PackVec3<L> t = a * b;
    return t.x + t.y + t.z;
}
// glm: tmp = a·b; (tmp.x + tmp.y) + (tmp.z + tmp.w).
template <class L>
L dot(const PackVec4<L>& a, const PackVec4<L>& b) {
    const PackVec4<L> t = a * b;
    return (t.x + t.y) + (t.z + t.w);
}
template <class L>
L length(const PackVec3<L>& a) {
    return sqrt(dot(a, a));
}
template <class L>
PackVec3<L> normalize(const PackVec3<L>& a) {
    return a * (L(1.0f) / sqrt(dot(a, a)));
}
// glm::cross: (x.y·y.z − y.y·x.z, x.z·y.x − y.z·x.x, x.x·y.y − y.x·x.y).
template <class L>
PackVec3<L> cross(const PackVec3<L>& x, const PackVec3<L>& y) {
    return {x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y};
}
template <class L>
PackVec3<L> max(const PackVec3<L>& a, const PackVec3<L>& b) {
    return {max(a.x, b.x), max(a.y, b.y), max(a.z, b.z)};
}
template <class L>
PackVec3<L> min(const PackVec3<L>& a, const PackVec3<L>& b) {
    return {min(a.x, b.x), min(a.y, b.y), min(a.z, b.z)};
}
template <class L>
PackVec3<L> clamp(const PackVec3<L>& x, const PackVec3<L>& lo, const PackVec3<L>& hi) {
    return min(max(x, lo), hi);
}
template <class L>
PackVec3<L> mix(const PackVec3<L>& x, const PackVec3<L>& y, L a) {
    return x * (L(1.0f) - a) + y * a;
}
template <class L>
PackVec4<L> mix(const PackVec4<L>& x, const PackVec4<L>& y, L a) {
    return x * (L(1.0f) - a) + y * a;
}
template <class L>
PackVec3<L> select(Mask<L> m, const PackVec3<L>& a, const PackVec3<L>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
template <class L>
PackVec4<L> select(Mask<L> m, const PackVec4<L>& a, const PackVec4<L>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z), select(m, a.w, b.w)};
}
inline glm::vec3 select(bool m, const glm::vec3& a, const glm::vec3& b) { return m ? a : b; }
inline glm::vec4 select(bool m, const glm::vec4& a, const glm::vec4& b) { return m ? a : b; }

// Lane i of a value, as float (for the per-lane fallbacks of the fragment stage).
inline glm::vec4 lane(const glm::vec4& v, int) { return v; }
template <class L>
glm::vec4 lane(const PackVec4<L>& v, int i) {
    return {lane(v.x, i), lane(v.y, i), lane(v.z, i), lane(v.w, i)};
}

inline glm::vec3 lane(const glm::vec3& v, int) { return v; }
template <class L>
glm::vec3 lane(const PackVec3<L>& v, int i) {
    return {lane(v.x, i), lane(v.y, i), lane(v.z, i)};
}

// A Vec3<L> from one glm::vec3 per lane: lane i is f(i).
template <class L, class F>
Vec3<L> make_vec3_lanes(F f) {
    glm::vec3 v[lane_width<L>];
    for (int i = 0; i < lane_width<L>; ++i) v[i] = f(i);
    return Vec3<L>(make_lanes<L>([&](int i) { return v[i].x; }), make_lanes<L>([&](int i) { return v[i].y; }),
                   make_lanes<L>([&](int i) { return v[i].z; }));
}

// A Vec4<L> from one glm::vec4 per lane: lane i is f(i).
template <class L, class F>
Vec4<L> make_vec4_lanes(F f) {
    glm::vec4 v[lane_width<L>];
    for (int i = 0; i < lane_width<L>; ++i) v[i] = f(i);
    return Vec4<L>(make_lanes<L>([&](int i) { return v[i].x; }), make_lanes<L>([&](int i) { return v[i].y; }),
                   make_lanes<L>([&](int i) { return v[i].z; }), make_lanes<L>([&](int i) { return v[i].w; }));
}

}  // namespace rk
