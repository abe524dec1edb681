// The OpenGL oracle: renders the same primitives with the same state through a real OpenGL 4.5
// implementation (Mesa llvmpipe, headless through EGL surfaceless) and reads the result back,
// so rasterkit's frames can be compared with GL's pixel by pixel.
//
// This header knows nothing of rasterkit: state is given with raw GL enum values (GLenum as
// unsigned), so a test maps rasterkit's enums to GL's explicitly and the mapping is visible.
// All images are returned in GL order: row 0 is the bottom row (glReadPixels order).
//
// Errors: std::invalid_argument for input GL would reject or leave undefined (a vertex count
// that is not a multiple of 3, clip_distances outside [0, 8], a SRC1 blend factor without
// dual_source, unorm8 together with srgb8, a target size outside [1, GL_MAX_RENDERBUFFER_SIZE],
// GlTexture levels of the wrong size, a lookup kind that does not match GlTexture::compare);
// std::runtime_error for everything GL reports (context creation, shader compile/link errors
// with the info log, GL errors, incomplete framebuffers).
// Threads: calls are serialised by a mutex; the context is current only during a call, so any
// thread may use the oracle.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace rk::oracle {

// One vertex as the vertex shader receives it: the clip-space position is given directly
// (the vertex shader is gl_Position = position), plus two colours and clip distances.
struct GlVertex {
    glm::vec4 position{0, 0, 0, 1};  // clip space
    glm::vec4 color0{1, 1, 1, 1};    // -> fragment output index 0 (location 0)
    glm::vec4 color1{0, 0, 0, 0};    // -> fragment output index 1 (dual-source "Source Color 1")
    float clip_distance[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // gl_ClipDistance[i], i < GlDraw::clip_distances
};

enum class Interpolation { smooth, noperspective, flat };

struct GlTexture;  // below: the texture of sample(), also bindable to a draw (GlDraw::texture)

// Per-draw state, with GL's defaults. Enum fields hold GL enum values.
struct GlDraw {
    std::vector<GlVertex> vertices;    // non-indexed, as `primitive` assembles them
    unsigned primitive = 0x0004;       // GL_TRIANGLES; GL_POINTS (size 1) and GL_LINES (width 1) too
    int viewport[4] = {0, 0, -1, -1};  // x, y, w, h; w or h < 0 = (0, 0, width, height)
    float depth_range[2] = {0.0f, 1.0f};
    bool depth_test = false;
    unsigned depth_func = 0x0201;  // GL_LESS
    bool depth_write = true;       // GL writes depth only while depth_test is on (GL 4.5 §17.3.5)
    bool depth_clamp = false;
    bool cull = false;
    unsigned cull_face = 0x0405;   // GL_BACK
    unsigned front_face = 0x0901;  // GL_CCW
    bool polygon_offset = false;   // GL_POLYGON_OFFSET_FILL
    float offset_factor = 0.0f, offset_units = 0.0f, offset_clamp = 0.0f;  // glPolygonOffsetClamp
    int clip_distances = 0;        // gl_ClipDistance[0..n-1] enabled (GL_CLIP_DISTANCE0 + i)
    bool scissor = false;
    int scissor_box[4] = {0, 0, 0, 0};
    Interpolation interpolation = Interpolation::smooth;  // qualifier of both colours
    bool provoking_first = false;  // GL_FIRST_VERTEX_CONVENTION instead of GL's default LAST
    // Blending (GL_BLEND on draw buffer 0); color1 is bound as index 1 when dual_source is set.
    bool blend = false;
    unsigned equation_rgb = 0x8006, equation_alpha = 0x8006;  // GL_FUNC_ADD
    unsigned src_rgb = 1, dst_rgb = 0, src_alpha = 1, dst_alpha = 0;  // GL_ONE, GL_ZERO
    float blend_color[4] = {0, 0, 0, 0};
    bool dual_source = false;
    bool color_mask[4] = {true, true, true, true};  // glColorMaski(0, ...)
    // glColorMaski(1 + i, ...): the masks of the extra draw buffers (GlFrameSpec::extra_draw_buffers).
    bool extra_color_mask[3][4] = {{true, true, true, true}, {true, true, true, true}, {true, true, true, true}};
    // Optional: a complete GLSL 4.50 fragment shader replacing the built-in one. It receives
    // `in vec4 v_color0; in vec4 v_color1;` (with the qualifier above) and must declare its own
    // outputs. Used for gl_FragCoord / gl_FragDepth / discard cases.
    // Exactly: the source must begin with its `#version 450 core` line; the oracle inserts
    //   <smooth|noperspective|flat> in vec4 v_color0;  <same> in vec4 v_color1;
    // right after that line (followed by a #line, so compiler messages keep the source's line
    // numbers), so the source must NOT declare v_color0 / v_color1 itself. It declares
    //   layout(location = 0) out vec4 <name>;                (or location = 0, index = 0)
    // and, when dual_source is set, also `layout(location = 0, index = 1) out vec4 <name>;`.
    // Programs are cached by (interpolation, clip_distances, dual_source, source text).
    std::string fragment_source;
    // Optional: a texture bound to texture unit 0 during this draw, for a custom fragment_source
    // that declares it, e.g. `layout(binding = 0) uniform sampler2DShadow u_shadow_map;` (a
    // depth32f GlTexture with compare = true) or `uniform sampler2D`. Uploaded per draw with all
    // its sampler state, as sample() uploads its texture; shared so that copying draws is cheap.
    std::shared_ptr<const GlTexture> texture;
};

struct GlFrameSpec {
    int width = 64, height = 64;
    bool unorm8 = false;  // GL_RGBA8 colour target instead of GL_RGBA32F
    bool srgb8 = false;   // GL_SRGB8_ALPHA8 (with GL_FRAMEBUFFER_SRGB enabled) instead
    glm::vec4 clear_color{0, 0, 0, 0};
    float clear_depth = 1.0f;
    // Multiple render targets: GL_COLOR_ATTACHMENT1..n (GL_RGBA32F) as draw buffers 1..n
    // (glDrawBuffers), each cleared to its extra_clear_color (glClearBufferfv). GL leaves a draw
    // buffer that the fragment shader does not write undefined (GL 4.5 §17.4.1), so draws into
    // such a frame need a fragment_source that declares layout(location = 1 .. n) outputs.
    int extra_draw_buffers = 0;  // 0 .. 3
    glm::vec4 extra_clear_color[3] = {};
};

struct GlFrame {
    int width = 0, height = 0;
    // width*height, row 0 = bottom. GL_RGBA32F: the stored floats. unorm8 and srgb8 targets: the
    // stored byte b as b / 255.0f (exactly, GL 4.5 §2.3.5.1); an sRGB target returns the sRGB-
    // encoded bytes (not decoded back to linear; alpha is linear).
    std::vector<glm::vec4> color;
    std::vector<float> depth;      // width*height, GL_DEPTH_COMPONENT32F values
    std::vector<glm::vec4> extra_color[3];  // draw buffers 1..extra_draw_buffers, as `color`
    const glm::vec4& color_at(int x, int y) const { return color[static_cast<size_t>(y) * width + x]; }
    float depth_at(int x, int y) const { return depth[static_cast<size_t>(y) * width + x]; }
};

// ---- Texture sampling through GL (for sampler tests) ----
enum class TexelFormat { rgba32f, r32f, depth32f };

struct GlTexture {
    TexelFormat format = TexelFormat::rgba32f;
    // levels[0] is the base level; each level is width_l*height_l texels, row 0 = t=0, with
    // width_l = max(1, width >> l). BASE_LEVEL = 0 and MAX_LEVEL = levels.size() - 1, so any
    // min filter sees a complete texture made of exactly these levels.
    // For r32f and depth32f only .r of each texel is used (depth32f values are clamped to [0, 1]
    // by GL on upload).
    std::vector<std::vector<glm::vec4>> levels;
    int width = 0, height = 0;    // of level 0
    unsigned wrap_s = 0x2901, wrap_t = 0x2901;  // GL_REPEAT
    unsigned min_filter = 0x2600, mag_filter = 0x2600;  // GL_NEAREST
    glm::vec4 border_color{0, 0, 0, 0};
    bool compare = false;         // GL_TEXTURE_COMPARE_MODE = GL_COMPARE_REF_TO_TEXTURE (depth32f)
    unsigned compare_func = 0x0203;  // GL_LEQUAL
};

// One lookup. Kind selects the GLSL call:
//   texture_lod:  textureLod(sampler2D, uv, lod)
//   texture_grad: textureGrad(sampler2D, uv, dPdx, dPdy)
//   texture_proj: textureProj(sampler2D, vec3(uv*q, q)) at lod 0 (textureProjLod)
//   shadow:       texture(sampler2DShadow, vec3(uv, ref)) at lod 0 (textureLod semantics)
// Kind::shadow needs GlTexture::compare = true and every other kind needs it false. Each lookup
// is evaluated with an explicit LOD, never with implicit derivatives.
struct GlSample {
    enum class Kind { texture_lod, texture_grad, texture_proj, shadow } kind = Kind::texture_lod;
    glm::vec2 uv{0, 0};
    float lod = 0.0f;
    glm::vec2 dPdx{0, 0}, dPdy{0, 0};
    float q = 1.0f;
    float ref = 0.0f;
};

// A multisample frame (render_multisample): every sample of colour and depth, read back through
// texelFetch of GL_TEXTURE_2D_MULTISAMPLE textures, and the glBlitFramebuffer resolve.
struct GlMultisampleFrame {
    int width = 0, height = 0, samples = 0;
    // Sample s of pixel (x, y) at index (y·width + x)·samples + s (rasterkit's interleaved
    // layout). Colour as GlFrame::color holds it (RGBA8: the stored byte b as b / 255).
    std::vector<glm::vec4> sample_color;
    std::vector<float> sample_depth;
    std::vector<glm::vec2> positions;  // glGetMultisamplefv(GL_SAMPLE_POSITION, s), in the pixel
    GlFrame resolved;  // colour blitted into a single-sample target of the same format (depth unset)
};

class GlOracle {
public:
    // The process-wide context, created on first use. Throws std::runtime_error with a message
    // that says what failed (no EGL display, no surfaceless platform, no 4.5 core context, ...).
    static GlOracle& instance();

