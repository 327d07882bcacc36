#include "core/render/thread_pool.h"

namespace shadelab {

ThreadPool::ThreadPool(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { work_loop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

namespace {

// Polls `ready` for up to ThreadPool::kSpin; true if it became true.
template <class Ready>
bool spin_until(Ready ready) {
    const auto until = std::chrono::steady_clock::now() + ThreadPool::kSpin;
    while (!ready()) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::yield();
    }
    return true;
}

}  // namespace

void ThreadPool::run_iterations() {
    std::unique_lock lock(mutex_);
    while (next_ < count_) {
        const std::size_t i = next_++;
        lock.unlock();
        (*body_)(i);
        lock.lock();
        if (++finished_ == count_) {
            loop_done_ = busy_ == 0;  // else the last worker to leave says so
            done_.notify_all();
        }
    }
}

void ThreadPool::work_loop() {
    unsigned seen = 0;
    for (;;) {
        spin_until([&] { return stopping_.load() || generation_.load() != seen; });
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_.load() || generation_.load() != seen; });
        if (stopping_) return;
        seen = generation_;
        ++busy_;
        lock.unlock();
        run_iterations();
        lock.lock();
        if (--busy_ == 0 && finished_ == count_) {
            loop_done_ = true;
            done_.notify_all();
        }
    }
}

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& body) {
    if (count == 0) return;
    if (workers_.empty() || count == 1) {
        for (std::size_t i = 0; i < count; ++i) body(i);
        return;
    }
    std::lock_guard loop(loop_mutex_);
    {
        std::lock_guard lock(mutex_);
        body_ = &body;
        count_ = count;
        next_ = 0;
        finished_ = 0;
        loop_done_ = false;
        ++generation_;
    }
    wake_.notify_all();
    run_iterations();
    // Wait for every iteration, and for every worker to leave this loop, before `body` goes out of scope.
    spin_until([&] { return loop_done_.load(); });
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return finished_ == count_ && busy_ == 0; });
    body_ = nullptr;
    count_ = 0;
}

}  // namespace shadelab
