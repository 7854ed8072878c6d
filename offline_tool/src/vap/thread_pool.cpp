// thread_pool.cpp: see thread_pool.h.
#include "vap/thread_pool.h"

namespace seamless::vap {

ThreadPool::ThreadPool(int threads) {
    if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
    if (threads <= 0) threads = 1;
    for (int part = 1; part < threads; ++part) workers_.emplace_back([this, part] { worker_loop(part); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallel_for(size_t count, const std::function<void(size_t, size_t, int)>& body,
                              size_t min_parallel_count) {
    const size_t parts = static_cast<size_t>(size());
    if (parts == 1 || count < min_parallel_count || count < parts) {
        body(0, count, 0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        body_ = &body;
        count_ = count;
        pending_ = static_cast<int>(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    body(0, count / parts, 0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    body_ = nullptr;
}

void ThreadPool::worker_loop(int part) {
    unsigned long seen = 0;
    for (;;) {
        const std::function<void(size_t, size_t, int)>* body;
        size_t count;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
            body = body_;
            count = count_;
        }
        const size_t parts = static_cast<size_t>(size());
        (*body)(count * part / parts, count * (part + 1) / parts, part);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--pending_ == 0) done_.notify_one();
        }
    }
}

}  // namespace seamless::vap
