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
    // Takes and runs tasks of run `generation` until none is left (or a newer run began).
    void take_tasks(std::uint32_t generation, int count, Erased fn, void* task, int worker);

    int threads_;
    std::vector<std::thread> workers_;
    std::mutex run_mutex_;  // one run at a time (passes on different threads may share a pool)
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    bool stop_ = false;
    // The current run, read by a waking worker under mutex_.
    std::uint32_t generation_ = 0;
    Erased fn_ = nullptr;
    void* task_ = nullptr;
    int count_ = 0;
    // The next task as (generation << 32 | index): a worker that wakes after its run ended
    // sees another generation and takes nothing, so a run never waits for a worker the
    // scheduler has not woken yet (on a loaded machine that can take milliseconds).
    std::atomic<std::uint64_t> ticket_{0};
    std::atomic<int> completed_{0};  // tasks of the current run finished
};

}  // namespace rk
