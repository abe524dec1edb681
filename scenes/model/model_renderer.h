// A model file as a renderable scene: turns an rk::Model (scenes/model/model.h) into passes and draw
// calls, once per frame, from any ModelView (scenes/model/model_framing.h). Used by `rasterkit
// render --model` and by the tests, so both render exactly the same thing.
//
// Per frame:
//   [shadow maps] with --stage: the model's depth from the sun (pipeline/techniques/shadow_pass.h)
//                 and from up to four point and spot lights (pipeline/techniques/cube_shadow.h)
//   colour        opaque and MASK draws (and the stage's ground), then BLEND draws back to
//                 front with premultiplied-alpha blending and depth writes off
//   [aovs]        normal, position and albedo in one pass of three render targets, replaying
//                 the colour pass's opaque draws
//
// Materials follow glTF 2.0 §3.9 and are shaded with Appendix B's BRDF under the file's
// KHR_lights_punctual lights and the environment's image light (scenes/model/model_shaders.h,
// docs/model-rendering.md): base = baseColorFactor × baseColorTexture (sRGB decoded, filtered
// from mipmaps as the file's sampler says) × COLOR_0; alphaMode OPAQUE ignores alpha, MASK discards below
// alphaCutoff, BLEND blends with straight alpha premultiplied in the shader (after decoding:
// premultiplying sRGB bytes would be wrong); doubleSided turns culling off, otherwise back
// faces are culled and mirrored instances (negative determinant) flip the front face to CW.
// Meshes without normals get flat normals (each triangle its own three vertices); meshes whose
// material has a normal texture and no TANGENT get generated tangents (scenes/model/tangent_frames.h).
#pragma once

#include "pipeline/stats.h"
#include "pipeline/techniques/light_pass_cache.h"
#include "pipeline/techniques/pbr/environment.h"
#include "pipeline/techniques/pbr/punctual_light.h"
#include "raster/texture.h"
#include "scenes/model/model.h"
#include "scenes/model/model_framing.h"
#include "scenes/model/model_shaders.h"
#include "scenes/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rk {

// The stage's sun shines from the upper left front — the direction its light travels in — so
// that from the automatic camera (front right) the shadows fall to the right of and behind the
// model, where they can be seen.
inline const glm::vec3 stage_sun_direction = glm::normalize(glm::vec3(0.5f, -1.0f, -0.4f));

// With --stage, shadows are cast by the sun (the file's first directional light that shines
// downwards, else the stage's own) and by the file's first four point and spot lights, in the
// file's order (further ones and other directional lights shine unshadowed): a spot light has one
// perspective map of 1024², a point light (or a spot wider than 60°) a cube of six 1024² faces, so
// each shadowed point light costs six depth passes of the model and 24 MiB.
inline constexpr int max_shadowed_point_lights = 4;

struct ModelRenderOptions {
    bool stage = false;  // ground plane, sun and shadows
    // Extra AOV passes. The depth AOV needs none: it is the colour pass's depth buffer.
    bool normal_aov = false;                    // channels N.X, N.Y, N.Z
    bool position_aov = false;                  // P.X, P.Y, P.Z
    bool albedo_aov = false;                    // albedo.R, albedo.G, albedo.B
    int threads = 0;                            // 0 = one per hardware thread
    // Multisample anti-aliasing of the colour pass: 1, 2, 4 or 8 samples per pixel, resolved with
    // a box filter (raster/multisample_resolve.h); depth and the AOVs hold sample 0.
    int samples = 1;
    // glTF MASK materials through alpha to coverage instead of a cut at each pixel centre: their
    // cut-out edges anti-aliased like triangle edges (model_shaders.h). Needs samples > 1.
    bool alpha_to_coverage = false;
    glm::vec3 background{0.13f, 0.14f, 0.16f};  // linear, straight; the frame's clear colour
    float background_alpha = 1.0f;              // 0: transparent (the colour's alpha is the coverage)
    // Image-based lighting: the environment (null = pbr::default_studio_environment()), scaled
    // by the intensity (0 = no image light), turned by the rotation about +Y.
    const pbr::PrefilteredEnvironment* environment = nullptr;
    float environment_intensity = 1.0f;
    float environment_rotation_degrees = 0.0f;
};

class ModelRenderer {
public:
    // Builds the vertex arrays and the textures (decoded, with mipmaps) once, for every frame.
    // Keeps no reference to `model`.
    explicit ModelRenderer(const Model& model);

    // width, height: 1..max_image_size (Image2D checks). Throws std::invalid_argument otherwise.
    RenderedFrame render(const ModelView& view, int width, int height, const ModelRenderOptions& options) const;

    // The instances' world matrices for the next frames (an animation's pose: model_animation.h),
    // the same meshes in the same order as the model's instances.
    void set_instances(std::vector<MeshInstance> instances) { instances_ = std::move(instances); }

    const BoundingSphere& bounds() const { return sphere_; }
    // How far from the model's centre the stage's ground reaches (for the far plane).
    float stage_reach() const { return 8.0f * sphere_.radius; }

    // Internals shared by the .cpp's helpers.
    struct PreparedMesh {
        std::vector<ModelVertex> vertices;
        std::vector<std::uint32_t> indices;
        int material = -1;       // index into materials_, -1 = default (white, opaque)
        glm::vec3 centre{0.0f};  // of the object-space bounds, for sorting BLEND draws
    };
    struct PreparedTexture {
        Texture2D<glm::vec4> texture;
        Sampler sampler;
    };

private:
    SurfaceMaterial surface_material(const Material& m) const;

    std::vector<PreparedMesh> meshes_;
    std::vector<pbr::PunctualLight> lights_;  // the file's KHR_lights_punctual, world space
    std::vector<MeshInstance> instances_;
    std::vector<Material> materials_;  // the model's, then the default material
    std::vector<PreparedTexture> textures_;
    glm::vec3 bounds_min_{0.0f}, bounds_max_{0.0f};
    BoundingSphere sphere_;
    // The last shadow maps and what they were rendered from, for the next frame of a sequence
    // (shared by copies: their meshes live elsewhere, so their keys differ): [0] the sun's, then
    // six per shadowed point or spot light (a spot light uses the first of its six).
    std::shared_ptr<std::vector<LightPassCache>> shadow_caches_ =
        std::make_shared<std::vector<LightPassCache>>(1 + 6 * max_shadowed_point_lights);
    // The colour pass's multisample colour and depth images, kept for the next frame of the same
    // size: allocating and page-faulting samples × 20 bytes per pixel each frame cost more than
    // the multisampling itself (tools/bench/bench_msaa.cpp). The pass clears them.
    struct MultisampleImages {
        std::mutex mutex;  // one render at a time uses them
        Image2D<glm::vec4> color;
        Image2D<float> depth;
    };
    std::shared_ptr<MultisampleImages> multisample_ = std::make_shared<MultisampleImages>();
};

}  // namespace rk
