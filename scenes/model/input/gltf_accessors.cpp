// Accessors: typed views of buffer bytes (glTF 2.0 §3.6.2). Every range is checked against its
// buffer view before a byte is read, with arithmetic that no count or stride can overflow.
#include "scenes/model/input/gltf_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace rk::detail::gltf {
namespace {

// Accessors with no bufferView are all zeros (plus sparse substitutions); this caps them.
constexpr std::size_t max_zero_accessor_elements = std::size_t(1) << 24;

std::size_t component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        default:
            return 4;
    }
}

// Components per element of an accessor type (glTF 2.0 §3.6.2.2); the check allows no others.
int component_count(int type) { return tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type)); }

// One little-endian component, as stored (the host is little-endian: gltf_parse.cpp).
template <class T>
T load(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

double raw_component(const std::uint8_t* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return load<std::int8_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return load<std::int16_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<std::uint16_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return load<std::uint32_t>(p);
        default:
            return load<float>(p);
    }
}

// Normalized integers to float, as the table of glTF 2.0 §3.11 (animations) defines:
//   f = c / 255 (ubyte), c / 65535 (ushort), max(c / 127, -1) (byte), max(c / 32767, -1) (short)
float to_float(double c, int type, bool normalized) {
    if (!normalized) return static_cast<float>(c);
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return static_cast<float>(c) / 255.0f;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return static_cast<float>(c) / 65535.0f;
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return std::max(static_cast<float>(c) / 127.0f, -1.0f);
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return std::max(static_cast<float>(c) / 32767.0f, -1.0f);
        default:
            return static_cast<float>(c);
    }
}

}  // namespace

// Bytes [offset, offset + stride * (count - 1) + element) of buffer view `v`, checked against the
// view (glTF 2.0 §3.6.2.4).
const std::uint8_t* AccessorReader::view_range(int v, std::size_t offset, std::size_t stride, std::size_t count,
                                               std::size_t element, const std::string& label, const char* what) const {
    const tinygltf::BufferView& view = model_.bufferViews[std::size_t(v)];
    const std::size_t buffer_index = std::size_t(view.buffer);
    const std::size_t view_offset = view.byteOffset;
    const std::size_t length = view.byteLength;
    const std::vector<unsigned char>& buffer = model_.buffers[buffer_index].data;
    // 128-bit arithmetic so that no count or stride from the file can overflow; count >= 1 is
    // guaranteed by the schema check.
    using u128 = unsigned __int128;
    const u128 needed = u128(offset) + u128(stride) * u128(count - 1) + u128(element);
    if (needed > u128(length)) {
        const std::string shown = needed > u128(std::numeric_limits<std::uint64_t>::max())
                                      ? std::string("over 2^64")
                                      : std::to_string(static_cast<std::uint64_t>(needed));
        diagnostics_.fail(label + " " + what + " past the end of buffer view " + std::to_string(v) + " (needs " +
                          shown + " bytes, the view has " + std::to_string(length) + "; glTF 2.0 §3.6.2.4)");
    }
    if (view_offset + length > buffer.size())  // checked by the schema check
        diagnostics_.fail("buffer view " + std::to_string(v) + " extends past the end of buffer " +
                          std::to_string(buffer_index));
    return buffer.data() + view_offset + offset;
}

