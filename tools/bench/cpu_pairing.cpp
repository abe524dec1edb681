#include "tools/bench/cpu_pairing.h"

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace rk::bench {

namespace {

constexpr std::size_t l1_floats = 4096;  // 16 KiB per thread
constexpr int l1_passes = 20000;         // 1.3 GB of loads and stores per thread and frame
constexpr int fma_chains = 64;           // floats in flight: 8 vectors of 8 lanes
constexpr long fma_steps = 5'000'000;    // per chain and frame

// The loops are plain C++ the compiler vectorises; their results are checked, so they stay.
void l1_loop(float* buf) {
    for (int p = 0; p < l1_passes; ++p)
        for (std::size_t i = 0; i < l1_floats; ++i) buf[i] = buf[i] + 1.0f;
}

float fma_loop(float seed) {
    float a[fma_chains];
    for (int i = 0; i < fma_chains; ++i) a[i] = seed + float(i) * 1e-7f;
    for (long k = 0; k < fma_steps; ++k)
        for (int i = 0; i < fma_chains; ++i) a[i] = a[i] * 0.9999999f + 1e-7f;
    float s = 0.0f;
    for (float x : a) s += x;
    return s;
}

// Runs `body(t)` for t = 0 … threads − 1 on threads started for it, thread t held on CPU t (a
// pool's worker may be woken on its caller's CPU and wait there while the caller runs), all
// starting together once every one is running.
template <class Body>
void all_at_once(int threads, const Body& body) {
    std::atomic<int> started{0};
    std::vector<std::thread> running;
    for (int t = 0; t < threads; ++t)
        running.emplace_back([&, t] {
#if defined(__linux__)
            cpu_set_t cpus;
            CPU_ZERO(&cpus);
            CPU_SET(t, &cpus);
            pthread_setaffinity_np(pthread_self(), sizeof cpus, &cpus);  // best effort
#endif
            started.fetch_add(1);
            while (started.load() < threads) {
            }
            body(t);
        });
    for (std::thread& r : running) r.join();
}

}  // namespace

WorkloadGroup cpu_pairing_group() {
    return {"CPU", [](int threads) {
                std::vector<Measurement> out;
                const int most = threads < 2 || std::thread::hardware_concurrency() < 2 ? 1 : 2;
                for (int n = 1; n <= most; ++n) {
                    auto buffers = std::make_shared<std::vector<std::vector<float>>>(
                        std::size_t(n), std::vector<float>(l1_floats, 0.0f));
                    auto results = std::make_shared<std::vector<float>>(std::size_t(n), 0.0f);
                    Measurement l1;
                    l1.id = "CPU_l1_" + std::to_string(n);
                    l1.frame = [buffers, n] {
                        all_at_once(n, [&](int t) { l1_loop((*buffers)[std::size_t(t)].data()); });
                    };
                    l1.work1 = double(n) * 2.0 * 4.0 * double(l1_floats) * l1_passes / 1e9;  // bytes loaded and stored, 10⁹
                    l1.unit1 = "GB/s";
                    // Every float of every buffer was incremented once per pass and frame.
                    l1.check = [buffers] {
                        const float v = (*buffers)[0][0];
                        for (const auto& b : *buffers)
                            for (float x : b)
                                if (x != v) return std::string("L1 buffers differ between threads");
                        return std::string();
                    };
                    out.push_back(l1);
                    Measurement fma;
                    fma.id = "CPU_fma_" + std::to_string(n);
                    fma.frame = [results, n] {
                        all_at_once(n, [&](int t) { (*results)[std::size_t(t)] = fma_loop(1.0f + float(t)); });
                    };
                    fma.work1 = double(n) * 2.0 * fma_chains * double(fma_steps) / 1e9;  // flops, 10⁹
                    fma.unit1 = "Gflop/s";
                    // Each thread's sum is the one this thread computes for the same seed.
                    fma.check = [results] {
                        for (std::size_t t = 0; t < results->size(); ++t)
                            if ((*results)[t] != fma_loop(1.0f + float(t)))
                                return "thread " + std::to_string(t) + "'s multiply-add chains differ";
                        return std::string();
                    };
                    out.push_back(fma);
                }
                return out;
            }};
}

}  // namespace rk::bench
