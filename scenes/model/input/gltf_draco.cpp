// KHR_draco_mesh_compression: a primitive whose attributes and indices are one Draco stream in a
// buffer view, decoded by Draco itself through the mesh codecs module (mesh_codecs.h). The
// primitive's accessors keep their type and count but have no bufferView (the extension's spec).
#include "scenes/model/input/gltf_document.h"
#include "scenes/model/input/mesh_codecs.h"

#include <cmath>
#include <cstdio>
#include <new>

namespace rk::detail::gltf {
namespace {

// Where the module's decoded arrays go: attribute k is `semantics[k]` with `components[k]` floats
// per vertex.
struct Sink {
    DecodedPrimitive* out;
    std::vector<std::string> semantics;
    std::vector<int> components;

    static float* attribute(void* context, int k, std::size_t vertices) {
        auto& s = *static_cast<Sink*>(context);
        std::vector<float>& values = s.out->attributes[s.semantics[std::size_t(k)]];
        s.out->vertex_count = vertices;
        values.assign(vertices * std::size_t(s.components[std::size_t(k)]), 0.0f);
        return values.data();
    }
    static std::uint32_t* indices(void* context, std::size_t count) {
        auto& s = *static_cast<Sink*>(context);
        s.out->indices.assign(count, 0u);
        return s.out->indices.data();
    }
};

}  // namespace

std::optional<DecodedPrimitive> decode_draco(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                             const std::string& label, Diagnostics& diagnostics) {
    const auto extension = primitive.extensions.find("KHR_draco_mesh_compression");
    if (extension == primitive.extensions.end()) return std::nullopt;
    const tinygltf::Value& draco = extension->second;  // checked: bufferView and attributes
    const std::string what = label + " (KHR_draco_mesh_compression)";
    if (primitive.mode != 4 && primitive.mode != 5)
        diagnostics.fail(what + " has mode " + std::to_string(primitive.mode) +
                         "; Draco-compressed primitives must be TRIANGLES or TRIANGLE_STRIP");
    std::string failure;
    const RkMeshCodecs* codecs = mesh_codecs(failure);
    if (!codecs)
        diagnostics.fail(what + " needs the mesh codecs module " + mesh_codecs_file +
                         ", which cannot be loaded: " + failure);

    DecodedPrimitive decoded;
    Sink sink{&decoded, {}, {}};
    std::vector<RkDracoAttribute> requests;
    const tinygltf::Value& attributes = draco.Get("attributes");
    for (const std::string& semantic : attributes.Keys()) {
        const tinygltf::Accessor& accessor = model.accessors[std::size_t(primitive.attributes.at(semantic))];
        const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        sink.semantics.push_back(semantic);
        sink.components.push_back(components);
        requests.push_back({attributes.Get(semantic).Get<int>(), components});
    }
    RkDracoSink callbacks{&sink, Sink::attribute, Sink::indices};
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(draco.Get("bufferView").Get<int>())];
    const std::uint8_t* bytes = model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset;
    char error[256] = "";
    int ok = 0;
    try {
        ok = codecs->decode_draco(bytes, view.byteLength, requests.data(), int(requests.size()), &callbacks, error,
                                  sizeof error);
    } catch (const std::bad_alloc&) {
        std::snprintf(error, sizeof error, "out of memory");
    }
    if (!ok) diagnostics.fail(what + " cannot be decoded: " + one_line(error));
    for (std::size_t k = 0; k < requests.size(); ++k) {
        const std::vector<float>& values = decoded.attributes[sink.semantics[k]];
        for (std::size_t i = 0; i < values.size(); ++i)
            if (!std::isfinite(values[i]))
                diagnostics.fail(what + ": decoded " + one_line(sink.semantics[k], 40) + " element " +
                                 std::to_string(i / std::size_t(requests[k].components)) + " is not finite");
    }
    return decoded;
}

}  // namespace rk::detail::gltf
