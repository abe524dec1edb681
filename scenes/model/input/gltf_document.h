// The stages of the glTF 2.0 loader and what they hand each other. tinygltf parses the file once:
// the JSON, the GLB container's chunks (glTF 2.0 §4.4), the buffers from the BIN chunk, data:
// URIs and files next to the .gltf (§3.6.1, §2.8). What tinygltf leaves to its user is ours:
//   gltf_parse.cpp      runs tinygltf with our file access and image callback; its messages become
//                       one line each;
//   gltf_checks.cpp     the tinygltf::Model against what rasterkit reads: version, extensions,
//                       every index into another array (§3.3), every range (§5);
//   gltf_accessors.cpp  accessors as typed arrays: strides, normalized integers, sparse
//                       substitution (§3.6.2) — tinygltf keeps accessors as raw bytes;
//   gltf_to_model.cpp   materials, textures, primitives and the node hierarchy as an rk::Model.
// Every stage reports through one Diagnostics: an error is a ModelError of one line, a warning
// one line in Model::warnings.
#pragma once

#include "scenes/model/model.h"

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rk::detail::gltf {

class Diagnostics {
public:
    Diagnostics(const std::string& path, std::vector<std::string>& warnings) : path_(path), warnings_(warnings) {}
    [[noreturn]] void fail(const std::string& what) const { throw ModelError(path_, what); }
    void warn(const std::string& what) { warnings_.push_back(one_line(what)); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::vector<std::string>& warnings_;
};

// ---- parse (gltf_parse.cpp)

// The file parsed by tinygltf. A .gltf whose bytes start with the GLB magic is read as a GLB
// (with a warning). Images are not decoded here: an image whose bytes could be had holds them
// encoded in Image::image with Image::as_is set; the conversion decodes the ones it uses.
tinygltf::Model parse(const std::vector<std::uint8_t>& bytes, bool binary, Diagnostics& diagnostics);

// ---- checks (gltf_checks.cpp)

// Checks what tinygltf does not: the version, the required extensions, every index and range
// that the later stages rely on. After it, they read the model without further tests.
void check_model(const tinygltf::Model& model, Diagnostics& diagnostics);

// ---- accessors (gltf_accessors.cpp)

// An accessor's elements where they lie in their buffer, bounds already checked.
struct AccessorView {
    std::string label;  // "accessor 3 (POSITION of mesh 'Cube' primitive 0)"
    int type = 0;       // TINYGLTF_TYPE_SCALAR, ...
    int component_type = 0;
    int components = 0;
    bool normalized = false;
    std::size_t count = 0;
    const std::uint8_t* data = nullptr;  // first element; nullptr = zeros (no bufferView)
    std::size_t stride = 0;
    std::vector<std::uint32_t> sparse_indices;
    const std::uint8_t* sparse_values = nullptr;  // tightly packed, one per sparse index
};

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, Diagnostics& diagnostics) : model_(model), diagnostics_(diagnostics) {}

    // `role` names the accessor's use in messages: "POSITION of mesh 'Cube' primitive 0".
    AccessorView view(int accessor, const std::string& role);
    // Fails unless the type and component type are in the lists (the table of glTF 2.0 §3.7.2.1);
    // integer components must then be normalized when `integers_normalized`.
    void expect_format(const AccessorView& view, std::initializer_list<int> types,
                       std::initializer_list<int> component_types, bool integers_normalized) const;
    // All elements as finite floats, `components` per element, sparse substitution applied.
    std::vector<float> finite_floats(const AccessorView& view) const;
    // An index accessor, every index checked against `vertex_count`.
    std::vector<std::uint32_t> indices(int accessor, const std::string& role, std::size_t vertex_count);

private:
    const std::uint8_t* view_range(int view, std::size_t offset, std::size_t stride, std::size_t count,
                                   std::size_t element, const std::string& label, const char* what) const;

    const tinygltf::Model& model_;
    Diagnostics& diagnostics_;
};

// ---- compressed geometry (gltf_draco.cpp, gltf_meshopt.cpp; decoded by mesh_codecs.h's module)

// A Draco-compressed primitive decoded: per semantic of the extension's attributes, floats with
// as many components per vertex as its accessor's type; the triangle list.
struct DecodedPrimitive {
    std::map<std::string, std::vector<float>> attributes;
    std::vector<std::uint32_t> indices;
    std::size_t vertex_count = 0;
};

// nullopt for a primitive without KHR_draco_mesh_compression; fails with one line for a stream
// that Draco cannot decode.
std::optional<DecodedPrimitive> decode_draco(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                             const std::string& label, Diagnostics& diagnostics);

// What tinygltf cannot parse of such files, stood in for before the parse and restored after it
// (gltf_stand_ins.cpp): EXT_meshopt_compression's fallback buffers without a uri (their declared
// lengths by buffer index), and Draco primitives' index accessors without a bufferView.
struct StandIns {
    std::map<std::size_t, std::size_t> fallbacks;
    std::vector<std::size_t> draco_index_accessors;
};
StandIns stand_in_for_tinygltf(std::vector<std::uint8_t>& bytes);
void restore_stand_ins(tinygltf::Model& model, const StandIns& stand_ins, Diagnostics& diagnostics);

// EXT_meshopt_compression (gltf_meshopt.cpp): every compressed buffer view decoded into its
// bytes; fails with one line for what it cannot accept or decode.
void decode_meshopt(tinygltf::Model& model, Diagnostics& diagnostics);

// ---- small helpers shared by the stages (gltf_checks.cpp)

// A double for a message: "0.5", "1e+30", not std::to_string's "0.500000".
std::string number_text(double v);
// A name from the file for a message, quoted and cut to one short line.
std::string quoted_name(const std::string& name);
bool starts_with(std::string_view s, std::string_view prefix);
// "VEC3", "UNSIGNED_SHORT": the names glTF 2.0 §5.1 gives tinygltf's type constants.
const char* type_name(int type);
const char* component_type_name(int component_type);

}  // namespace rk::detail::gltf
