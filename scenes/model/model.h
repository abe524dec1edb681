// A plain in-memory description of a loaded model (glTF 2.0 or Wavefront OBJ) and the loaders
// that fill it. Nothing here knows about the pipeline: the renderer turns a Model into draw calls.
//
// Conventions (those of glTF 2.0, which are OpenGL's):
//  - right-handed, +Y up; lengths in the file's units (metres for glTF);
//  - triangles are lists of three indices, counter-clockwise front faces in the mesh's own space
//    (an instance whose world matrix has a negative determinant mirrors them, glTF 2.0 §3.7.4);
//  - texture coordinates have their origin at the top-left of the image (glTF 2.0 §3.8.3), i.e.
//    v = 0 is the first row of TextureImage::rgba8. OBJ's bottom-left origin is flipped on load.
//    Copying rgba8 row by row into a GL-style texture (row 0 = t = 0, raster/texture.h) and
//    sampling at (s, t) = texcoord draws the image the right way up: no flip anywhere, which
//    is how OpenGL renders glTF;
//  - colours are as in the file: factors and vertex colours linear, textures sRGB-encoded 8-bit,
//    all with straight (not premultiplied) alpha. Premultiplying is the renderer's job once it
//    has decoded sRGB to linear (premultiplying sRGB bytes would be wrong).
//
// The camera and light types are ModelCamera and ModelLight: rk::Camera is the pipeline's
// look-at camera (pipeline/camera.h).
#pragma once

#include "raster/texture.h"
#include "scenes/meshes.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rk {

// Which texture coordinate set a texture reads and how KHR_texture_transform moves it:
//   uv' = T(offset) · R(rotation) · S(scale) · (uv, 1)
// with R(r) = [cos r, sin r; −sin r, cos r] (the extension's rotation, counter-clockwise in
// glTF's top-left-origin UV space). Without the extension `matrix` is the identity.
struct TextureTransform {
    int texcoord = 0;  // TEXCOORD_n: 0 or 1
    glm::mat3 matrix{1.0f};
};

// The glTF metallic-roughness material reduced to what the rasterizer uses (glTF 2.0 §3.9).
// Texture indices are into Model::textures, -1 = none.
struct Material {
    enum class AlphaMode { opaque, mask, blend };  // glTF 2.0 §3.9.4

    std::string name;
    glm::vec4 base_color_factor{1.0f};  // linear RGBA, multiplies the texture and COLOR_0
    int base_color_texture = -1;        // sRGB RGBA
    TextureTransform base_color_uv;
    float metallic_factor = 1.0f;  // glTF 2.0 §3.9.2 defaults
    float roughness_factor = 1.0f;
    // The dielectric's specular weight, KHR_materials_specular's specularFactor with a white
    // specularColor: F0 = 0.04·specular, F90 = specular. glTF files leave it at 1; MTL's Ks sets it.
    float specular_factor = 1.0f;
    int metallic_roughness_texture = -1;  // linear; roughness in G, metalness in B
    TextureTransform metallic_roughness_uv;
    int normal_texture = -1;  // linear, tangent space, (2·rgb − 1)·(scale, scale, 1)
    TextureTransform normal_uv;
    float normal_scale = 1.0f;
    int occlusion_texture = -1;  // linear, R channel: 1 + strength·(R − 1)
    TextureTransform occlusion_uv;
    float occlusion_strength = 1.0f;
    int emissive_texture = -1;  // sRGB RGB
    TextureTransform emissive_uv;
    glm::vec3 emissive_factor{0.0f};
    float emissive_strength = 1.0f;  // KHR_materials_emissive_strength
    bool unlit = false;              // KHR_materials_unlit: the base colour is the colour
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha_cutoff = 0.5f;  // only meaningful for AlphaMode::mask
    bool double_sided = false;  // false = cull back faces (glTF 2.0 §3.9.5)
    // Beer's-law attenuation coefficient per channel from KHR_materials_volume:
    //   sigma_t = -ln(attenuationColor) / attenuationDistance   (per metre)
    // Set when the extension is present (zero when attenuationDistance is absent = infinite).
    std::optional<glm::vec3> sigma_t;
};

