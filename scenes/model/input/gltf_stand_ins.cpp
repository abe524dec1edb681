// What tinygltf cannot parse in files that compressed-geometry tools write, stood in for before
// the parse and restored after it:
//  - EXT_meshopt_compression's fallback buffers: a byteLength without a uri (their contents exist
//    only once decoded, gltf_meshopt.cpp). tinygltf cannot load a buffer without bytes, so such a
//    buffer is given to it as a one-byte data: URI; afterwards it gets its declared length, zeros.
//  - KHR_draco_mesh_compression's index accessors: without a bufferView (the indices are in the
//    Draco stream, gltf_draco.cpp), which tinygltf rejects ("accessor[i] invalid bufferView") for
//    a primitive's indices. Such an accessor is given the extension's bufferView for the parse and
//    none again after it.
// The JSON is rewritten only when the file mentions one of the two extensions.
#include "scenes/model/input/gltf_document.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <string_view>

namespace rk::detail::gltf {
namespace {

// A fallback buffer costs no file bytes, so its declared length is capped.
constexpr std::size_t max_fallback_bytes = std::size_t(1) << 30;
constexpr std::uint32_t glb_magic = 0x46546C67, json_chunk = 0x4E4F534A;

std::uint32_t read_u32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(v >> (8 * k)));
}

const nlohmann::json* member(const nlohmann::json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

void stand_in_fallbacks(nlohmann::json& doc, StandIns& stand_ins) {
    nlohmann::json* buffers = doc.contains("buffers") ? &doc["buffers"] : nullptr;
    if (!buffers || !buffers->is_array()) return;
    for (std::size_t b = 0; b < buffers->size(); ++b) {
        nlohmann::json& buffer = (*buffers)[b];
        if (!buffer.is_object() || buffer.contains("uri")) continue;
        const nlohmann::json* extensions = member(buffer, "extensions");
        const nlohmann::json* meshopt = extensions ? member(*extensions, "EXT_meshopt_compression") : nullptr;
        const nlohmann::json* fallback = meshopt ? member(*meshopt, "fallback") : nullptr;
        const nlohmann::json* length = member(buffer, "byteLength");
        if (!fallback || !fallback->is_boolean() || !fallback->get<bool>() || !length || !length->is_number_unsigned())
            continue;
        stand_ins.fallbacks[b] = length->get<std::size_t>();
        buffer["byteLength"] = 1;
        buffer["uri"] = "data:application/octet-stream;base64,AA==";
    }
}

void stand_in_draco_indices(nlohmann::json& doc, StandIns& stand_ins) {
    const nlohmann::json* meshes = member(doc, "meshes");
    nlohmann::json* accessors = doc.contains("accessors") ? &doc["accessors"] : nullptr;
    if (!meshes || !meshes->is_array() || !accessors || !accessors->is_array()) return;
    for (const nlohmann::json& mesh : *meshes) {
        const nlohmann::json* primitives = member(mesh, "primitives");
        if (!primitives || !primitives->is_array()) continue;
        for (const nlohmann::json& primitive : *primitives) {
            const nlohmann::json* extensions = member(primitive, "extensions");
            const nlohmann::json* draco = extensions ? member(*extensions, "KHR_draco_mesh_compression") : nullptr;
            const nlohmann::json* view = draco ? member(*draco, "bufferView") : nullptr;
            const nlohmann::json* indices = member(primitive, "indices");
            if (!view || !view->is_number_unsigned() || !indices || !indices->is_number_unsigned()) continue;
            const std::size_t a = indices->get<std::size_t>();
            if (a >= accessors->size() || !(*accessors)[a].is_object() || (*accessors)[a].contains("bufferView"))
                continue;
            (*accessors)[a]["bufferView"] = *view;
            stand_ins.draco_index_accessors.push_back(a);
        }
    }
}

}  // namespace

StandIns stand_in_for_tinygltf(std::vector<std::uint8_t>& bytes) {
    StandIns stand_ins;
    const auto mentions = [&](std::string_view name) {
        return std::search(bytes.begin(), bytes.end(), name.begin(), name.end()) != bytes.end();
    };
    if (!mentions("EXT_meshopt_compression") && !mentions("KHR_draco_mesh_compression")) return stand_ins;
    // A GLB by its magic, as the parse decides (a .gltf that is a GLB is read as one): its JSON
    // chunk is rewritten (glTF 2.0 §4.4), the other chunks kept.
    const bool glb = bytes.size() >= 4 && read_u32(bytes.data()) == glb_magic;
    std::size_t json_begin = 0, json_end = bytes.size();
    if (glb) {
        if (bytes.size() < 20 || read_u32(bytes.data() + 16) != json_chunk ||
            read_u32(bytes.data() + 12) > bytes.size() - 20)
            return stand_ins;  // the parse reports what is wrong
        json_begin = 20;
        json_end = 20 + read_u32(bytes.data() + 12);
    }
    nlohmann::json doc = nlohmann::json::parse(bytes.begin() + std::ptrdiff_t(json_begin),
                                               bytes.begin() + std::ptrdiff_t(json_end), nullptr, false);
    if (!doc.is_object()) return stand_ins;
    stand_in_fallbacks(doc, stand_ins);
    stand_in_draco_indices(doc, stand_ins);
    if (stand_ins.fallbacks.empty() && stand_ins.draco_index_accessors.empty()) return stand_ins;
    std::string text = doc.dump();
    if (!glb) {
        bytes.assign(text.begin(), text.end());
        return stand_ins;
    }
    text.append((4 - text.size() % 4) % 4, ' ');  // §4.4.3.2: padded with spaces
    std::vector<std::uint8_t> out(bytes.begin(), bytes.begin() + 12);
    put_u32(out, std::uint32_t(text.size()));
    put_u32(out, json_chunk);
    out.insert(out.end(), text.begin(), text.end());
    out.insert(out.end(), bytes.begin() + std::ptrdiff_t(json_end), bytes.end());
    const auto total = std::uint32_t(out.size());
    std::memcpy(out.data() + 8, &total, 4);
    bytes = std::move(out);
    return stand_ins;
}

void restore_stand_ins(tinygltf::Model& model, const StandIns& stand_ins, Diagnostics& diagnostics) {
    for (const auto& [b, length] : stand_ins.fallbacks) {
        if (b >= model.buffers.size()) continue;
        if (length > max_fallback_bytes)
            diagnostics.fail("buffer " + std::to_string(b) + " (an EXT_meshopt_compression fallback) declares " +
                             std::to_string(length) + " bytes; rasterkit decodes at most " +
                             std::to_string(max_fallback_bytes));
        model.buffers[b].data.assign(length, 0);
        model.buffers[b].uri.clear();
    }
    for (std::size_t a : stand_ins.draco_index_accessors)
        if (a < model.accessors.size()) model.accessors[a].bufferView = -1;
}

}  // namespace rk::detail::gltf
