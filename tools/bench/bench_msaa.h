// The MSAA workload group of `rasterkit bench` (tools/bench/bench_msaa.cpp): a model frame at 1920×1080
// at 1 and at 4 samples per pixel.
#pragma once

#include "tools/bench/workloads.h"

namespace rk::cli {

bench::WorkloadGroup msaa_workload_group();

}  // namespace rk::cli
