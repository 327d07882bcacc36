#include "editor/render_worker.h"

#include "core/renderer.h"
#include "core/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace shadelab::editor {

namespace {

// The overflow factor: 1 for clamp; for normalise, 1 / the largest channel value.
float display_scale(const Image& radiance, Overflow overflow) {
    if (overflow == Overflow::clamp) return 1.0f;
    float largest = 0.0f;
    for (const glm::vec3& p : radiance.pixels) largest = std::max({largest, p.x, p.y, p.z});
    return largest > 0.0f ? 1.0f / largest : 1.0f;
}

}  // namespace

RenderWorker::RenderWorker(std::function<void()> on_result, unsigned threads)
    : on_result_(std::move(on_result)), threads_(threads), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

std::uint64_t RenderWorker::submit(RenderRequest request) {
    std::uint64_t serial;
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(request);
        serial = ++submitted_;
    }
    wake_.notify_all();
    return serial;
}

std::optional<RenderResult> RenderWorker::take() {
    std::lock_guard lock(mutex_);
    std::optional<RenderResult> result = std::move(result_);
    result_.reset();
    return result;
}

bool RenderWorker::busy() const {
    std::lock_guard lock(mutex_);
    return finished_ != submitted_;
}

std::uint64_t RenderWorker::submit_count() const {
    std::lock_guard lock(mutex_);
    return submitted_;
}

void RenderWorker::wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return finished_ == submitted_; });
}

void RenderWorker::run() {
    ThreadPool pool(threads_);
    Renderer renderer(&pool);
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || pending_; });
        if (stopping_) return;
        const RenderRequest request = std::move(*pending_);
        pending_.reset();
        const std::uint64_t serial = submitted_;
        lock.unlock();

        // Coarse first; the full image follows unless the user is still
        // dragging or something newer is waiting.
        RenderResult coarse = render(renderer, request, true, serial);
        lock.lock();
        const bool final = request.interactive || pending_.has_value() || !coarse.error.empty();
        result_ = std::move(coarse);
        lock.unlock();
        if (on_result_) on_result_();
        if (!final) {
            RenderResult full = render(renderer, request, false, serial);
            lock.lock();
            const bool superseded = pending_.has_value();  // newest wins: drop a stale image
            if (!superseded) result_ = std::move(full);
            lock.unlock();
            if (on_result_ && !superseded) on_result_();
        }
        lock.lock();
        // Idle once the newest request's last image is out (and its wake-up sent).
        if (!pending_) {
            finished_ = serial;
            idle_.notify_all();
        }
    }
}

RenderResult RenderWorker::render(Renderer& renderer, const RenderRequest& request, bool coarse, std::uint64_t serial) {
    RenderResult result;
    result.serial = serial;
    result.coarse = coarse;
    result.request = request;
    try {
        const Scene& scene = request.model.scene;
        if (!mesh_ || !(mesh_spec_ == scene.mesh)) {
            mesh_.reset();
            mesh_ = build_mesh(scene.mesh);
            mesh_spec_ = scene.mesh;
        }
        const int factor = coarse ? kCoarseFactor : 1;
        const int width = std::max(1, scene.render.width / factor), height = std::max(1, scene.render.height / factor);
        result.width = width;
        result.height = height;
        result.triangles = mesh_->triangle_count();
        result.rgb.resize(std::size_t(width) * height * 3);

        const auto start = std::chrono::steady_clock::now();
        const int sides = request.compare ? 2 : 1;
        const int split_x = request.compare ? std::clamp(int(request.split * width + 0.5f), 0, width) : width;
        for (int side = 0; side < sides; ++side) {
            const Model& model = side == 0 ? request.model : *request.compare;
            Scene sized = model.scene;
            sized.render.width = width;
            sized.render.height = height;
            const Image& radiance = renderer.render(model.material, sized, *mesh_);
            result.display_scale[side] = display_scale(radiance, sized.render.overflow);
            const Image display = apply_overflow(radiance, sized.render.overflow);
            const std::vector<std::uint8_t> bytes = to_display_bytes(display);
            for (int y = 0; y < height; ++y) {
                const int x0 = side == 0 ? 0 : split_x, x1 = side == 0 ? split_x : width;
                const std::size_t row = std::size_t(y) * width;
                std::copy(bytes.begin() + 3 * (row + x0), bytes.begin() + 3 * (row + x1), result.rgb.begin() + 3 * (row + x0));
            }
        }
        result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    } catch (const std::exception& e) {
        result.error = e.what();
        result.rgb.clear();
    }
    return result;
}

}  // namespace shadelab::editor
