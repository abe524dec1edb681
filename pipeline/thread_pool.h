// A fixed set of worker threads that run numbered tasks: run(count, task) calls task(i, worker)
// for every i in [0, count), on the pool's workers and the calling thread together, and returns
// when all are done. Tasks are taken from a shared counter, so which worker runs which task
// varies from run to run: a task's result must depend only on i (then output is the same for
// any thread count). `worker` (0 = the caller) names a slot for per-worker scratch, e.g. stats.
//
// The workers start on the first run that has more than one task, and wait on a condition
// variable between runs: a pass that renders frame after frame starts its threads once. Tasks
// must not throw (a task that can fail records its error for the caller).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace rk {

class ThreadPool {
public:
    // threads = 0: one per hardware thread. The pool uses threads − 1 workers besides the caller.
    explicit ThreadPool(int threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return threads_; }

    template <class Task>
    void run(int count, Task&& task) {
        run_erased(count, [](void* t, int i, int worker) { (*static_cast<Task*>(t))(i, worker); }, &task);
    }

private:
    using Erased = void (*)(void* task, int i, int worker);
    void run_erased(int count, Erased fn, void* task);
    void start_workers();
    void worker_loop(int worker);
    void take_tasks(int worker);

    int threads_;
    std::vector<std::thread> workers_;
    std::mutex run_mutex_;  // one run at a time (passes on different threads may share a pool)
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
    int busy_ = 0;  // workers still inside the current run
    Erased fn_ = nullptr;
    void* task_ = nullptr;
    int count_ = 0;
    std::atomic<int> next_{0};
};

}  // namespace rk
