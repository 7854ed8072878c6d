// thread_pool.cpp: see thread_pool.h.
#include "vap/thread_pool.h"

#include <chrono>

namespace seamless::vap {
namespace {

// A search calls parallel_for several times per move, some microseconds apart: a thread that waits spins
// this long before it sleeps, since waking a sleeping thread costs more than most of those gaps.
constexpr auto kSpin = std::chrono::microseconds(100);

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
}

// Spins until `done()` or kSpin has passed; true when done. Never spins when `allowed` is false.
template <typename Done>
bool spin_until(bool allowed, Done&& done) {
    if (!allowed) return done();
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int round = 0;; ++round) {
        if (done()) return true;
        cpu_relax();
        if ((round & 63) == 63 && std::chrono::steady_clock::now() > until) return done();
    }
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    if (threads <= 0) threads = cores;
    if (threads <= 0) threads = 1;
    spin_ = threads <= cores;  // more threads than cores: a spinning thread would hold up the one it waits for
    taken_ = std::make_unique<std::atomic<bool>[]>(static_cast<size_t>(threads));
    for (int part = 1; part < threads; ++part) workers_.emplace_back([this, part] { worker_loop(part); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
        generation_.fetch_add(1, std::memory_order_release);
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
        pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
        for (size_t part = 1; part < parts; ++part) taken_[part].store(false, std::memory_order_relaxed);
        generation_.fetch_add(1, std::memory_order_release);  // publishes body_ and count_ to spinning workers
    }
    wake_.notify_all();
    body(0, count / parts, 0);
    // The parts no worker has taken yet: the caller runs them rather than wait for a worker to be scheduled.
    for (size_t part = 1; part < parts; ++part)
        if (!taken_[part].exchange(true, std::memory_order_acq_rel)) {
            body(count * part / parts, count * (part + 1) / parts, static_cast<int>(part));
            pending_.fetch_sub(1, std::memory_order_acq_rel);
        }
    if (!spin_until(spin_, [this] { return pending_.load(std::memory_order_acquire) == 0; })) {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }
    std::lock_guard<std::mutex> lock(mutex_);  // a worker waking late finds no body (and its part taken)
    body_ = nullptr;
}

void ThreadPool::worker_loop(int part) {
    unsigned long seen = 0;
    for (;;) {
        const auto fresh = [&] { return generation_.load(std::memory_order_acquire) != seen; };
        if (!spin_until(spin_, fresh)) {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, fresh);
        }
        const std::function<void(size_t, size_t, int)>* body;
        size_t count;
        {
            // Taken under the lock: the caller resets taken_ for its next body only under it, after every
            // taken part of this one is done, so `body` stays valid while this part runs.
            std::lock_guard<std::mutex> lock(mutex_);
            if (stopping_) return;
            seen = generation_.load(std::memory_order_relaxed);
            body = body_;
            count = count_;
            if (!body || taken_[part].exchange(true, std::memory_order_acq_rel)) continue;  // the caller ran it
        }
        const size_t parts = static_cast<size_t>(size());
        (*body)(count * part / parts, count * (part + 1) / parts, part);
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(mutex_);  // so a caller between its check and its wait hears it
            done_.notify_one();
        }
    }
}

}  // namespace seamless::vap
