// EXT_meshopt_compression: buffer views whose bytes are meshoptimizer-encoded in another buffer
// (the extension's "buffer", "byteOffset", "byteLength", "byteStride", "count", "mode", "filter"),
// decoded by meshoptimizer itself through the mesh codecs module (mesh_codecs.h) into the bytes the
// view describes, before any accessor reads them. The views usually lie in a "fallback" buffer without bytes, which gltf_stand_ins.cpp gives its
// declared length (zeros) for the decoding to fill.
#include "scenes/model/input/gltf_document.h"
#include "scenes/model/input/mesh_codecs.h"

#include <cstdio>

namespace rk::detail::gltf {
namespace {
constexpr const char* extension_name = "EXT_meshopt_compression";
}  // namespace

void decode_meshopt(tinygltf::Model& model, Diagnostics& diagnostics) {
    const RkMeshCodecs* codecs = nullptr;
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        const auto ext = view.extensions.find(extension_name);
        if (ext == view.extensions.end()) continue;
        const std::string where = "bufferViews[" + std::to_string(v) + "].extensions." + extension_name;
        const tinygltf::Value& e = ext->second;
        if (!e.IsObject()) diagnostics.fail(where + " must be an object");
        const auto integer = [&](const char* key, bool required, std::int64_t fallback) -> std::int64_t {
            const tinygltf::Value& value = e.Get(key);
            if (value.Type() == tinygltf::NULL_TYPE && !required) return fallback;
            if (!value.IsNumber() || value.GetNumberAsDouble() < 0 || value.GetNumberAsDouble() > 9.0e15 ||
                double(std::int64_t(value.GetNumberAsDouble())) != value.GetNumberAsDouble())
                diagnostics.fail(where + "." + key + " must be a non-negative integer");
            return std::int64_t(value.GetNumberAsDouble());
        };
        const auto word = [&](const char* key, std::initializer_list<const char*> names, bool required) -> int {
            const tinygltf::Value& value = e.Get(key);
            if (value.Type() == tinygltf::NULL_TYPE && !required) return 0;
            int k = 0;
            std::string list;
            for (const char* name : names) {
                if (value.IsString() && value.Get<std::string>() == name) return k;
                list += (k++ ? ", " : "") + std::string(name);
            }
            diagnostics.fail(where + "." + key + " must be one of " + list);
        };
        const auto source_buffer = std::size_t(integer("buffer", true, 0));
        const auto source_offset = std::size_t(integer("byteOffset", false, 0));
        const auto source_length = std::size_t(integer("byteLength", true, 0));
        const auto stride = std::size_t(integer("byteStride", true, 0));
        const auto count = std::size_t(integer("count", true, 0));
        const int mode = word("mode", {"ATTRIBUTES", "TRIANGLES", "INDICES"}, true);
        const int filter = word("filter", {"NONE", "OCTAHEDRAL", "QUATERNION", "EXPONENTIAL"}, false);
        if (source_buffer >= model.buffers.size())
            diagnostics.fail(where + ".buffer is " + std::to_string(source_buffer) + "; the file has " +
                             std::to_string(model.buffers.size()) + " buffers");
        const std::vector<unsigned char>& source = model.buffers[source_buffer].data;
        if (source_offset > source.size() || source_length > source.size() - source_offset)
            diagnostics.fail(where + " reads bytes [" + std::to_string(source_offset) + ", " +
                             std::to_string(source_offset + source_length) + ") of buffer " +
                             std::to_string(source_buffer) + ", which has " + std::to_string(source.size()));
        // The strides meshoptimizer's codecs and filters take (the extension's spec).
        const bool stride_ok = mode == rk_meshopt_attributes
                                   ? stride > 0 && stride <= 256 && stride % 4 == 0 &&
                                         (filter != rk_meshopt_octahedral || stride == 4 || stride == 8) &&
                                         (filter != rk_meshopt_quaternion || stride == 8)
                                   : (stride == 2 || stride == 4) && filter == rk_meshopt_none &&
                                         (mode != rk_meshopt_triangles || count % 3 == 0);
        if (!stride_ok)
            diagnostics.fail(where + ": byteStride " + std::to_string(stride) + " with count " +
                             std::to_string(count) + " is not valid for its mode and filter");
        if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
            diagnostics.fail("bufferViews[" + std::to_string(v) + "].buffer is not a buffer of the file");
        std::vector<unsigned char>& target = model.buffers[std::size_t(view.buffer)].data;
        using u128 = unsigned __int128;
        if (u128(count) * stride > view.byteLength || view.byteOffset > target.size() ||
            view.byteLength > target.size() - view.byteOffset)
            diagnostics.fail(where + ": " + std::to_string(count) + " elements of " + std::to_string(stride) +
                             " bytes do not fit buffer view " + std::to_string(v));
        std::string failure;
        if (!codecs) codecs = mesh_codecs(failure);
        if (!codecs)
            diagnostics.fail(where + " needs the mesh codecs module " + mesh_codecs_file +
                             ", which cannot be loaded: " + failure);
        char error[256] = "";
        if (!codecs->decode_meshopt(target.data() + view.byteOffset, count, stride, source.data() + source_offset,
                                    source_length, mode, filter, error, sizeof error))
            diagnostics.fail("buffer view " + std::to_string(v) + " (EXT_meshopt_compression) cannot be decoded: " +
                             one_line(error));
    }
}

}  // namespace rk::detail::gltf
