// Renders the oracle's draw lists (tests/oracle/gl_oracle.h) with rasterkit, so a test can
// describe one frame once and compare what rasterkit and OpenGL make of it pixel by pixel.
// The mapping of each GL enum to rasterkit's state is spelled out here, in one place.
#pragma once

#include "gl_enums.h"
#include "oracle/gl_oracle.h"
#include "pipeline/render_pass.h"
#include "raster/multisample_resolve.h"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk::test {

using oracle::GlDraw;
using oracle::GlFrame;
using oracle::GlFrameSpec;
using oracle::GlVertex;

inline RenderState state_from_gl(const GlDraw& d, int width, int height) {
    RenderState s;
    Viewport& vp = s.raster.viewport;
    vp.x = d.viewport[0];
    vp.y = d.viewport[1];
    vp.width = d.viewport[2] < 0 ? width : d.viewport[2];
    vp.height = d.viewport[3] < 0 ? height : d.viewport[3];
    vp.depth_near = d.depth_range[0];
    vp.depth_far = d.depth_range[1];
    s.raster.scissor_test = d.scissor;
    s.raster.scissor = PixelRect{d.scissor_box[0], d.scissor_box[1], d.scissor_box[0] + d.scissor_box[2],
                                 d.scissor_box[1] + d.scissor_box[3]};
    if (d.cull) s.raster.cull = d.cull_face == 0x0404 ? CullFace::front : d.cull_face == 0x0405 ? CullFace::back
                                                                                                 : CullFace::front_and_back;
    s.raster.front_face = d.front_face == 0x0900 ? FrontFace::cw : FrontFace::ccw;
    s.raster.depth_clamp = d.depth_clamp;
    s.raster.polygon_offset = PolygonOffset{d.polygon_offset, d.offset_factor, d.offset_units, d.offset_clamp};
    s.depth = DepthState{d.depth_test, compare_from_gl(d.depth_func), d.depth_write};
    s.blend.enabled = d.blend;
    s.blend.equation_rgb = equation_from_gl(d.equation_rgb);
    s.blend.equation_alpha = equation_from_gl(d.equation_alpha);
    s.blend.src_factor_rgb = factor_from_gl(d.src_rgb);
    s.blend.dst_factor_rgb = factor_from_gl(d.dst_rgb);
    s.blend.src_factor_alpha = factor_from_gl(d.src_alpha);
    s.blend.dst_factor_alpha = factor_from_gl(d.dst_alpha);
    s.blend.constant_color = glm::vec4(d.blend_color[0], d.blend_color[1], d.blend_color[2], d.blend_color[3]);
    s.blend.write_mask = glm::bvec4(d.color_mask[0], d.color_mask[1], d.color_mask[2], d.color_mask[3]);
    for (std::size_t i = 0; i < 3; ++i) {
        const bool* m = d.extra_color_mask[i];
        s.blend.extra_write_mask[i] = glm::bvec4(m[0], m[1], m[2], m[3]);
    }
    s.clip_distance_count = d.clip_distances;
    s.provoking_first = d.provoking_first;
    return s;
}

template <Interpolation I>
struct ColorPair {
    glm::vec4 color0, color1;
    static constexpr std::array<Interpolation, 8> interpolation = {I, I, I, I, I, I, I, I};
};

// gl_Position = position; gl_ClipDistance = clip_distance; colours passed through.
template <Interpolation I>
struct PassThroughVS {
    using Varyings = ColorPair<I>;
    void operator()(const GlVertex& in, VertexOut<Varyings>& out) const {
        out.position = in.position;
        for (int i = 0; i < 8; ++i) out.clip_distance[i] = in.clip_distance[i];
        out.varyings.color0 = in.color0;
        out.varyings.color1 = in.color1;
    }
};

template <Interpolation I>
struct PassThroughFS {
    // The oracle tests draw every blend state and into multisample framebuffers: every fragment
    // stage is compiled, so each is compared with GL.
    static constexpr BlendPaths blend_paths = all_blend_paths;
    static constexpr bool multisample = true;
    void operator()(const ColorPair<I>& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = in.color0;
        out.color1 = in.color1;
    }
};

template <Interpolation I>
void draw_one(RenderPass& pass, const GlDraw& d, const RenderState& s) {
    pass.draw(std::span<const GlVertex>(d.vertices), {}, PassThroughVS<I>{}, PassThroughFS<I>{}, s);
}

// rasterkit's version of GlOracle::render.
inline GlFrame render_rk(const GlFrameSpec& spec, const std::vector<GlDraw>& draws, int threads = 0,
                         PassStats* stats = nullptr) {
    // Float targets as GL_RGBA32F; unorm8 / srgb8 as GL_RGBA8 / GL_SRGB8_ALPHA8, read back like
    // the oracle does: the stored byte b as b / 255 (sRGB bytes stay encoded).
    RenderTarget target(spec.width, spec.height);
    Image2D<Rgba8> color8;
    Framebuffer fb = target.fb();
    if (spec.unorm8 || spec.srgb8) {
        color8 = Image2D<Rgba8>(spec.width, spec.height);
        fb.color = nullptr;
        fb.color8 = &color8;
        fb.srgb8 = spec.srgb8;
    }
    RenderPass pass(fb, threads);
    pass.clear(spec.clear_color, spec.clear_depth);
    for (const GlDraw& d : draws) {
        if (!d.fragment_source.empty()) throw std::invalid_argument("render_rk: custom fragment shaders are not mirrored");
        const RenderState s = state_from_gl(d, spec.width, spec.height);
        switch (d.interpolation) {
            case oracle::Interpolation::smooth: draw_one<Interpolation::smooth>(pass, d, s); break;
            case oracle::Interpolation::noperspective: draw_one<Interpolation::noperspective>(pass, d, s); break;
            case oracle::Interpolation::flat: draw_one<Interpolation::flat>(pass, d, s); break;
        }
    }
    pass.finish();
    if (stats) *stats = pass.stats();
    GlFrame f;
    f.width = spec.width;
    f.height = spec.height;
    if (fb.color8) {
        f.color.resize(color8.texels.size());
        for (std::size_t i = 0; i < f.color.size(); ++i) f.color[i] = rgba8_to_vec4(color8.texels[i]);
    } else {
        f.color.assign(target.color.texels.begin(), target.color.texels.end());
    }
    f.depth.assign(target.depth.texels.begin(), target.depth.texels.end());
    return f;
}

