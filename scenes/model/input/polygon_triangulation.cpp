// Polygon faces into triangles (see polygon_triangulation.h): a fan for convex faces, the GLU
// tessellator (loaded on first use) for the rest.
#include "scenes/model/input/polygon_triangulation.h"

#include <GL/glu.h>
#include <dlfcn.h>

#include <cmath>
#include <cstdint>
#include <mutex>

namespace rk::detail {

glm::dvec3 newell_normal(std::span<const glm::vec3> corners) {
    glm::dvec3 n(0.0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a(corners[i]), b(corners[(i + 1) % corners.size()]);
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return 0.5 * n;
}

namespace {

// The polygon in its plane: (u, v) on an orthonormal basis perpendicular to N, oriented so that
// counter-clockwise about N is counter-clockwise in (u, v).
std::vector<glm::dvec2> project(std::span<const glm::vec3> corners, const glm::dvec3& normal) {
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 v = glm::cross(n, u);
    std::vector<glm::dvec2> flat;
    flat.reserve(corners.size());
    for (const glm::vec3& p : corners) flat.emplace_back(glm::dot(glm::dvec3(p), u), glm::dot(glm::dvec3(p), v));
    return flat;
}

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Convex and simple: every turn left, and the turns add up to one revolution (a star polygon's
// turns are all left too, but add up to more).
bool is_convex(const std::vector<glm::dvec2>& p) {
    const std::size_t n = p.size();
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
        if (!(cross(a, b, c) > 0.0)) return false;
        const glm::dvec2 e0 = b - a, e1 = c - b;
        turning += std::atan2(e0.x * e1.y - e0.y * e1.x, glm::dot(e0, e1));
    }
    return std::abs(turning - 2.0 * M_PI) < 1e-6;
}

// The GLU tessellator's entry points, from libGLU.so.1 loaded on first use.
struct Glu {
    GLUtesselator* (*new_tess)();
    void (*delete_tess)(GLUtesselator*);
    void (*property)(GLUtesselator*, GLenum, GLdouble);
    void (*normal)(GLUtesselator*, GLdouble, GLdouble, GLdouble);
    void (*callback)(GLUtesselator*, GLenum, _GLUfuncptr);
    void (*begin_polygon)(GLUtesselator*, GLvoid*);
    void (*begin_contour)(GLUtesselator*);
    void (*vertex)(GLUtesselator*, GLdouble*, GLvoid*);
    void (*end_contour)(GLUtesselator*);
    void (*end_polygon)(GLUtesselator*);
    std::string failure;  // empty = loaded
};

const Glu& glu() {
    static Glu g;
    static std::once_flag once;
    std::call_once(once, [] {
        void* handle = ::dlopen("libGLU.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            g.failure = std::string("cannot load libGLU.so.1 (Debian package libglu1-mesa): ") + (why ? why : "");
            return;
        }
        const auto symbol = [&](auto& f, const char* name) {
            f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(::dlsym(handle, name));
            if (!f && g.failure.empty()) g.failure = std::string("libGLU.so.1 has no ") + name;
        };
        symbol(g.new_tess, "gluNewTess");
        symbol(g.delete_tess, "gluDeleteTess");
        symbol(g.property, "gluTessProperty");
        symbol(g.normal, "gluTessNormal");
        symbol(g.callback, "gluTessCallback");
        symbol(g.begin_polygon, "gluTessBeginPolygon");
        symbol(g.begin_contour, "gluTessBeginContour");
        symbol(g.vertex, "gluTessVertex");
        symbol(g.end_contour, "gluTessEndContour");
        symbol(g.end_polygon, "gluTessEndPolygon");
    });
    return g;
}

// What the callbacks fill: corner indices, and the first error.
struct Tessellation {
    std::vector<std::uint32_t> corners;
    GLenum error = 0;
};

void GLAPIENTRY on_begin(GLenum, void*) {}
void GLAPIENTRY on_edge_flag(GLboolean, void*) {}  // its presence makes GLU emit GL_TRIANGLES only
void GLAPIENTRY on_vertex(void* vertex, void* polygon) {
    // Corner i travels as the pointer value i + 1 (so that none is null).
    static_cast<Tessellation*>(polygon)->corners.push_back(std::uint32_t(reinterpret_cast<std::uintptr_t>(vertex) - 1));
}
// A vertex GLU needs where contours meet: coincident corners (a keyhole's bridge ends) or a
// crossing. It becomes the corner that weighs most (the coincident one, or the nearest).
void GLAPIENTRY on_combine(GLdouble[3], void* data[4], GLfloat weight[4], void** out, void*) {
    int best = 0;
    for (int i = 1; i < 4; ++i)
        if (data[i] && weight[i] > weight[best]) best = i;  // unused entries are null
    *out = data[best];
}
void GLAPIENTRY on_error(GLenum error, void* polygon) {
    Tessellation& t = *static_cast<Tessellation*>(polygon);
    if (!t.error) t.error = error;
}

}  // namespace

bool triangulate_polygon(std::span<const glm::vec3> corners, std::vector<std::uint32_t>& triangles,
                         std::string& error) {
    triangles.clear();
    const glm::dvec3 normal = newell_normal(corners);
    if (corners.size() < 3 || !(glm::dot(normal, normal) > 0.0)) return true;  // no area
    if (corners.size() == 3) {
        triangles = {0, 1, 2};
        return true;
    }
    const std::vector<glm::dvec2> flat = project(corners, normal);
    if (is_convex(flat)) {
        for (std::uint32_t i = 1; i + 1 < corners.size(); ++i) triangles.insert(triangles.end(), {0, i, i + 1});
        return true;
    }
    const Glu& g = glu();
    if (!g.failure.empty()) {
        error = g.failure;
        return false;
    }
    Tessellation t;
    std::vector<GLdouble> coordinates(3 * flat.size());
    GLUtesselator* tess = g.new_tess();
    if (!tess) {
        error = "gluNewTess failed";
        return false;
    }
    g.property(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    g.normal(tess, 0.0, 0.0, 1.0);
    g.callback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(&on_begin));
    g.callback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(&on_edge_flag));
    g.callback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(&on_vertex));
    g.callback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(&on_combine));
    g.callback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(&on_error));
    g.begin_polygon(tess, &t);
    g.begin_contour(tess);
    for (std::size_t i = 0; i < flat.size(); ++i) {
        coordinates[3 * i] = flat[i].x;
        coordinates[3 * i + 1] = flat[i].y;
        coordinates[3 * i + 2] = 0.0;
        g.vertex(tess, &coordinates[3 * i], reinterpret_cast<void*>(std::uintptr_t(i) + 1));
    }
    g.end_contour(tess);
    g.end_polygon(tess);
    g.delete_tess(tess);
    if (t.error || t.corners.size() % 3 != 0) {
        error = "the GLU tessellator failed (GLU error " + std::to_string(t.error) + ")";
        return false;
    }
    // The face's winding for every triangle; those that collapse onto a line are dropped.
    for (std::size_t i = 0; i < t.corners.size(); i += 3) {
        std::uint32_t a = t.corners[i], b = t.corners[i + 1], c = t.corners[i + 2];
        const double area2 = cross(flat[a], flat[b], flat[c]);
        if (area2 == 0.0) continue;
        if (area2 < 0.0) std::swap(b, c);
        triangles.insert(triangles.end(), {a, b, c});
    }
    return true;
}

}  // namespace rk::detail
