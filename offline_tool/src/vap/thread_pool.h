// thread_pool.h: a fixed set of worker threads for the solver's data-parallel loops. Results never depend
// on the number of threads: callers only split work whose parts are independent (table rows) or whose
// reduction is order-independent (a minimum with index tie-breaks).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace seamless::vap {

class ThreadPool {
public:
    // `threads` counts the calling thread too; 0 means std::thread::hardware_concurrency().
    explicit ThreadPool(int threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    // Calls body(begin, end, part) on size() contiguous parts of [0, count) at once and returns when all are
    // done. Runs inline when count < min_parallel_count. body must not throw. Part p is always the same
    // range, run once, by worker p or, when that worker has not taken it by the time the caller's own part
    // is done, by the caller: a worker the scheduler has not run (a busy machine) delays nothing.
    void parallel_for(size_t count, const std::function<void(size_t, size_t, int)>& body, size_t min_parallel_count = 1);

private:
    void worker_loop(int part);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(size_t, size_t, int)>* body_ = nullptr;
    size_t count_ = 0;
    std::atomic<unsigned long> generation_{0};  // bumped per parallel_for (and to stop), under mutex_
    std::atomic<int> pending_{0};               // parts of the current body not yet done, the caller's aside
    std::unique_ptr<std::atomic<bool>[]> taken_;  // per part: someone runs it (reset under mutex_ per body)
    bool stopping_ = false;
    bool spin_ = true;  // waiting threads spin before they sleep (not with more threads than cores)
};

}  // namespace seamless::vap
