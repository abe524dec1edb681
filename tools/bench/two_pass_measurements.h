// The three measurements of a shadowed workload (W4, W6), as the reference times them: both
// passes in one frame (the shadow pass, then the camera pass), the shadow pass alone and the
// camera pass alone (the map already rendered and unchanged).
#pragma once

#include "tools/bench/workloads.h"

#include <functional>
#include <string>

namespace rk::bench {

struct TwoPassWorkload {
    std::string both_id, shadow_id, camera_id;
    std::function<void()> shadow_frame, camera_frame;
    std::function<std::string()> check_shadow, check_camera;  // each renders its pass once more
    double triangles = 0.0;  // per pass
    double shadow_fragments = 0.0, camera_fragments = 0.0;
};

// {both, shadow, camera}: work in Mtri/s and Mfrag/s; both's check is the shadow's, then the camera's.
std::vector<Measurement> two_pass_measurements(const TwoPassWorkload& w);

}  // namespace rk::bench
