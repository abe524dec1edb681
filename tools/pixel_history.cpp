#include "tools/pixel_history.h"

#include "tools/output/image_output.h"
#include "tools/cli_errors.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <cstdio>
#include <set>
#include <sstream>
#include <tuple>

namespace rk::cli {

namespace {

using nlohmann::json;

// Floats with enough digits to read back the same bits.
std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v));
    return buf;
}
std::string vec(const glm::vec4& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g, %.9g)", double(v.x), double(v.y), double(v.z), double(v.w));
    return buf;
}
json jvec(const glm::vec4& v) { return json::array({v.x, v.y, v.z, v.w}); }

const char* factor_name(BlendFactor f) {
    static const char* const names[] = {"GL_ZERO",
                                        "GL_ONE",
                                        "GL_SRC_COLOR",
                                        "GL_ONE_MINUS_SRC_COLOR",
                                        "GL_DST_COLOR",
                                        "GL_ONE_MINUS_DST_COLOR",
                                        "GL_SRC_ALPHA",
                                        "GL_ONE_MINUS_SRC_ALPHA",
                                        "GL_DST_ALPHA",
                                        "GL_ONE_MINUS_DST_ALPHA",
                                        "GL_CONSTANT_COLOR",
                                        "GL_ONE_MINUS_CONSTANT_COLOR",
                                        "GL_CONSTANT_ALPHA",
                                        "GL_ONE_MINUS_CONSTANT_ALPHA",
                                        "GL_SRC_ALPHA_SATURATE",
                                        "GL_SRC1_COLOR",
                                        "GL_ONE_MINUS_SRC1_COLOR",
                                        "GL_SRC1_ALPHA",
                                        "GL_ONE_MINUS_SRC1_ALPHA"};
    return names[static_cast<int>(f)];
}
const char* equation_name(BlendEquation e) {
    static const char* const names[] = {"GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN",
                                        "GL_MAX"};
    return names[static_cast<int>(e)];
}

// The targets other passes' lookups of the pixel's fragments point at: the texels a shadow
// lookup compared (in the light pass, a depth-only pass of the map's size) and a reflection
// fetch read (in the pass that rendered the map), the four heaviest of each lookup.
std::vector<TraceTarget> lookup_targets(const PixelTrace& trace) {
    std::vector<TraceTarget> out = trace.targets();
    const auto has = [&](const TraceTarget& t) {
        return std::any_of(out.begin(), out.end(), [&](const TraceTarget& o) {
            return o.width == t.width && o.height == t.height && o.x == t.x && o.y == t.y &&
                   o.depth_only == t.depth_only;
        });
    };
    for (const FragmentRecord& f : trace.fragments()) {
        if (f.target != 0) continue;
        for (const LookupEvent& e : f.lookups) {
            std::vector<TexelRead> texels = e.texels;
            std::stable_sort(texels.begin(), texels.end(),
                             [](const TexelRead& a, const TexelRead& b) { return a.weight > b.weight; });
            if (texels.size() > 4) texels.resize(4);
            for (const TexelRead& t : texels) {
                if (t.border || t.weight <= 0.0f) continue;
                TraceTarget target{e.width, e.height, t.texel.x, t.texel.y, e.kind == "shadow",
                                   e.kind == "shadow" ? "shadow lookup" : "texture fetch"};
                if (!has(target)) out.push_back(target);
            }
        }
    }
    return out;
}

std::unique_ptr<PixelTrace> traced_render(const std::function<RenderedFrame()>& render, std::vector<TraceTarget> targets,
                                          RenderedFrame& frame) {
    auto trace = std::make_unique<PixelTrace>(std::move(targets));
    const PixelTraceScope scope(*trace);
    frame = render();
    return trace;
}

std::string target_text(const PixelHistory& h, int k) {
    const TraceTarget& t = h.trace->targets()[std::size_t(k)];
    if (k == 0) return "pixel (" + std::to_string(h.x) + ", " + std::to_string(h.y) + ")";
    return "texel (" + std::to_string(t.x) + ", " + std::to_string(t.y) + ") of a " + std::to_string(t.width) + "x" + std::to_string(t.height) + " map (" + t.why + ")";
}