    std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

    // Clears, then executes the draws in order into one framebuffer, then reads colour and depth.
    GlFrame render(const GlFrameSpec& frame, const std::vector<GlDraw>& draws);

    // The sample counts GL_TEXTURE_2D_MULTISAMPLE supports for the frame's colour format
    // (glGetInternalformativ(GL_SAMPLES)), highest first.
    std::vector<int> sample_counts(const GlFrameSpec& frame);
    // render() into multisample colour and GL_DEPTH_COMPONENT32F textures of `samples` samples
    // (fixed sample locations, GL_MULTISAMPLE on). RGBA32F and RGBA8 only, no extra draw buffers
    // (std::invalid_argument otherwise); a count GL lacks is a std::runtime_error.
    GlMultisampleFrame render_multisample(const GlFrameSpec& frame, int samples, const std::vector<GlDraw>& draws);

    // Samples the texture once per entry (each lookup is one fragment) and returns the results
    // in order (for shadow lookups the result is in .r: (result, 0, 0, 1); r32f and depth32f
    // without compare return GL's (r, 0, 0, 1)).
    std::vector<glm::vec4> sample(const GlTexture& texture, const std::vector<GlSample>& samples);

    GlOracle(const GlOracle&) = delete;
    GlOracle& operator=(const GlOracle&) = delete;
    ~GlOracle();

private:
    GlOracle();
    struct Impl;
    Impl* impl_;
};

}  // namespace rk::oracle
