#include "tools/bench/two_pass_measurements.h"

#include "tools/bench/workload_checks.h"

namespace rk::bench {

std::vector<Measurement> two_pass_measurements(const TwoPassWorkload& w) {
    const auto measurement = [&](const std::string& id, std::function<void()> frame, double triangles,
                                 double fragments, const char* unit2, std::function<std::string()> check) {
        Measurement m;
        m.id = id;
        m.frame = std::move(frame);
        m.work1 = triangles / 1e6;
        m.unit1 = "Mtri/s";
        m.work2 = fragments / 1e6;
        m.unit2 = unit2;
        m.check = std::move(check);
        return m;
    };
    return {measurement(
                w.both_id,
                [s = w.shadow_frame, c = w.camera_frame] {
                    s();
                    c();
                },
                2.0 * w.triangles, w.camera_fragments, "Mfrag/s(cam)",
                [s = w.check_shadow, c = w.check_camera] { return first_failure({s(), c()}); }),
            measurement(w.shadow_id, w.shadow_frame, w.triangles, w.shadow_fragments, "Mfrag/s", w.check_shadow),
            measurement(w.camera_id, w.camera_frame, w.triangles, w.camera_fragments, "Mfrag/s", w.check_camera)};
}

}  // namespace rk::bench
