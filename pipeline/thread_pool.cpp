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

void ThreadPool::take_tasks(int worker) {
    for (int i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < count_;) fn_(task_, i, worker);
}

void ThreadPool::worker_loop(int worker) {
    std::uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        take_tasks(worker);
        {
            std::lock_guard lock(mutex_);
            if (--busy_ == 0) done_.notify_one();
        }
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
    {
        std::lock_guard lock(mutex_);
        fn_ = fn;
        task_ = task;
        count_ = count;
        next_.store(0, std::memory_order_relaxed);
        busy_ = static_cast<int>(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    take_tasks(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
}

}  // namespace rk
