// A fixed set of worker threads that run the iterations of a parallel loop.
// The caller owns the pool and hands it to whoever needs it (the renderer);
// there is no global pool.
#pragma once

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
    unsigned generation_ = 0, busy_ = 0;
    bool stopping_ = false;
};

}  // namespace shadelab