AccessorView AccessorReader::view(int a, const std::string& role) {
    const tinygltf::Accessor& accessor = model_.accessors[std::size_t(a)];
    AccessorView view;
    view.label = "accessor " + std::to_string(a) + " (" + role + ")";
    view.type = accessor.type;
    view.component_type = accessor.componentType;
    view.components = component_count(view.type);
    view.normalized = accessor.normalized;
    view.count = accessor.count;
    const std::size_t byte_offset = accessor.byteOffset;
    const std::size_t component = component_size(view.component_type);
    const std::size_t element = component * std::size_t(view.components);
    if (view.normalized && (view.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                            view.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        diagnostics_.fail(view.label +
                          " is normalized, which FLOAT and UNSIGNED_INT accessors must not be (glTF 2.0 §5.1)");

    if (accessor.bufferView >= 0) {
        const int buffer_view = accessor.bufferView;
        const tinygltf::BufferView& bv = model_.bufferViews[std::size_t(buffer_view)];
        const std::size_t byte_stride = bv.byteStride;
        view.stride = byte_stride != 0 ? byte_stride : element;
        if (view.stride < element)
            diagnostics_.fail(view.label + ": buffer view " + std::to_string(buffer_view) + " has byteStride " +
                              std::to_string(view.stride) + ", less than the " + std::to_string(element) +
                              "-byte element (glTF 2.0 §3.6.2.4)");
        if (byte_offset % component != 0 || (bv.byteOffset + byte_offset) % component != 0 ||
            view.stride % component != 0)
            diagnostics_.warn(view.label + " is not aligned to its " + std::to_string(component) +
                              "-byte components (glTF 2.0 §3.6.2.4); reading it anyway");
        view.data = view_range(buffer_view, byte_offset, view.stride, view.count, element, view.label, "reads");
    } else if (view.count > max_zero_accessor_elements) {
        // Without a bufferView the elements are zeros (glTF 2.0 §3.6.2.3) and cost no file bytes,
        // so a hostile count could demand any amount of memory.
        diagnostics_.fail(view.label + " has no bufferView and " + std::to_string(view.count) +
                          " elements; rasterkit accepts at most " + std::to_string(max_zero_accessor_elements) +
                          " implicit zero elements");
    }

    if (accessor.sparse.isSparse) {
        const auto& sparse = accessor.sparse;
        const std::size_t sparse_count = std::size_t(sparse.count);
        if (sparse_count > view.count)
            diagnostics_.fail(view.label + " has " + std::to_string(sparse_count) + " sparse elements but only " +
                              std::to_string(view.count) + " elements (glTF 2.0 §3.6.2.3)");
        const std::size_t index_size = component_size(sparse.indices.componentType);
        const std::uint8_t* indices =
            view_range(sparse.indices.bufferView, std::size_t(sparse.indices.byteOffset), index_size, sparse_count,
                       index_size, view.label, "sparse indices read");
        view.sparse_values = view_range(sparse.values.bufferView, std::size_t(sparse.values.byteOffset), element,
                                        sparse_count, element, view.label, "sparse values read");
        view.sparse_indices.resize(sparse_count);
        for (std::size_t k = 0; k < sparse_count; ++k) {
            const auto value = static_cast<std::uint32_t>(
                raw_component(indices + index_size * k, index_size == 1   ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
                                                        : index_size == 2 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                                                          : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT));
            if (value >= view.count || (k > 0 && value <= view.sparse_indices[k - 1]))
                diagnostics_.fail(view.label + " sparse index " + std::to_string(k) + " is " + std::to_string(value) +
                                  "; sparse indices must increase strictly and stay below " +
                                  std::to_string(view.count) + " (glTF 2.0 §3.6.2.3)");
            view.sparse_indices[k] = value;
        }
    }
    return view;
}

void AccessorReader::expect_format(const AccessorView& view, std::initializer_list<int> types,
                                   std::initializer_list<int> component_types, bool integers_normalized) const {
    if (std::find(types.begin(), types.end(), view.type) == types.end()) {
        std::string list;
        for (int t : types) list += (list.empty() ? "" : " or ") + std::string(type_name(t));
        diagnostics_.fail(view.label + " has type " + type_name(view.type) + "; it must be " + list +
                          " (glTF 2.0 §3.7.2.1)");
    }
    if (std::find(component_types.begin(), component_types.end(), view.component_type) == component_types.end()) {
        std::string list;
        for (int t : component_types) list += (list.empty() ? "" : " or ") + std::string(component_type_name(t));
        diagnostics_.fail(view.label + " has componentType " + component_type_name(view.component_type) +
                          "; it must be " + list + " (glTF 2.0 §3.7.2.1)");
    }
    if (integers_normalized && view.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT && !view.normalized)
        diagnostics_.fail(view.label + " stores " + component_type_name(view.component_type) +
                          " components without \"normalized\": true (glTF 2.0 §3.7.2.1)");
}

std::vector<float> AccessorReader::finite_floats(const AccessorView& view) const {
    const std::size_t n = std::size_t(view.components);
    const std::size_t component = component_size(view.component_type);
    std::vector<float> out(view.count * n, 0.0f);
    if (view.data)
        for (std::size_t i = 0; i < view.count; ++i)
            for (std::size_t c = 0; c < n; ++c)
                out[i * n + c] =
                    to_float(raw_component(view.data + i * view.stride + c * component, view.component_type),
                             view.component_type, view.normalized);
    for (std::size_t k = 0; k < view.sparse_indices.size(); ++k)
        for (std::size_t c = 0; c < n; ++c)
            out[view.sparse_indices[k] * n + c] =
                to_float(raw_component(view.sparse_values + (k * n + c) * component, view.component_type),
                         view.component_type, view.normalized);

    for (std::size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i])) {
            const std::size_t element = i / n;
            std::string shown;
            for (std::size_t c = 0; c < n; ++c) {
                char text[32];
                std::snprintf(text, sizeof text, "%g", out[element * n + c]);
                shown += (c ? ", " : "") + std::string(text);
            }
            diagnostics_.fail(view.label + " element " + std::to_string(element) + " is not finite (" + shown +
                              "); glTF 2.0 §3.6.2.2 forbids NaN and infinities");
        }
    return out;
}

std::vector<std::uint32_t> AccessorReader::indices(int a, const std::string& role, std::size_t vertex_count) {
    const AccessorView v = view(a, role);
    expect_format(v, {TINYGLTF_TYPE_SCALAR},
                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                  false);
    // Read as integers, not as floats: a float cannot hold every 32-bit index.
    std::vector<std::uint32_t> out(v.count);
    const std::size_t component = component_size(v.component_type);
    for (std::size_t i = 0; i < v.count; ++i)
        out[i] = v.data ? static_cast<std::uint32_t>(raw_component(v.data + i * v.stride, v.component_type)) : 0u;
    for (std::size_t k = 0; k < v.sparse_indices.size(); ++k)
        out[v.sparse_indices[k]] =
            static_cast<std::uint32_t>(raw_component(v.sparse_values + k * component, v.component_type));
    const std::uint32_t restart = v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0xFFu
                                  : v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xFFFFu
                                                                                               : 0xFFFFFFFFu;
    bool warned_restart = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] >= vertex_count)
            diagnostics_.fail(v.label + " element " + std::to_string(i) + " is " + std::to_string(out[i]) +
                              ", but the primitive has only " + std::to_string(vertex_count) +
                              " vertices (index out of range, glTF 2.0 §3.7.2.1)");
        if (out[i] == restart && !warned_restart) {
            diagnostics_.warn(v.label + " contains the primitive-restart value " + std::to_string(restart) +
                              ", which glTF 2.0 §3.7.2.1 forbids; it is used as an ordinary index");
            warned_restart = true;
        }
    }
    return out;
}

}  // namespace rk::detail::gltf