// A decoded image, 8-bit RGBA, rows top first as stored in the file, with the sampler the file
// gives it (glTF 2.0 §3.8.4). One glTF texture used both as colour and as data becomes two.
struct TextureImage {
    using Wrap = rk::Wrap;  // GL's wrap modes, which glTF 2.0 §3.8.4.3 names (clamp_to_border is unused)

    std::string source;  // file path or a description of the embedded image, for messages
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba8;  // width * height * 4 bytes, straight alpha
    bool srgb = true;                 // base colour and emissive textures are sRGB-encoded (glTF 2.0 §3.9.2)
    Wrap wrap_s = Wrap::repeat;       // default sampler: repeat (glTF 2.0 §3.8.2)
    Wrap wrap_t = Wrap::repeat;
    // The file's filters; without them the renderer's choice, trilinear (§3.8.4.2 leaves it open).
    Filter min_filter = Filter::linear_mipmap_linear;
    Filter mag_filter = Filter::linear;
};

// One drawable: a glTF mesh primitive, or the faces of one OBJ group that share a material.
// Attribute arrays are either empty or have positions.size() elements.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // empty = none; the renderer computes flat normals
    std::vector<glm::vec2> texcoords;   // TEXCOORD_0 / OBJ vt, origin top-left (see above)
    std::vector<glm::vec2> texcoords1;  // TEXCOORD_1, same origin
    std::vector<glm::vec4> colors;      // COLOR_0, linear RGBA (RGB inputs get alpha 1)
    // TANGENT: xyz along +u, w = ±1 the bitangent's sign, B = w·(N × T) (glTF 2.0 §3.7.2.1).
    // Empty = none; the renderer generates them where a normal texture needs them.
    std::vector<glm::vec4> tangents;
    std::vector<std::uint32_t> indices;  // triangle list, every index < positions.size()
    int material = -1;                   // index into Model::materials, -1 = default material

    std::size_t triangle_count() const { return indices.size() / 3; }
};

// A procedural mesh (scenes/meshes.h: box, sphere, …) as a model mesh: positions, normals and
// indices, no texture coordinates; `material` as Mesh::material.
Mesh mesh_from(const TriangleMesh& triangles, std::string name, int material = -1);

// A glTF primitive of mode POINTS, LINES, LINE_LOOP or LINE_STRIP (glTF 2.0 §3.7.2.1), drawn
// unlit in its base colour by GL's point and line rules (scenes/model/model_lines.h).
struct LineMesh {
    std::string name;
    bool points = false;                 // POINTS: one index per point; else two per segment
    std::vector<glm::vec3> positions;
    std::vector<glm::vec4> colors;       // COLOR_0, linear RGBA; empty = none
    std::vector<std::uint32_t> indices;  // every index < positions.size()
    int material = -1;                   // index into Model::materials, -1 = default material
};

struct MeshInstance {
    int mesh = -1;          // index into Model::meshes
    glm::mat4 world{1.0f};  // object → world, composed down the node hierarchy

    // A negative determinant turns counter-clockwise faces clockwise (glTF 2.0 §3.7.4).
    bool mirrored() const { return glm::determinant(glm::mat3(world)) < 0.0f; }
};

// A glTF camera placed by its node (glTF 2.0 §3.10).
struct ModelCamera {
    std::string name;
    glm::mat4 world{1.0f};  // camera → world; the camera looks down its local -Z, +Y up
    bool perspective = true;
    float yfov_radians = 0.0f;  // perspective only
    float aspect = 0.0f;        // width / height; 0 = use the image's
    float znear = 0.0f;
    float zfar = 0.0f;  // 0 = infinite (perspective only)
    float xmag = 0.0f;  // orthographic half width and half height
    float ymag = 0.0f;

    // world → view: the inverse of `world` with its scale removed (glTF 2.0 §3.10.2).
    glm::mat4 view_matrix() const;
};

// A KHR_lights_punctual light placed by its node.
struct ModelLight {
    enum class Type { directional, point, spot };

    std::string name;
    Type type = Type::point;
    glm::vec3 color{1.0f};                   // linear RGB
    float intensity = 1.0f;                  // candela (point, spot) or lux (directional)
    float range = 0.0f;                      // 0 = infinite
    float inner_cone = 0.0f;                 // spot only, radians from the axis
    float outer_cone = 0.0f;                 // spot only (the extension's default is pi/4)
    glm::vec3 position{0.0f};                // world-space origin of the node
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world-space unit vector along the node's -Z
};

