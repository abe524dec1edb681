#include "tools/frame_output.h"

#include "raster/color.h"
#include "scenes/image_files/image_output.h"
#include "scenes/image_files/whole_files.h"
#include "tools/cli_errors.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>

namespace rk::cli {

namespace {

namespace fs = std::filesystem;

using Channel = std::pair<std::string, Image2D<float>>;

// One file of a frame: where it goes and how its bytes are made. Planned first, all of them,
// so that two outputs naming one file are refused before anything is encoded or written.
struct PlannedFile {
    std::string path;
    std::function<std::vector<std::uint8_t>()> encode;
};
using Plan = std::vector<PlannedFile>;

struct AovGroup {
    std::string name;
    std::vector<const Channel*> channels;
};

std::string channel_suffix(const std::string& channel) {
    const auto dot = channel.rfind('.');
    return dot == std::string::npos ? std::string() : channel.substr(dot + 1);
}

// The frame's channels grouped by AOV, in the order they first appear.
std::vector<AovGroup> aov_groups(const RenderedFrame& frame) {
    std::vector<AovGroup> groups;
    for (const Channel& c : frame.aovs) {
        const std::string name = aov_of_channel(c.first);
        auto it = std::find_if(groups.begin(), groups.end(), [&](const AovGroup& g) { return g.name == name; });
        if (it == groups.end()) it = groups.insert(groups.end(), AovGroup{name, {}});
        it->channels.push_back(&c);
    }
    return groups;
}

// `requested` with "all" expanded, checked against what the frame has.
std::vector<std::string> resolve_aovs(const RenderedFrame& frame, const std::vector<std::string>& requested) {
    const std::vector<std::string> available = available_aovs(frame);
    std::vector<std::string> out;
    for (const std::string& name : requested) {
        if (name == "all") {
            for (const std::string& a : available)
                if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
            continue;
        }
        if (std::find(available.begin(), available.end(), name) == available.end()) {
            std::string list;
            for (const std::string& a : available) list += (list.empty() ? "" : ", ") + a;
            throw UsageError("--aov " + name + ": this frame has no such AOV (it has: " + list + ")");
        }
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
    return out;
}

// The smallest and largest value of `channel` where something was drawn (depth < 1).
std::pair<float, float> covered_range(const Image2D<float>& channel, const Image2D<float>& depth) {
    float lo = std::numeric_limits<float>::max(), hi = -std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < channel.texels.size(); ++i)
        if (depth.texels[i] < 1.0f) {
            lo = std::min(lo, channel.texels[i]);
            hi = std::max(hi, channel.texels[i]);
        }
    if (lo > hi) return {0.0f, 1.0f};  // nothing drawn
    if (lo == hi) hi = lo + 1.0f;
    return {lo, hi};
}

// A colour PNG whose bytes are `encode(value)`·255 directly, without the sRGB curve (normal and
// position maps are data, not colour). encode_png applies the sRGB encoding, so the value is
// passed through its inverse first: linear_to_srgb(srgb_to_linear(v)) = v.
// Where nothing was drawn (depth 1) the pixel is black.
template <class Encode>
std::vector<std::uint8_t> encode_data_png(const AovGroup& g, const Image2D<float>& depth, Encode encode) {
    const Image2D<float>& x = g.channels[0]->second;
    Image2D<glm::vec4> image(x.width, x.height, glm::vec4(0.0f));
    for (std::size_t i = 0; i < image.texels.size(); ++i)
        for (int c = 0; c < 3 && depth.texels[i] < 1.0f; ++c)
            image.texels[i][c] =
                srgb_to_linear(std::clamp(encode(c, g.channels[std::size_t(c)]->second.texels[i]), 0.0f, 1.0f));
    return encode_png(image);
}

std::vector<std::uint8_t> encode_colour_png(const AovGroup& g) {
    const Image2D<float>& r = g.channels[0]->second;
    Image2D<glm::vec4> image(r.width, r.height);
    for (std::size_t i = 0; i < image.texels.size(); ++i)
        image.texels[i] = glm::vec4(g.channels[0]->second.texels[i], g.channels[1]->second.texels[i],
                                    g.channels[2]->second.texels[i], 1.0f);
    return encode_png(image);
}

bool has_suffixes(const AovGroup& g, const char* a, const char* b, const char* c) {
    return g.channels.size() == 3 && channel_suffix(g.channels[0]->first) == a &&
           channel_suffix(g.channels[1]->first) == b && channel_suffix(g.channels[2]->first) == c;
}

// PNG encodings of the AOVs (the EXR holds the exact values):
//   depth      grey, the frame's nearest drawn depth black .. farthest white (background white)
//   normal     RGB = ½·N + ½ (the usual normal-map encoding), background black
//   position   RGB = each axis stretched over the drawn pixels' range, background black
//   R, G, B    colour (sRGB-encoded like the main image): albedo, the scenes' lit colour
//   others     grey, 0..1, one file per channel (masks)
// (The groups live in write_frame's `groups`, which outlives the plan.)
void plan_aov_pngs(Plan& plan, const std::string& png, const RenderedFrame& frame, const std::vector<AovGroup>& groups,
                   const std::string& aov) {
    if (aov == "depth") {
        plan.push_back({aov_png_path(png, "depth"), [&frame] {
                            auto [lo, hi] = covered_range(frame.depth, frame.depth);
                            if (hi <= lo) hi = lo + 1.0f;
                            return encode_png_gray(frame.depth, lo, hi);
                        }});
        return;
    }
    const AovGroup& g = *std::find_if(groups.begin(), groups.end(), [&](const AovGroup& x) { return x.name == aov; });
    const Image2D<float>& depth = frame.depth;
    if (aov == "normal" && has_suffixes(g, "X", "Y", "Z")) {
        plan.push_back({aov_png_path(png, aov), [&g, &depth] {
                            return encode_data_png(g, depth, [](int, float v) { return 0.5f * v + 0.5f; });
                        }});
    } else if (aov == "position" && has_suffixes(g, "X", "Y", "Z")) {
        plan.push_back({aov_png_path(png, aov), [&g, &depth] {
                            std::pair<float, float> range[3];
                            for (int c = 0; c < 3; ++c)
                                range[c] = covered_range(g.channels[std::size_t(c)]->second, depth);
                            return encode_data_png(g, depth, [&](int c, float v) {
                                return (v - range[c].first) / (range[c].second - range[c].first);
                            });
                        }});
    } else if (has_suffixes(g, "R", "G", "B")) {
        plan.push_back({aov_png_path(png, aov), [&g] { return encode_colour_png(g); }});
    } else if (g.channels.size() == 1) {
        plan.push_back({aov_png_path(png, aov), [&g] { return encode_png_gray(g.channels[0]->second); }});
    } else {
        for (const Channel* c : g.channels)
            plan.push_back({aov_png_path(png, c->first), [c] { return encode_png_gray(c->second); }});
    }
}

}  // namespace

const std::vector<std::string>& standard_aov_names() {
    static const std::vector<std::string> names{"depth", "normal", "position", "albedo"};
    return names;
}

std::string aov_of_channel(const std::string& channel) {
    const auto dot = channel.rfind('.');
    if (dot == std::string::npos) return channel;
    const std::string group = channel.substr(0, dot);
    if (group == "N") return "normal";
    if (group == "P") return "position";
    return group;
}

std::vector<std::string> available_aovs(const RenderedFrame& frame) {
    std::vector<std::string> names{"depth"};
    for (const AovGroup& g : aov_groups(frame)) names.push_back(g.name);
    return names;
}

bool is_output_extension(const std::string& path) {
    for (const char* ext : {".png", ".exr", ".jpg", ".jpeg", ".tif", ".tiff", ".hdr"})
        if (has_extension(path, ext)) return true;
    return false;
}

bool is_display_referred(const std::string& path) {
    return is_output_extension(path) && !has_extension(path, ".exr") && !has_extension(path, ".hdr");
}

Image2D<glm::vec4> display_colour(const Image2D<glm::vec4>& color, const OutputOptions& output) {
    Image2D<glm::vec4> out = color;
    if (output.tone_map == pbr::ToneMap::none && output.exposure_ev == 0.0f) return out;
    for (glm::vec4& c : out.texels) {
        if (!(c.a > 0.0f)) continue;  // nothing drawn: transparent black stays so
        const glm::vec3 straight = glm::vec3(c) / c.a;
        c = glm::vec4(pbr::tone_map(output.tone_map, straight, output.exposure_ev) * c.a, c.a);
    }
    return out;
}

void check_output_path(const std::string& path) {
    if (!is_output_extension(path)) {
        const std::string ext = fs::path(path).extension().string();
        throw UsageError("--out " + path + ": " +
                         (ext.empty() ? std::string("no file extension") : "unknown extension '" + ext + "'") +
                         " (use .png, .jpg or .tif for sRGB 8-bit, .exr or .hdr for linear float)");
    }
    checked_destination(path);  // throws std::runtime_error naming the path
}

void check_distinct_files(const std::vector<std::string>& paths) {
    // Compared as the files they name: "d/./y.png", "d/y.png" and a link to it are one file.
    std::vector<std::pair<std::string, std::string>> seen;  // (file, path as given)
    for (const std::string& path : paths) {
        std::error_code ec;
        const fs::path absolute = fs::absolute(followed_links(path), ec);
        std::string file = fs::weakly_canonical(absolute, ec).string();
        if (ec) file = absolute.lexically_normal().string();
        for (const auto& [other_file, other_path] : seen)
            if (other_file == file)
                throw UsageError("--out " + path + ": two outputs would write the same file" +
                                 (other_path == path ? std::string() : " (also written as " + other_path + ")"));
        seen.emplace_back(file, path);
    }
}

std::vector<std::string> planned_files(const std::vector<std::string>& paths, const std::vector<std::string>& aovs) {
    std::vector<std::string> files;
    for (const std::string& path : paths) {
        files.push_back(path);
        if (!has_extension(path, ".png")) continue;
        for (const std::string& aov : aovs)
            if (aov != "all") files.push_back(aov_png_path(path, aov));
    }
    return files;
}

std::string aov_png_path(const std::string& png_path, const std::string& suffix) {
    fs::path p(png_path);
    const std::string ext = p.extension().string();
    p.replace_extension();
    return p.string() + "." + suffix + ext;
}

std::vector<std::string> write_frame(const RenderedFrame& frame, const std::vector<std::string>& paths,
                                     const std::vector<std::string>& requested_aovs, bool half,
                                     const OutputOptions& output) {
    const std::vector<std::string> aovs = resolve_aovs(frame, requested_aovs);
    const std::vector<AovGroup> groups = aov_groups(frame);
    Plan plan;
    for (const std::string& path : paths) {
        if (has_extension(path, ".exr")) {
            plan.push_back({path, [&, path] {
                                // Z always: the raw depth buffer is what an EXR of rasterkit is diffed by.
                                std::vector<ExrChannel> channels{{"Z", &frame.depth}};
                                for (const AovGroup& g : groups)
                                    if (std::find(aovs.begin(), aovs.end(), g.name) != aovs.end())
                                        for (const Channel* c : g.channels) channels.push_back({c->first, &c->second});
                                ExrOptions exr = output.exr;
                                if (!exr.world_to_camera) exr.world_to_camera = frame.world_to_camera;
                                if (!exr.world_to_ndc) exr.world_to_ndc = frame.world_to_ndc;
                                return encode_exr(path, &frame.color, channels, half, exr);
                            }});
        } else if (has_extension(path, ".png")) {
            plan.push_back({path, [&frame, &output] {
                                const Image2D<glm::vec4> shown = display_colour(frame.color, output);
                                return output.straight_alpha ? encode_png_rgba(shown) : encode_png(shown);
                            }});
            for (const std::string& aov : aovs) plan_aov_pngs(plan, path, frame, groups, aov);
        } else if (has_extension(path, ".hdr")) {
            plan.push_back({path, [&frame, path] { return encode_plain_image(path, frame.color); }});
        } else {
            plan.push_back({path, [&frame, &output, path] {
                                return encode_plain_image(path, display_colour(frame.color, output));
                            }});
        }
    }
    std::vector<std::string> files;
    for (const PlannedFile& f : plan) files.push_back(f.path);
    check_distinct_files(files);
    WholeFiles staged;
    for (const PlannedFile& f : plan) staged.add(f.path, f.encode());
    return staged.commit();
}

}  // namespace rk::cli
