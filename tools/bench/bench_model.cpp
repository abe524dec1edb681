// The model frame of `rasterkit bench`. Every timed frame is rendered anew: without --stage a
// model frame has no light pass, so the renderer's light-pass cache (pipeline/techniques/
// light_pass_cache.h), which would let a frame reuse the previous frame's shadow map, is never
// used; the check fails should a pass ever report a reused map ("... reused" rows), so the
// timing cannot silently include reuse. (The renderer does keep its multisample images between
// frames of one size — storage, cleared every frame, not work.)
#include "tools/bench/bench_model.h"

#include "tools/frame_source.h"

#include <cctype>
#include <filesystem>
#include <memory>

namespace rk::cli {

namespace {

// The file's stem with everything but letters, digits, '-' and '_' replaced by '_': ids stay one
// field of the comma-separated RESULT line.
std::string model_id_stem(const std::string& path) {
    std::string stem = std::filesystem::path(path).stem().string();
    for (char& c : stem)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
    return stem.empty() ? std::string("model") : stem;
}

std::string reused_light_pass(const RenderedFrame& frame) {
    for (const PassReport& p : frame.passes)
        if (p.name.find("reused") != std::string::npos)
            return "pass '" + p.name + "' reused a light pass: the frame was not rendered anew";
    return {};
}

}  // namespace

bench::WorkloadGroup model_workload_group(const std::string& path, const std::vector<bench::FrameSize>& sizes) {
    struct Prepared {
        std::string id;
        std::shared_ptr<const Scene> scene;
        FrameRequest request;
    };
    std::vector<Prepared> prepared;
    for (const bench::FrameSize& size : sizes) {
        RenderArgs args;  // render's defaults, as `render --model FILE --size WxH`
        args.model = path;
        args.size = std::to_string(size.width) + "x" + std::to_string(size.height);
        int width = size.width, height = size.height;
        auto source = std::make_shared<FrameSource>(model_source(args, {}, width, height));
        // The scene, keeping the whole source (its environment) alive.
        std::shared_ptr<const Scene> scene(source, source->scene.get());
        prepared.push_back({"M_" + model_id_stem(path) + "_" + size.tag, scene, source->request});
    }
    return {"model", [prepared](int threads) {
                std::vector<bench::Measurement> out;
                for (const Prepared& p : prepared)
                    out.push_back(bench::scene_frame_measurement(p.id, p.scene, p.request, threads, reused_light_pass));
                return out;
            }};
}

}  // namespace rk::cli