// A node of the file's hierarchy (glTF 2.0 §3.5), kept for animation (scenes/model/model_animation.h):
// its local transform is `matrix` when has_matrix, else T·R·S.
struct ModelNode {
    std::string name;
    bool has_matrix = false;
    glm::mat4 matrix{1.0f};
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit, glm's (w, x, y, z)
    glm::vec3 scale{1.0f};
    std::vector<int> children;
    std::vector<int> meshes;       // indices into Model::meshes, instanced at this node
    std::vector<int> line_meshes;  // indices into Model::line_meshes
};

// One animation channel with its sampler (glTF 2.0 §3.11): the keyframe times (seconds, strictly
// increasing) and the values, `components` floats per key (3 for translation and scale, 4 for a
// rotation quaternion x, y, z, w); CUBICSPLINE keys hold in-tangent, value, out-tangent.
struct AnimationChannel {
    enum class Path { translation, rotation, scale };
    enum class Interpolation { linear, step, cubic_spline };
    int node = -1;
    Path path = Path::translation;
    Interpolation interpolation = Interpolation::linear;
    std::vector<float> times;
    std::vector<float> values;
    int components() const { return path == Path::rotation ? 4 : 3; }
};

struct Animation {
    std::string name;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f;  // the last keyframe time over the channels
};

struct Model {
    std::string path;
    std::vector<Mesh> meshes;
    std::vector<MeshInstance> instances;
    std::vector<LineMesh> line_meshes;
    std::vector<MeshInstance> line_instances;  // `mesh` indexes line_meshes
    std::vector<Material> materials;
    std::vector<TextureImage> textures;
    std::vector<ModelCamera> cameras;
    std::vector<ModelLight> lights;
    // The node hierarchy and its animations (glTF only; empty for OBJ). The instances above are
    // the hierarchy at rest, in the order a depth-first walk from `roots` meets the meshes.
    std::vector<ModelNode> nodes;
    std::vector<int> roots;
    std::vector<Animation> animations;
    std::vector<std::string> warnings;  // one line each: what was skipped or ignored, and why
    // World-space bounds over the vertices that the instances draw; set by load_model, or
    // recomputed by update_bounds() after editing.
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};

    // Triangles drawn: the sum over instances of their mesh's triangle count.
    std::size_t triangle_count() const;
    void update_bounds();
};

// A model file that cannot be loaded. what() is one line: "<path>: <what is wrong>".
class ModelError : public std::runtime_error {
public:
    ModelError(const std::string& path, const std::string& detail);
    const std::string& path() const { return path_; }
    const std::string& detail() const { return detail_; }

private:
    std::string path_;
    std::string detail_;
};

// Loads a .gltf, .glb or .obj file (extension case-insensitive). Throws ModelError on any
// malformed, unsupported or empty input; never returns a model without triangles.
Model load_model(const std::string& path);

// Building blocks of load_model, shared by the loaders. Not meant for the renderer.
namespace detail {

// `bytes` is the whole file, known to be non-empty. They return the model before finish_model.
Model load_gltf(const std::string& path, std::vector<std::uint8_t> bytes, bool binary);
Model load_obj(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Decodes an encoded image (PNG, JPEG, ...; scenes/image_files/texture_decoding.h) into out.width,
// out.height and out.rgba8. Returns false with a one-line reason on failure.
bool decode_image(std::span<const std::uint8_t> encoded, TextureImage& out, std::string& error);
bool read_image_file(const std::string& path, TextureImage& out, std::string& error);

// Bounds, and the "contains no triangles" check every loader shares.
void finish_model(Model& model);

// Collapses a multi-line message (nlohmann::json's, tinyobjloader's) into one line.
std::string one_line(std::string_view text, std::size_t max_length = 400);

// Reads a whole file that a model is or names (model, buffer, library): nullopt, or why not in
// a few words ("no such file", "is a directory", "is not a regular file", "cannot open the
// file: …", "read error"), for the caller to put into its one-line message.
std::optional<std::string> read_file(const std::string& path, std::vector<std::uint8_t>& bytes);

// The directory part of a path, with a trailing '/', or "" for a bare file name.
std::string directory_of(const std::string& path);

}  // namespace detail
}  // namespace rk
