#include "pipeline/thread_pool.h"

#include <algorithm>

namespace rk {

ThreadPool::ThreadPool(int threads)
    : threads_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))) {}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::start_workers() {
    workers_.reserve(static_cast<std::size_t>(threads_ - 1));
    for (int w = 1; w < threads_; ++w) workers_.emplace_back(&ThreadPool::worker_loop, this, w);
}

void ThreadPool::take_tasks(std::uint32_t generation, int count, Erased fn, void* task, int worker) {
    std::uint64_t t = ticket_.load(std::memory_order_acquire);
    for (;;) {
        if (std::uint32_t(t >> 32) != generation) return;
        const int i = static_cast<int>(t & 0xffffffffu);
        if (i >= count) return;
        if (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel)) continue;
        fn(task, i, worker);
        if (completed_.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
            std::lock_guard lock(mutex_);  // the caller checks completed_ under it
            done_.notify_one();
        }
        t = ticket_.load(std::memory_order_acquire);
    }
}

void ThreadPool::worker_loop(int worker) {
    std::uint32_t seen = 0;
    for (;;) {
        std::uint32_t generation;
        Erased fn;
        void* task;
        int count;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation = generation_;
            fn = fn_;
            task = task_;
            count = count_;
        }
        take_tasks(generation, count, fn, task, worker);
    }
}

void ThreadPool::run_erased(int count, Erased fn, void* task) {
    if (count <= 0) return;
    if (threads_ == 1 || count == 1) {
        for (int i = 0; i < count; ++i) fn(task, i, 0);
        return;
    }
    std::lock_guard run_lock(run_mutex_);
    if (workers_.empty()) start_workers();
    std::uint32_t generation;
    {
        std::lock_guard lock(mutex_);
        generation = ++generation_;
        fn_ = fn;
        task_ = task;
        count_ = count;
        completed_.store(0, std::memory_order_relaxed);
        ticket_.store(std::uint64_t(generation) << 32, std::memory_order_release);
    }
    wake_.notify_all();
    take_tasks(generation, count, fn, task, 0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return completed_.load(std::memory_order_acquire) == count; });
}

}  // namespace rk
