// The CPU group of `rasterkit bench`: how much the machine's cores slow each other down, so a
// table of 1 → 2 thread scaling can be read against what the hardware gave at that moment.
//
// A virtual machine's CPUs are threads of the host, and the host may place two of them on the
// two hyperthreads of one physical core: they then share its L1 and L2 caches and its execution
// ports, and a loop that is fast on one of them runs up to twice as slowly on each when both
// run. The VM cannot see this (lscpu reports one thread per core either way); timing tells.
//
// Two loops, each timed on one thread and on two at once (the same work per thread):
//   CPU_l1_*   load, add, store over a 16 KiB buffer per thread (stays in L1): cache ports;
//   CPU_fma_*  eight independent chains of multiply-adds on registers: the vector units.
// The RESULT lines' first throughput is the total over the threads (GB/s, Gflop/s): on separate
// cores the two-thread figure is twice the one-thread figure, on one core's two hyperthreads it
// is about the same.
#pragma once

#include "tools/bench/workloads.h"

namespace rk::bench {

WorkloadGroup cpu_pairing_group();

}  // namespace rk::bench
