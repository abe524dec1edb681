#include "tools/frame_output.h"

#include "raster/color.h"
#include "scenes/image_files/file_extension.h"
#include "tools/output/image_output.h"
#include "tools/output/whole_files.h"
#include "tools/cli_errors.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <unordered_map>
#include <unordered_set>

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

// What an AOV file shows, before its format's encoding: `rgb` the pixel values as stored in the
// file — for the 8-bit formats (PNG, JPEG, TIFF) each in 0..1, stored as value·255 without the
// sRGB curve unless `colour` (then sRGB-encoded like the main image); for HDR the raw linear
// values. `grey` files have one channel (PNG writes them as 8-bit grey, the others as R = G = B).
struct AovImage {
    Image2D<glm::vec4> rgb;
    bool colour = false;
};

AovImage grey_image(const Image2D<float>& channel, float lo = 0.0f, float hi = 1.0f) {
    AovImage a{Image2D<glm::vec4>(channel.width, channel.height), false};
    const float scale = hi != lo ? 1.0f / (hi - lo) : 0.0f;
    for (std::size_t i = 0; i < channel.texels.size(); ++i)
        a.rgb.texels[i] = glm::vec4(glm::vec3((channel.texels[i] - lo) * scale), 1.0f);
    return a;
}

// The data files (normal, position) of the 8-bit formats: RGB = encode(value) where something
// was drawn (depth < 1), black elsewhere.
template <class Encode>
AovImage data_image(const AovGroup& g, const Image2D<float>& depth, Encode encode) {
    const Image2D<float>& x = g.channels[0]->second;
    AovImage a{Image2D<glm::vec4>(x.width, x.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)), false};
    for (std::size_t i = 0; i < a.rgb.texels.size(); ++i)
        for (int c = 0; c < 3 && depth.texels[i] < 1.0f; ++c)
            a.rgb.texels[i][c] = std::clamp(encode(c, g.channels[std::size_t(c)]->second.texels[i]), 0.0f, 1.0f);
    return a;
}

AovImage colour_image(const AovGroup& g) {
    const Image2D<float>& r = g.channels[0]->second;
    AovImage a{Image2D<glm::vec4>(r.width, r.height), true};
    for (std::size_t i = 0; i < a.rgb.texels.size(); ++i)
        a.rgb.texels[i] = glm::vec4(g.channels[0]->second.texels[i], g.channels[1]->second.texels[i],
                                    g.channels[2]->second.texels[i], 1.0f);
    return a;
}

// A data value v (0..1) as the linear value that the 8-bit encoders' sRGB curve turns into the
// byte round(255·v): v is quantised to its byte k first and k/255 passed through the curve's
// inverse, which the encoder's curve maps back to k exactly for every k (checked by
// tests/cli/aov_formats.sh: TIFF and PNG AOVs are byte-identical) — without the quantisation the
// round trip of an arbitrary v can land one step off.
float data_to_linear(float v) { return srgb_to_linear(float(float_to_unorm8(v)) / 255.0f); }

// The bytes of an AOV file in the format of `path`.
std::vector<std::uint8_t> encode_aov(const std::string& path, AovImage a, bool grey) {
    if (has_extension(path, ".hdr")) return encode_plain_image(path, a.rgb);
    if (has_extension(path, ".png") && grey) {
        Image2D<float> g(a.rgb.width, a.rgb.height);
        for (std::size_t i = 0; i < g.texels.size(); ++i) g.texels[i] = a.rgb.texels[i].r;
        return encode_png_gray(g);
    }
    if (!a.colour)
        for (glm::vec4& t : a.rgb.texels)
            t = glm::vec4(data_to_linear(t.r), data_to_linear(t.g), data_to_linear(t.b), 1.0f);
    return has_extension(path, ".png") ? encode_png(a.rgb) : encode_plain_image(path, a.rgb);
}

bool has_suffixes(const AovGroup& g, const char* a, const char* b, const char* c) {
    return g.channels.size() == 3 && channel_suffix(g.channels[0]->first) == a &&
           channel_suffix(g.channels[1]->first) == b && channel_suffix(g.channels[2]->first) == c;
}

// Signed data that Radiance RGBE (a shared exponent, no sign bit) cannot hold.
bool hdr_cannot_hold(const std::string& aov) { return aov == "normal" || aov == "position"; }

void check_aov_format(const std::string& path, const std::string& aov) {
    if (has_extension(path, ".hdr") && hdr_cannot_hold(aov))
        throw UsageError("--aov " + aov + " cannot be written to " + fs::path(path).filename().string() +
                         ": Radiance HDR holds no negative values (use .exr for the exact values, or .png)");
}

