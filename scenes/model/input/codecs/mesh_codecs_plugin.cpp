// The mesh codecs module (scenes/model/input/mesh_codecs.h): Draco's decoder and meshoptimizer's
// vertex and index codecs behind a C table. Linked with libdraco and libmeshoptimizer; nothing
// else of rasterkit links them.
#include "scenes/model/input/mesh_codecs.h"

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

namespace {

int fail(char* error, std::size_t size, const std::string& what) {
    std::snprintf(error, size, "%s", what.c_str());
    return 0;
}

int decode_draco(const std::uint8_t* data, std::size_t size, const RkDracoAttribute* attributes, int attribute_count,
                 RkDracoSink* sink, char* error, std::size_t error_size) {
    try {
        draco::DecoderBuffer buffer;
        buffer.Init(reinterpret_cast<const char*>(data), size);
        const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
        if (!type.ok()) return fail(error, error_size, "not a Draco stream (" + type.status().error_msg_string() + ")");
        if (type.value() != draco::TRIANGULAR_MESH)
            return fail(error, error_size, "the Draco stream is a point cloud, not a triangle mesh");
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok()) return fail(error, error_size, "Draco: " + decoded.status().error_msg_string());
        const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
        const std::size_t points = mesh->num_points();
        for (int k = 0; k < attribute_count; ++k) {
            const draco::PointAttribute* attribute =
                attributes[k].unique_id >= 0 ? mesh->GetAttributeByUniqueId(std::uint32_t(attributes[k].unique_id))
                                             : nullptr;
            if (!attribute)
                return fail(error, error_size,
                            "the Draco stream has no attribute with id " + std::to_string(attributes[k].unique_id));
            const int n = attributes[k].components;
            float* out = sink->allocate_attribute(sink->context, k, points);
            if (!out && points) return fail(error, error_size, "out of memory");
            for (std::size_t i = 0; i < points; ++i) {
                const draco::AttributeValueIndex value = attribute->mapped_index(draco::PointIndex(std::uint32_t(i)));
                if (value.value() >= attribute->size() ||
                    !attribute->ConvertValue<float>(value, std::int8_t(n), out + i * std::size_t(n)))
                    return fail(error, error_size,
                                "Draco attribute " + std::to_string(attributes[k].unique_id) + " cannot be read");
            }
        }
        const std::size_t faces = mesh->num_faces();
        std::uint32_t* indices = sink->allocate_indices(sink->context, faces * 3);
        if (!indices && faces) return fail(error, error_size, "out of memory");
        for (std::size_t f = 0; f < faces; ++f)
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t v = mesh->face(draco::FaceIndex(std::uint32_t(f)))[c].value();
                if (v >= points) return fail(error, error_size, "a Draco face refers to a missing vertex");
                indices[f * 3 + std::size_t(c)] = v;
            }
        return 1;
    } catch (const std::exception& e) {
        return fail(error, error_size, std::string("Draco: ") + e.what());
    }
}

int decode_meshopt(void* destination, std::size_t count, std::size_t stride, const std::uint8_t* source,
                   std::size_t source_size, int mode, int filter, char* error, std::size_t error_size) {
    int status = -1;
    switch (mode) {
        case rk_meshopt_attributes:
            status = meshopt_decodeVertexBuffer(destination, count, stride, source, source_size);
            break;
        case rk_meshopt_triangles:
            status = meshopt_decodeIndexBuffer(destination, count, stride, source, source_size);
            break;
        default:
            status = meshopt_decodeIndexSequence(destination, count, stride, source, source_size);
            break;
    }
    if (status != 0)
        return fail(error, error_size,
                    std::string("meshoptimizer cannot decode it (") +
                        (status == -1 ? "an encoding version it does not know" : "malformed or truncated data") + ")");
    switch (filter) {
        case rk_meshopt_octahedral:
            meshopt_decodeFilterOct(destination, count, stride);
            break;
        case rk_meshopt_quaternion:
            meshopt_decodeFilterQuat(destination, count, stride);
            break;
        case rk_meshopt_exponential:
            meshopt_decodeFilterExp(destination, count, stride);
            break;
        default:
            break;
    }
    return 1;
}

const RkMeshCodecs table = {rk_mesh_codecs_abi_version, decode_draco, decode_meshopt};

}  // namespace

extern "C" __attribute__((visibility("default"))) const RkMeshCodecs* rasterkit_mesh_codecs(void) { return &table; }
