#include "scenes/model/model_adjustments.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace rk {

void make_double_sided(Model& model) {
    for (Material& m : model.materials) m.double_sided = true;
    int fallback = -1;
    for (Mesh& mesh : model.meshes) {
        if (mesh.material >= 0 && std::size_t(mesh.material) < model.materials.size()) continue;
        if (fallback < 0) {
            Material m;  // glTF 2.0 §3.9.6's default, two-sided
            m.name = "(default, double-sided)";
            m.double_sided = true;
            model.materials.push_back(m);
            fallback = int(model.materials.size()) - 1;
        }
        mesh.material = fallback;
    }
}

namespace {

// A position on a grid of a millionth of the mesh's size: corners closer than that weld (files
// and generators write "the same" vertex with rounding differences, e.g. at a sphere's pole).
struct PositionKey {
    long long x, y, z;
    bool operator<(const PositionKey& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};

// The corner angle at a of triangle (a, b, c); 0 for a degenerate corner.
float corner_angle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 u = b - a, v = c - a;
    const float lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 0.0f) || !(lv > 0.0f)) return 0.0f;
    return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

void smooth_mesh(Mesh& mesh, float cos_crease) {
    const std::size_t triangles = mesh.triangle_count();
    std::vector<glm::vec3> face(triangles, glm::vec3(0.0f));
    for (std::size_t t = 0; t < triangles; ++t) {
        const glm::vec3 &a = mesh.positions[mesh.indices[3 * t]], &b = mesh.positions[mesh.indices[3 * t + 1]],
                        &c = mesh.positions[mesh.indices[3 * t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        if (len > 0.0f) face[t] = n / len;
    }
    // The corners around each position (welded by value: OBJ splits a vertex by its texcoords).
    glm::vec3 lo(mesh.positions.front()), hi(lo);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float cell = std::max(glm::length(hi - lo), 1e-30f) * 1e-6f;
    std::map<PositionKey, std::vector<std::size_t>> corners_at;
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const glm::vec3 q = glm::round(mesh.positions[mesh.indices[i]] / cell);
        corners_at[{(long long)q.x, (long long)q.y, (long long)q.z}].push_back(i);
    }
    const auto angle_at = [&](std::size_t corner) {
        const std::size_t t = corner / 3, k = corner % 3;
        const glm::vec3& a = mesh.positions[mesh.indices[3 * t + k]];
        return corner_angle(a, mesh.positions[mesh.indices[3 * t + (k + 1) % 3]],
                            mesh.positions[mesh.indices[3 * t + (k + 2) % 3]]);
    };
    std::vector<glm::vec3> corner_normal(mesh.indices.size());
    for (const auto& [key, corners] : corners_at)
        for (const std::size_t i : corners) {
            const glm::vec3& own = face[i / 3];
            glm::vec3 sum(0.0f);
            for (const std::size_t j : corners)
                if (glm::dot(face[j / 3], own) >= cos_crease) sum += face[j / 3] * angle_at(j);
            const float len = glm::length(sum);
            corner_normal[i] = len > 0.0f ? sum / len : own;
        }
    // New vertices: one per (old vertex, normal).
    Mesh out;
    out.name = mesh.name;
    out.material = mesh.material;
    std::map<std::tuple<std::uint32_t, float, float, float>, std::uint32_t> vertex_of;
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const std::uint32_t v = mesh.indices[i];
        const glm::vec3& n = corner_normal[i];
        const auto [it, inserted] = vertex_of.try_emplace({v, n.x, n.y, n.z}, std::uint32_t(out.positions.size()));
        if (inserted) {
            out.positions.push_back(mesh.positions[v]);
            out.normals.push_back(n);
            if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[v]);
            if (!mesh.texcoords1.empty()) out.texcoords1.push_back(mesh.texcoords1[v]);
            if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
            // Tangents belong to the old normals: dropped (generated again where a normal texture needs them).
        }
        out.indices.push_back(it->second);
    }
    mesh = std::move(out);
}

}  // namespace

std::size_t smooth_normals(Model& model, float crease_degrees) {
    const float cos_crease = std::cos(crease_degrees * 3.14159265358979323846f / 180.0f);
    std::size_t count = 0;
    for (Mesh& mesh : model.meshes)
        if (mesh.normals.empty() && !mesh.indices.empty()) {
            smooth_mesh(mesh, cos_crease);
            ++count;
        }
    return count;
}

}  // namespace rk
