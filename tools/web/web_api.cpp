#include "tools/web/web_api.h"

#include "tools/output/image_output.h"
#include "scenes/scene.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

struct State {
    std::map<std::string, std::unique_ptr<rk::Scene>> scenes;
    rk::RenderedFrame frame;
    std::vector<std::uint8_t> pixels, png;
    std::string catalog, error;
    double frame_ms = 0.0;
};
State& state() {
    static State s;
    return s;
}

rk::Scene* scene_named(const std::string& name) {
    auto& scenes = state().scenes;
    auto it = scenes.find(name);
    if (it == scenes.end()) {
        std::unique_ptr<rk::Scene> s = rk::find_scene(name);
        if (!s) return nullptr;
        it = scenes.emplace(name, std::move(s)).first;
    }
    return it->second.get();
}

// A JSON string literal.
std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
}

// A JSON list of JSON values, and an object of (key, JSON value) fields.
std::string json_list(const std::vector<std::string>& items) {
    std::string out = "[";
    for (const std::string& item : items) {
        if (out.size() > 1) out += ',';
        out += item;
    }
    out += ']';
    return out;
}
std::string json_object(std::initializer_list<std::pair<const char*, std::string>> fields) {
    std::string out = "{";
    for (const auto& field : fields) {
        if (out.size() > 1) out += ',';
        out += quoted(field.first);
        out += ':';
        out += field.second;
    }
    out += '}';
    return out;
}

std::string parameter_json(const rk::SceneParameter& p) {
    std::vector<std::string> choices;
    for (const std::string& c : p.choices) choices.push_back(quoted(c));
    return json_object({{"name", quoted(p.name)},
                        {"description", quoted(p.description)},
                        {"value", number(p.value)},
                        {"min", number(p.min)},
                        {"max", number(p.max)},
                        {"step", number(p.step)},
                        {"choices", json_list(choices)}});
}

// The frames with their parameters.
std::string frames_json(const rk::Scene& scene) {
    std::vector<std::string> frames;
    for (const rk::NamedItem& f : scene.frames()) {
        std::vector<std::string> params;
        for (const rk::SceneParameter& p : scene.parameters(f.name)) params.push_back(parameter_json(p));
        frames.push_back(json_object(
            {{"name", quoted(f.name)}, {"description", quoted(f.description)}, {"parameters", json_list(params)}}));
    }
    return json_list(frames);
}

// "name=value,name=value" (the page's controls) as FrameRequest::parameters.
rk::ParameterValues parse_parameters(const std::string& text) {
    rk::ParameterValues values;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find(',', at);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(at, end - at);
        const std::size_t eq = item.find('=');
        char* stop = nullptr;
        const float v = eq == std::string::npos ? 0.0f : std::strtof(item.c_str() + eq + 1, &stop);
        if (eq == std::string::npos || eq == 0 || stop == item.c_str() + eq + 1 || *stop != '\0')
            throw std::invalid_argument("parameter '" + item + "': expected NAME=NUMBER");
        values[item.substr(0, eq)] = v;
        at = end + 1;
    }
    return values;
}

std::string items_json(const std::vector<rk::NamedItem>& items) {
    std::vector<std::string> out;
    for (const rk::NamedItem& i : items)
        out.push_back(json_object({{"name", quoted(i.name)}, {"description", quoted(i.description)}}));
    return json_list(out);
}

}  // namespace

extern "C" {

const char* rk_catalog() {
    State& s = state();
    if (s.catalog.empty()) {
        std::vector<std::string> scenes;
        for (const std::string& name : rk::builtin_scene_names()) {
            const rk::Scene* scene = scene_named(name);
            scenes.push_back(json_object({{"name", quoted(name)},
                                          {"description", quoted(scene->description())},
                                          {"cameras", items_json(scene->cameras())},
                                          {"frames", frames_json(*scene)}}));
        }
        s.catalog = json_list(scenes);
    }
    return s.catalog.c_str();
}

int rk_render(const char* scene, const char* frame, const char* camera, int width, int height, double time,
              const char* parameters, int threads) {
    State& s = state();
    try {
        const auto start = std::chrono::steady_clock::now();
        const rk::Scene* sc = scene_named(scene);
        if (!sc) throw std::invalid_argument(std::string("no scene '") + scene + "'");
        if (width < 1 || height < 1 || width > 4096 || height > 4096)
            throw std::invalid_argument("the size must be 1 to 4096 pixels each way");
        rk::FrameRequest req;
        req.frame = frame;
        req.camera = camera;
        req.width = width;
        req.height = height;
        req.time = time;
        req.threads = threads;
        req.parameters = parse_parameters(parameters);
        req.aovs = false;  // as `rasterkit render --out x.png`: no AOV is read
        rk::RenderedFrame f = sc->render(req);
        s.pixels = rk::srgb8_rows(f.color, 4);
        s.frame = std::move(f);
        s.png.clear();
        s.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return 0;
    } catch (const std::exception& e) {
        s.error = e.what();
        return 1;
    }
}

const char* rk_error() { return state().error.c_str(); }
int rk_width() { return state().frame.color.width; }
int rk_height() { return state().frame.color.height; }
const std::uint8_t* rk_pixels() { return state().pixels.data(); }
const float* rk_color() { return &state().frame.color.texels.data()->x; }
const float* rk_depth() {
    const rk::RenderedFrame& f = state().frame;
    return f.depth.texels.size() == f.color.texels.size() ? f.depth.texels.data() : nullptr;
}

const std::uint8_t* rk_png() {
    State& s = state();
    s.png = rk::encode_png(s.frame.color);
    return s.png.data();
}
int rk_png_size() { return static_cast<int>(state().png.size()); }
double rk_frame_ms() { return state().frame_ms; }
}