const DrawRecord* draw_of(const PixelTrace& trace, int pass, int draw) {
    for (const DrawRecord& d : trace.draws())
        if (d.pass == pass && d.draw == draw) return &d;
    return nullptr;
}

}  // namespace

const char* compare_name(CompareFunc f) {
    static const char* const names[] = {"GL_NEVER",   "GL_LESS",     "GL_EQUAL",  "GL_LEQUAL",
                                        "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"};
    return names[static_cast<int>(f)];
}

std::string blend_calls(const BlendState& b) {
    if (!b.enabled) return "glDisable(GL_BLEND)";
    std::string s = "glEnable(GL_BLEND); glBlendFuncSeparate(" + std::string(factor_name(b.src_factor_rgb)) + ", " +
                    factor_name(b.dst_factor_rgb) + ", " + factor_name(b.src_factor_alpha) + ", " +
                    factor_name(b.dst_factor_alpha) + "); ";
    if (b.equation_rgb == b.equation_alpha)
        s += "glBlendEquation(" + std::string(equation_name(b.equation_rgb)) + ")";
    else
        s += "glBlendEquationSeparate(" + std::string(equation_name(b.equation_rgb)) + ", " +
             equation_name(b.equation_alpha) + ")";
    if (b.constant_color != glm::vec4(0.0f))
        s += "; glBlendColor" + vec(b.constant_color);
    return s;
}

void check_pixel_in_frame(int x, int y, int width, int height) {
    if (x < 0 || y < 0 || x >= width || y >= height)
        throw UsageError("--pixel " + std::to_string(x) + "," + std::to_string(y) + ": outside the " +
                         std::to_string(width) + "x" + std::to_string(height) + " frame (x 0.." +
                         std::to_string(width - 1) + ", y 0.." + std::to_string(height - 1) + ", top-left origin)");
}

PixelHistory explain_pixel(const std::function<RenderedFrame()>& render, const std::string& source, int width,
                           int height, int x, int y) {
    check_pixel_in_frame(x, y, width, height);
    PixelHistory h;
    h.source = source;
    h.width = width;
    h.height = height;
    h.x = x;
    h.y = y;
    h.window_y = height - 1 - y;
    const std::vector<TraceTarget> first{{width, height, x, h.window_y, false, "the pixel"}};
    h.trace = traced_render(render, first, h.frame);
    // Second render: with the texels the pixel's lookups read traced too.
    const std::vector<TraceTarget> all = lookup_targets(*h.trace);
    if (all.size() > first.size()) h.trace = traced_render(render, all, h.frame);
    if (h.frame.color.width != width || h.frame.color.height != height)
        throw std::runtime_error("the frame is " + std::to_string(h.frame.color.width) + "x" +
                                 std::to_string(h.frame.color.height) + ", not the requested size");
    h.frame_color = h.frame.color.at(x, h.window_y);
    // The pass the frame's colour comes from: the last whose colour at the pixel is the frame's
    // (a scene copies its camera pass's attachment into the frame, and may run passes into other
    // images after it, such as an AOV's). None: the colour is made after the passes; then the
    // last pass that wrote colour at the pixel is shown.
    for (const PassRecord& p : h.trace->passes())
        for (std::size_t k = 0; k < p.targets.size(); ++k)
            if (p.targets[k] == 0 && p.finished && std::memcmp(&p.final_color[k], &h.frame_color, sizeof h.frame_color) == 0) {
                h.final_pass = p.index;
                h.final_color = p.final_color[k];
                h.direct = true;
            }
    if (!h.direct)
        for (const FragmentRecord& f : h.trace->fragments())
            if (f.target == 0 && f.color_written) {
                h.final_pass = f.pass;
                h.final_color = f.after;
            }
    return h;
}

// ---- Text ---------------------------------------------------------------------------------------

