// The simplest draw the pipeline tests make: vertices with a clip-space position and a colour,
// a vertex shader that passes both on, and a fragment shader that writes the interpolated colour.
#pragma once

#include "pipeline/shader.h"

#include <glm/glm.hpp>

namespace rk::test {

struct Vtx {
    glm::vec4 position;
    glm::vec4 color;
};

struct ColorV {
    glm::vec4 color;
};

struct PassVS {
    using Varyings = ColorV;
    void operator()(const Vtx& v, VertexOut<ColorV>& out) const {
        out.position = v.position;
        out.varyings.color = v.color;
    }
};

struct OpaqueFS {
    void operator()(const ColorV& in, const FragmentIn&, FragmentOut& out) const { out.color0 = in.color; }
};

}  // namespace rk::test