// The AOV files next to a PNG, JPEG, TIFF or HDR main image, one per AOV, in its format
// ("f.jpg" + normal → "f.normal.jpg"; the EXR holds the exact values as channels instead):
//   depth      8-bit: grey, the frame's nearest drawn depth black .. farthest white (background
//              white); HDR: the raw depth-buffer value in R = G = B
//   normal     8-bit: RGB = ½·N + ½ (the usual normal-map encoding), background black; not HDR
//   position   8-bit: RGB = each axis stretched over the drawn pixels' range, background black; not HDR
//   R, G, B    colour: albedo, the scenes' lit colour — sRGB-encoded like the main image; HDR linear
//   others     grey, 0..1 (HDR: as stored), one file per channel (masks)
// (The groups live in write_frame's `groups`, which outlives the plan.)
void plan_aov_files(Plan& plan, const std::string& main, const RenderedFrame& frame,
                    const std::vector<AovGroup>& groups, const std::string& aov) {
    check_aov_format(main, aov);
    const bool hdr = has_extension(main, ".hdr");
    const std::string path = aov_png_path(main, aov);
    if (aov == "depth") {
        plan.push_back({path, [&frame, path, hdr] {
                            auto [lo, hi] = hdr ? std::pair(0.0f, 1.0f) : covered_range(frame.depth, frame.depth);
                            if (hi <= lo) hi = lo + 1.0f;
                            return encode_aov(path, grey_image(frame.depth, lo, hi), true);
                        }});
        return;
    }
    const AovGroup& g = *std::find_if(groups.begin(), groups.end(), [&](const AovGroup& x) { return x.name == aov; });
    const Image2D<float>& depth = frame.depth;
    if (aov == "normal" && has_suffixes(g, "X", "Y", "Z")) {
        plan.push_back({path, [&g, &depth, path] {
                            return encode_aov(path, data_image(g, depth, [](int, float v) { return 0.5f * v + 0.5f; }),
                                              false);
                        }});
    } else if (aov == "position" && has_suffixes(g, "X", "Y", "Z")) {
        plan.push_back({path, [&g, &depth, path] {
                            std::pair<float, float> range[3];
                            for (int c = 0; c < 3; ++c)
                                range[c] = covered_range(g.channels[std::size_t(c)]->second, depth);
                            return encode_aov(path,
                                              data_image(g, depth,
                                                         [&](int c, float v) {
                                                             return (v - range[c].first) /
                                                                    (range[c].second - range[c].first);
                                                         }),
                                              false);
                        }});
    } else if (has_suffixes(g, "R", "G", "B")) {
        plan.push_back({path, [&g, path] { return encode_aov(path, colour_image(g), false); }});
    } else if (g.channels.size() == 1) {
        plan.push_back({path, [&g, path] { return encode_aov(path, grey_image(g.channels[0]->second), true); }});
    } else {
        for (const Channel* c : g.channels) {
            const std::string file = aov_png_path(main, c->first);
            plan.push_back({file, [c, file] { return encode_aov(file, grey_image(c->second), true); }});
        }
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

bool needs_oiio_module(const std::string& path) { return is_output_extension(path) && !has_extension(path, ".png"); }

std::optional<std::string> source_date_epoch_time() {
    const char* text = std::getenv("SOURCE_DATE_EPOCH");
    if (!text) return std::nullopt;
    const std::string_view value(text);
    long long seconds = -1;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seconds);
    std::tm utc{};
    const std::time_t t = static_cast<std::time_t>(seconds);
    char buffer[32];
    if (ec != std::errc() || end != value.data() + value.size() || seconds < 0 || !::gmtime_r(&t, &utc) ||
        std::strftime(buffer, sizeof buffer, "%Y:%m:%d %H:%M:%S", &utc) == 0)
        throw UsageError("SOURCE_DATE_EPOCH=" + std::string(value) +
                         ": expected a whole number of seconds since 1970-01-01 00:00 UTC");
    return std::string(buffer);
}

namespace {

// Whether display_colour changes anything: without a tone mapper, an exposure and a background
// it is a copy.
bool changes_colour(const OutputOptions& output) {
    return output.tone_map != pbr::ToneMap::none || output.exposure_ev != 0.0f || output.background;
}

// Premultiplied colour over a straight background: c + (bg.rgb·bg.a, bg.a)·(1 − c.a).
void lay_over(Image2D<glm::vec4>& image, const glm::vec4& bg) {
    const glm::vec4 under(glm::vec3(bg) * bg.a, bg.a);
    for (glm::vec4& c : image.texels) c += under * (1.0f - c.a);
}

// The linear colour of EXR and HDR files: the frame, with the background under it if there is one.
template <class Encode>
std::vector<std::uint8_t> encode_linear(const Image2D<glm::vec4>& color, const OutputOptions& output,
                                        const Encode& encode) {
    if (!output.background) return encode(color);
    Image2D<glm::vec4> laid = color;
    lay_over(laid, *output.background);
    return encode(laid);
}

// encode(the colour as displayed): the frame's own image when nothing changes it, so that an
// 8-bit file is encoded without first copying the float image (4 MiB at 512²).
template <class Encode>
std::vector<std::uint8_t> encode_displayed(const Image2D<glm::vec4>& color, const OutputOptions& output,
                                           const Encode& encode) {
    if (!changes_colour(output)) return encode(color);
    return encode(display_colour(color, output));
}

}  // namespace

Image2D<glm::vec4> display_colour(const Image2D<glm::vec4>& color, const OutputOptions& output) {
    Image2D<glm::vec4> out = color;
    if (!changes_colour(output)) return out;
    if (output.tone_map != pbr::ToneMap::none || output.exposure_ev != 0.0f)
        for (glm::vec4& c : out.texels) {
            if (!(c.a > 0.0f)) continue;  // nothing drawn: transparent black stays so
            const glm::vec3 straight = glm::vec3(c) / c.a;
            c = glm::vec4(pbr::tone_map(output.tone_map, straight, output.exposure_ev) * c.a, c.a);
        }
    if (output.background) lay_over(out, *output.background);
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
    // A sequence has many names (300000 for 100000 frames with an AOV, all checked before its
    // first frame) in a few folders: each folder is made canonical and listed once, and only a
    // name that the listing shows to be a symbolic link is followed.
    struct Folder {
        std::string canonical;
        std::unordered_set<std::string> links;  // names of the symbolic links in it
    };
    std::unordered_map<std::string, Folder> folders;           // folder as given -> what it is
    std::unordered_map<std::string, const std::string*> seen;  // file -> the path as given
    for (const std::string& path : paths) {
        std::error_code ec;
        const std::size_t slash = path.find_last_of('/');
        const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
        const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
        auto [at_folder, new_folder] = folders.try_emplace(dir);
        Folder& folder = at_folder->second;
        if (new_folder) {
            const fs::path absolute = fs::absolute(dir, ec);
            folder.canonical = fs::weakly_canonical(absolute, ec).string();
            if (ec) folder.canonical = absolute.lexically_normal().string();
            for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
                if (it->is_symlink(ec)) folder.links.insert(it->path().filename().string());
        }
        std::string file;
        if (name.empty() || name == "." || name == ".." || folder.links.count(name)) {
            const fs::path followed = fs::absolute(followed_links(path), ec);
            file = fs::weakly_canonical(followed, ec).string();
            if (ec) file = followed.lexically_normal().string();
        } else {
            file = folder.canonical + (folder.canonical.ends_with('/') ? "" : "/") + name;
        }
        const auto [at, added] = seen.emplace(std::move(file), &path);
        if (!added)
            throw UsageError("--out " + path + ": two outputs would write the same file" +
                             (*at->second == path ? std::string() : " (also written as " + *at->second + ")"));
    }
}

std::vector<std::string> planned_files(const std::vector<std::string>& paths, const std::vector<std::string>& aovs) {
    std::vector<std::string> files;
    for (const std::string& path : paths) {
        files.push_back(path);
        if (has_extension(path, ".exr")) continue;  // its AOVs are channels
        for (const std::string& aov : aovs)
            if (aov != "all") {
                check_aov_format(path, aov);
                files.push_back(aov_png_path(path, aov));
            }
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
                                return encode_linear(frame.color, output, [&](const Image2D<glm::vec4>& laid) {
                                    return encode_exr(path, &laid, channels, half, exr);
                                });
                            }});
        } else if (has_extension(path, ".png")) {
            plan.push_back({path, [&frame, &output] {
                                return encode_displayed(frame.color, output, [&](const Image2D<glm::vec4>& shown) {
                                    return output.straight_alpha ? encode_png_rgba(shown) : encode_png(shown);
                                });
                            }});
        } else if (has_extension(path, ".hdr")) {
            plan.push_back({path, [&frame, &output, path] {
                                return encode_linear(frame.color, output, [&](const Image2D<glm::vec4>& laid) {
                                    return encode_plain_image(path, laid);
                                });
                            }});
        } else {
            plan.push_back({path, [&frame, &output, path] {
                                return encode_displayed(frame.color, output, [&](const Image2D<glm::vec4>& shown) {
                                    return encode_plain_image(path, shown);
                                });
                            }});
        }
        if (!has_extension(path, ".exr"))
            for (const std::string& aov : aovs) plan_aov_files(plan, path, frame, groups, aov);
    }
    std::vector<std::string> files;
    for (const PlannedFile& f : plan) files.push_back(f.path);
    check_distinct_files(files);
    WholeFiles staged;
    for (const PlannedFile& f : plan) staged.add(f.path, f.encode());
    return staged.commit();
}

}  // namespace rk::cli