std::string history_text(const PixelHistory& h) {
    std::ostringstream o;
    const PixelTrace& tr = *h.trace;
    o << "Pixel (" << h.x << ", " << h.y << ") of " << h.source << ", " << h.width << "x" << h.height
      << " (window coordinates (" << h.x << ", " << h.window_y << "), centre (" << num(h.x + 0.5f) << ", "
      << num(h.window_y + 0.5f) << "))\n";
    o << "Frame colour " << vec(h.frame_color) << " (linear, premultiplied)\n";
    if (h.direct)
        o << "  = the colour attachment of pass " << h.final_pass << " after it\n";
    else if (h.final_pass >= 0)
        o << "  made after the passes (a composite or a visualisation); the last colour written at the pixel: "
          << vec(h.final_color) << " (pass " << h.final_pass << ")\n";
    else
        o << "  no pass of this size drew at the pixel (single-sample passes only are traced)\n";
    o << "\nThe frame's passes:";
    for (const PassReport& p : h.frame.passes) o << " " << p.name << ";";
    o << "\n";
    for (const PassRecord& p : tr.passes()) {
        o << "\n== Pass " << p.index << ": " << p.width << "x" << p.height << ", "
          << (p.color ? "RGBA32F colour" : p.color8 ? (p.srgb8 ? "SRGB8_ALPHA8 colour" : "RGBA8 colour") : "depth only")
          << (p.depth && (p.color || p.color8) ? " + depth" : "")
          << (p.color || p.color8 ? "" : " (a light pass: a shadow map)")
          << "\n";
        for (std::size_t k = 0; k < p.targets.size(); ++k) {
            const int t = p.targets[k];
            o << "-- " << target_text(h, t) << "\n";
            for (const PrimitiveRecord& r : tr.primitives()) {
                if (r.pass != p.index || r.target != t) continue;
                const DrawRecord* d = draw_of(tr, r.pass, r.draw);
                o << "   draw " << r.draw << " [" << (d ? d->label : "?") << "] primitive " << r.primitive << ": "
                  << r.outcome;
                if (!r.detail.empty()) o << " — " << r.detail;
                if (r.clipped) o << "; clipped by " << r.clipped_by;
                if (!r.removed_by.empty()) o << "; at this pixel the " << r.removed_by << " plane removes it";
                o << "\n";
            }
            for (const FragmentRecord& f : tr.fragments()) {
                if (f.pass != p.index || f.target != t) continue;
                const DrawRecord* d = draw_of(tr, f.pass, f.draw);
                o << "   fragment: draw " << f.draw << " [" << (d ? d->label : "?") << "] primitive " << f.primitive
                  << " (record " << f.record << ", " << (f.front_facing ? "front" : "back") << " face)\n";
                o << "     window depth " << num(f.z);
                if (f.shaded) o << ", 1/w " << num(f.inv_w);
                o << "\n";
                if (!f.varyings.empty()) {
                    o << "     varyings";
                    for (float v : f.varyings) o << " " << num(v);
                    o << "\n";
                }
                if (f.depth_tested)
                    o << "     " << (f.early_depth ? "early" : "late") << " depth test "
                      << compare_name(d ? d->state.depth.func : CompareFunc::less) << ": fragment "
                      << num(f.depth_tested_value) << " vs stored " << num(f.depth_stored) << " -> "
                      << (f.depth_passed ? "passed" : "failed")
                      << (f.depth_passed && d && d->state.depth.write ? ", depth written" : "")
                      << "\n";
                else if (d && !d->depth_only)
                    o << "     no depth test\n";
                for (const LookupEvent& e : f.lookups) {
                    o << "     " << e.kind << " lookup (" << e.filter << ") of a " << e.width << "x" << e.height
                      << " map at st (" << num(e.st.x) << ", " << num(e.st.y) << ")";
                    if (e.kind == "shadow") o << ", D_ref " << num(e.d_ref);
                    o << " -> " << (e.kind == "shadow" ? num(e.result.x) : vec(e.result)) << "\n";
                    for (const TexelRead& t : e.texels) {
                        o << "       texel (" << t.texel.x << ", " << t.texel.y << ") weight " << num(t.weight) << ": ";
                        if (e.kind == "shadow")
                            o << "D_t " << num(t.value.x) << (t.passed > 0.5f ? " >= " : " < ") << "D_ref"
                              << (t.passed > 0.5f ? " (lit)" : " (shadowed)") << ", D_ref - D_t = "
                              << num(e.d_ref - t.value.x);
                        else
                            o << vec(t.value);
                        if (t.border) o << " (border)";
                        o << "\n";
                    }
                }
                if (f.shaded) {
                    o << "     shader: colour0 " << vec(f.color0);
                    if (d && (d->state.blend.src_factor_rgb >= BlendFactor::src1_color ||
                              d->state.blend.dst_factor_rgb >= BlendFactor::src1_color ||
                              d->state.blend.src_factor_alpha >= BlendFactor::src1_color ||
                              d->state.blend.dst_factor_alpha >= BlendFactor::src1_color))
                        o << ", colour1 " << vec(f.color1) << " (dual-source)";
                    o << (f.discarded ? ", discarded" : "") << "\n";
                }
                if (f.color_written && d) {
                    o << "     blend: " << blend_calls(d->state.blend) << "\n";
                    o << "     colour " << vec(f.before) << " -> " << vec(f.after) << "\n";
                }
                o << "     => " << f.fate << "\n";
            }
            if (k < p.final_color.size()) {
                o << "   after the pass:";
                if (p.color || p.color8) o << " colour " << vec(p.final_color[k]) << ",";
                o << " depth " << num(p.final_depth[k]) << "\n";
            }
        }
    }
    return o.str();
}

