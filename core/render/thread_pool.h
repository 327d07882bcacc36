// A fixed set of worker threads that run the iterations of a parallel loop.
// The caller owns the pool and hands it to whoever needs it (the renderer);
// there is no global pool.
//
// A frame is a few loops back to back, each well under a millisecond, and waking
// a sleeping thread (a futex, and on a VM an interrupt to an idle virtual CPU)
// takes tens of microseconds. So a worker that finishes a loop, and a caller
// waiting for the workers, poll for up to kSpin (yielding the core to anyone
// else who wants it) before they sleep on a condition variable.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shadelab {

class ThreadPool {
public:
    // `threads` counts the calling thread too: 1 runs everything on the caller.
    // 0 means one per hardware core.
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

    static constexpr std::chrono::microseconds kSpin{200};

    // Calls body(i) once for every i in [0, count), on the workers and the
    // calling thread, and returns when all calls have returned. Calls from
    // several threads at once are run one loop after another.
    void parallel_for(std::size_t count, const std::function<void(std::size_t)>& body);

private:
    void work_loop();
    void run_iterations();

    std::vector<std::thread> workers_;
    std::mutex loop_mutex_;  // one parallel_for at a time
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* body_ = nullptr;
    std::size_t count_ = 0, next_ = 0, finished_ = 0;
    unsigned busy_ = 0;
    // Written under mutex_; atomic so that spinning threads may poll them without it.
    std::atomic<unsigned> generation_{0};
    std::atomic<bool> stopping_{false}, loop_done_{false};
};

}  // namespace shadelab