// rasterkit's version of GlOracle::render_multisample: the draws into a framebuffer of `samples`
// samples per pixel, every sample read back in the oracle's layout, and the box resolve.
inline oracle::GlMultisampleFrame render_rk_multisample(const GlFrameSpec& spec, int samples,
                                                        const std::vector<GlDraw>& draws, int threads = 0) {
    const int w = spec.width, h = spec.height;
    Image2D<glm::vec4> color = multisample_image(w, h, samples, glm::vec4(0.0f));
    Image2D<Rgba8> color8;
    Image2D<float> depth = multisample_image(w, h, samples, 1.0f);
    Framebuffer fb{&color, &depth};
    fb.samples = samples;
    if (spec.unorm8) {
        color8 = multisample_image(w, h, samples, Rgba8{});
        fb.color = nullptr;
        fb.color8 = &color8;
    }
    RenderPass pass(fb, threads);
    pass.clear(spec.clear_color, spec.clear_depth);
    for (const GlDraw& d : draws) {
        if (!d.fragment_source.empty()) throw std::invalid_argument("render_rk: custom fragment shaders are not mirrored");
        const RenderState s = state_from_gl(d, w, h);
        switch (d.interpolation) {
            case oracle::Interpolation::smooth: draw_one<Interpolation::smooth>(pass, d, s); break;
            case oracle::Interpolation::noperspective: draw_one<Interpolation::noperspective>(pass, d, s); break;
            case oracle::Interpolation::flat: draw_one<Interpolation::flat>(pass, d, s); break;
        }
    }
    pass.finish();
    oracle::GlMultisampleFrame f;
    f.width = w;
    f.height = h;
    f.samples = samples;
    const SamplePattern pattern = sample_pattern(samples);
    for (int s = 0; s < samples; ++s)
        f.positions.emplace_back(pattern.at[std::size_t(s)].sx / 16.0f, pattern.at[std::size_t(s)].sy / 16.0f);
    f.sample_depth.assign(depth.texels.begin(), depth.texels.end());
    f.resolved.width = w;
    f.resolved.height = h;
    if (spec.unorm8) {
        for (const Rgba8& c : color8.texels) f.sample_color.push_back(rgba8_to_vec4(c));
        Image2D<Rgba8> out(w, h);
        resolve_box(color8, samples, false, out);
        for (const Rgba8& c : out.texels) f.resolved.color.push_back(rgba8_to_vec4(c));
    } else {
        f.sample_color.assign(color.texels.begin(), color.texels.end());
        Image2D<glm::vec4> out(w, h);
        resolve_box(color, samples, out);
        f.resolved.color.assign(out.texels.begin(), out.texels.end());
    }
    return f;
}

inline oracle::GlOracle& gl() {
    try {
        return oracle::GlOracle::instance();
    } catch (const std::exception& e) {
        FAIL("the OpenGL oracle is unavailable: " << std::string(e.what()));
        throw;
    }
}

// Window (pixel) coordinates → clip coordinates with w = 1 for a viewport of size w × h at 0.
inline glm::vec4 clip_from_window(double x, double y, double z_ndc, int width, int height) {
    return glm::vec4(float(x / width * 2.0 - 1.0), float(y / height * 2.0 - 1.0), float(z_ndc), 1.0f);
}

inline GlVertex vertex(glm::vec4 p, glm::vec4 c = glm::vec4(1.0f)) {
    GlVertex v;
    v.position = p;
    v.color0 = c;
    return v;
}

// A draw blending with GL_ONE, GL_ONE (RGB and alpha): every fragment's colour adds up, so a
// frame counts how often each pixel (or sample) was covered.
inline GlDraw additive_draw() {
    GlDraw d;
    d.blend = true;
    d.src_rgb = d.dst_rgb = d.src_alpha = d.dst_alpha = 1;  // GL_ONE
    return d;
}

// Number of pixels whose colours differ (exactly, per channel).
inline int count_color_mismatches(const GlFrame& a, const GlFrame& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) n += a.color[i] != b.color[i];
    return n;
}

// Prints the first mismatches, to make a failure readable.
inline std::string describe_mismatches(const GlFrame& rk_frame, const GlFrame& gl_frame, int max = 8) {
    std::ostringstream s;
    int shown = 0;
    for (int y = 0; y < rk_frame.height && shown < max; ++y)
        for (int x = 0; x < rk_frame.width && shown < max; ++x) {
            const glm::vec4 a = rk_frame.color_at(x, y), b = gl_frame.color_at(x, y);
            if (a == b) continue;
            s << "(" << x << "," << y << ") rk " << a.r << "," << a.g << "," << a.b << "," << a.a << " gl " << b.r
              << "," << b.g << "," << b.b << "," << b.a << "\n";
            ++shown;
        }
    return s.str();
}

}  // namespace rk::test