// ---- JSON ---------------------------------------------------------------------------------------

json history_json(const PixelHistory& h) {
    const PixelTrace& tr = *h.trace;
    json j;
    j["schema"] = "rasterkit-explain/1";
    j["source"] = h.source;
    j["size"] = {h.width, h.height};
    j["pixel"] = {{"x", h.x}, {"y", h.y}, {"window_y", h.window_y}};
    j["frame_color"] = jvec(h.frame_color);
    j["final_pass"] = h.final_pass >= 0 ? json(h.final_pass) : json(nullptr);
    j["final_color"] = h.final_pass >= 0 ? jvec(h.final_color) : json(nullptr);
    j["direct"] = h.direct;
    j["frame_passes"] = json::array();
    for (const PassReport& p : h.frame.passes) j["frame_passes"].push_back(p.name);
    j["targets"] = json::array();
    for (const TraceTarget& t : tr.targets())
        j["targets"].push_back({{"size", {t.width, t.height}},
                                {"window", {t.x, t.y}},
                                {"depth_only", t.depth_only},
                                {"why", t.why}});
    j["passes"] = json::array();
    for (const PassRecord& p : tr.passes()) {
        json pj{{"index", p.index},
                {"size", {p.width, p.height}},
                {"color", p.color ? "rgba32f" : p.color8 ? (p.srgb8 ? "srgb8_alpha8" : "rgba8") : "none"},
                {"depth", p.depth},
                {"targets", p.targets},
                {"after", json::array()}};
        for (std::size_t k = 0; k < p.final_color.size(); ++k)
            pj["after"].push_back({{"target", p.targets[k]}, {"color", jvec(p.final_color[k])}, {"depth", p.final_depth[k]}});
        j["passes"].push_back(pj);
    }
    j["draws"] = json::array();
    for (const DrawRecord& d : tr.draws())
        j["draws"].push_back({{"pass", d.pass},
                              {"draw", d.draw},
                              {"label", d.label},
                              {"depth_only", d.depth_only},
                              {"varyings", d.varyings},
                              {"depth_test", d.state.depth.test},
                              {"depth_func", compare_name(d.state.depth.func)},
                              {"depth_write", d.state.depth.write},
                              {"blend", blend_calls(d.state.blend)},
                              {"clip_distances", d.state.clip_distance_count}});
    j["primitives"] = json::array();
    for (const PrimitiveRecord& r : tr.primitives()) {
        json clip = json::array();
        for (const glm::vec4& c : r.clip) clip.push_back(jvec(c));
        j["primitives"].push_back({{"pass", r.pass},
                                   {"draw", r.draw},
                                   {"target", r.target},
                                   {"primitive", r.primitive},
                                   {"outcome", r.outcome},
                                   {"detail", r.detail},
                                   {"clipped", r.clipped},
                                   {"clipped_by", r.clipped_by},
                                   {"removed_by", r.removed_by.empty() ? json(nullptr) : json(r.removed_by)},
                                   {"covers_centre", r.covers_centre},
                                   {"records", r.records},
                                   {"clip_positions", clip}});
    }
    j["fragments"] = json::array();
    for (const FragmentRecord& f : tr.fragments()) {
        json lookups = json::array();
        for (const LookupEvent& e : f.lookups) {
            json texels = json::array();
            for (const TexelRead& t : e.texels)
                texels.push_back({{"texel", {t.texel.x, t.texel.y}},
                                  {"weight", t.weight},
                                  {"value", e.kind == "shadow" ? json(t.value.x) : jvec(t.value)},
                                  {"passed", t.passed < 0.0f ? json(nullptr) : json(t.passed > 0.5f)},
                                  {"border", t.border}});
            lookups.push_back({{"kind", e.kind},
                               {"filter", e.filter},
                               {"size", {e.width, e.height}},
                               {"st", {e.st.x, e.st.y}},
                               {"d_ref", e.kind == "shadow" ? json(e.d_ref) : json(nullptr)},
                               {"texels", texels},
                               {"result", e.kind == "shadow" ? json(e.result.x) : jvec(e.result)}});
        }
        json depth = nullptr;
        if (f.depth_tested)
            depth = {{"stage", f.early_depth ? "early" : "late"},
                     {"fragment", f.depth_tested_value},
                     {"stored", f.depth_stored},
                     {"passed", f.depth_passed}};
        j["fragments"].push_back({{"pass", f.pass},
                                  {"draw", f.draw},
                                  {"target", f.target},
                                  {"primitive", f.primitive},
                                  {"record", f.record},
                                  {"window_depth", f.z},
                                  {"inv_w", f.inv_w},
                                  {"front_facing", f.front_facing},
                                  {"varyings", f.varyings},
                                  {"depth_test", depth},
                                  {"shaded", f.shaded},
                                  {"discarded", f.discarded},
                                  {"color0", f.shaded ? jvec(f.color0) : json(nullptr)},
                                  {"color1", f.shaded ? jvec(f.color1) : json(nullptr)},
                                  {"frag_depth", f.shaded ? json(f.depth_out) : json(nullptr)},
                                  {"color_written", f.color_written},
                                  {"before", f.color_written ? jvec(f.before) : json(nullptr)},
                                  {"after", f.color_written ? jvec(f.after) : json(nullptr)},
                                  {"fate", f.fate},
                                  {"lookups", lookups}});
    }
    return j;
}

// ---- The crop -----------------------------------------------------------------------------------

void write_crop(const PixelHistory& h, const std::string& path, int radius, int zoom) {
    const int side = 2 * radius + 1, n = side * zoom;
    Image2D<glm::vec4> crop(n, n, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int cy = 0; cy < n; ++cy)
        for (int cx = 0; cx < n; ++cx) {
            const int fx = h.x - radius + cx / zoom, fy = h.window_y - radius + cy / zoom;  // window rows
            glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
            if (fx >= 0 && fy >= 0 && fx < h.width && fy < h.height) c = h.frame.color.at(fx, fy);
            // The pixel outlined: a two-pixel frame, red outside, white inside.
            const int lx = cx - radius * zoom, ly = cy - radius * zoom;
            const bool ring = lx >= -2 && ly >= -2 && lx < zoom + 2 && ly < zoom + 2 &&
                              !(lx >= 0 && ly >= 0 && lx < zoom && ly < zoom);
            if (ring) {
                const bool outer = lx < -1 || ly < -1 || lx > zoom || ly > zoom;
                c = outer ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f) : glm::vec4(1.0f);
            }
            crop.at(cx, cy) = c;
        }
    write_png(path, crop);
}

}  // namespace rk::cli
