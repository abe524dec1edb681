// The stages of the glTF 2.0 loader and what they hand each other. The file is parsed once,
// with nlohmann::json, and nothing read from it is trusted before it is checked:
//   gltf_container.cpp  the GLB container (glTF 2.0 §4.4), data: URIs and files next to the
//                       .gltf (§2.8), and the buffers they fill (§3.6.1);
//   gltf_schema.cpp     the JSON against the parts of the schema rasterkit reads: types,
//                       ranges and every index into another array (§3.3, §5);
//   gltf_accessors.cpp  accessors as typed arrays, sparse substitution included (§3.6.2);
//   gltf_to_model.cpp   materials, textures, primitives and the node hierarchy as an rk::Model.
// Every stage reports through one Diagnostics: an error is a ModelError of one line, a
// warning one line in Model::warnings.
#pragma once

#include "scenes/model.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rk::detail::gltf {

using json = nlohmann::json;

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

// ---- container (gltf_container.cpp)

// The JSON text and, for a GLB, its BIN chunk; views into the file's bytes.
struct Container {
    std::string_view json_text;
    bool binary = false;
    bool have_bin = false;
    std::span<const std::uint8_t> bin;
};

// A .gltf whose bytes start with the GLB magic is read as a GLB (with a warning).
Container split_container(const std::vector<std::uint8_t>& bytes, bool binary, Diagnostics& diagnostics);

// A data: URI (RFC 2397) with a base64 payload. False with a one-line `error` on failure, so that
// images can degrade to a warning.
bool decode_data_uri(const std::string& uri, std::vector<std::uint8_t>& out, std::string& media_type,
                     std::string& error);

// A file named by a URI relative to the .gltf at `gltf_path` (glTF 2.0 §2.8); `resolved` is the
// path it was read from. False with a one-line `error` on failure.
bool read_uri_file(const std::string& gltf_path, const std::string& uri, std::vector<std::uint8_t>& out,
                   std::string& resolved, std::string& error);

// The bytes of every buffer of the checked document, each exactly byteLength long.
std::vector<std::vector<std::uint8_t>> load_buffers(const json& doc, const Container& container,
                                                    Diagnostics& diagnostics);

// ---- schema (gltf_schema.cpp)

// How many elements each top-level array holds, once checked.
struct Counts {
    std::size_t accessors = 0, buffers = 0, buffer_views = 0, cameras = 0, images = 0, materials = 0, meshes = 0,
                nodes = 0, samplers = 0, scenes = 0, textures = 0, lights = 0;
};

json parse_json(std::string_view text, Diagnostics& diagnostics);

// Checks the document; integral decimals such as 4.0 (allowed by glTF 2.0 §2.7) are rewritten as
// integers, so that the later stages read every integer with get<int>().
Counts check_document(json& doc, Diagnostics& diagnostics);

// ---- accessors (gltf_accessors.cpp)

constexpr int component_byte = 5120;
constexpr int component_unsigned_byte = 5121;
constexpr int component_short = 5122;
constexpr int component_unsigned_short = 5123;
constexpr int component_unsigned_int = 5125;
constexpr int component_float = 5126;

// An accessor's elements where they lie in their buffer, bounds already checked.
struct AccessorView {
    std::string label;  // "accessor 3 (POSITION of mesh 'Cube' primitive 0)"
    std::string type;   // "SCALAR", "VEC3", ...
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
    AccessorReader(const json& doc, const std::vector<std::vector<std::uint8_t>>& buffers, Diagnostics& diagnostics)
        : doc_(doc), buffers_(buffers), diagnostics_(diagnostics) {}

    // `role` names the accessor's use in messages: "POSITION of mesh 'Cube' primitive 0".
    AccessorView view(int accessor, const std::string& role);
    // Fails unless the type and component type are in the lists (the table of glTF 2.0 §3.7.2.1);
    // integer components must then be normalized when `integers_normalized`.
    void expect_format(const AccessorView& view, std::initializer_list<const char*> types,
                       std::initializer_list<int> component_types, bool integers_normalized) const;
    // All elements as finite floats, `components` per element, sparse substitution applied.
    std::vector<float> finite_floats(const AccessorView& view) const;
    // An index accessor, every index checked against `vertex_count`.
    std::vector<std::uint32_t> indices(int accessor, const std::string& role, std::size_t vertex_count);

private:
    const std::uint8_t* view_range(int view, std::size_t offset, std::size_t stride, std::size_t count,
                                   std::size_t element, const std::string& label, const char* what) const;

    const json& doc_;
    const std::vector<std::vector<std::uint8_t>>& buffers_;
    Diagnostics& diagnostics_;
};

// ---- small helpers shared by the stages (gltf_schema.cpp)

// A double for a message: "0.5", "1e+30", not std::to_string's "0.500000".
std::string number_text(double v);
// A name from the file for a message, quoted and cut to one short line.
std::string quoted_name(const std::string& name);
bool starts_with(std::string_view s, std::string_view prefix);

}  // namespace rk::detail::gltf
