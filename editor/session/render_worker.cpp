#include "editor/session/render_worker.h"

#include "core/formats/mesh_source.h"
#include "core/render/display.h"
#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace shadelab::editor {

double ResolutionRule::estimate_ms(int w, int h) const {
    // Render time grows at most in proportion to the pixels (the per-triangle
    // work does not grow), and a smaller image takes no longer.
    const auto scaled = [&](const Full& f) { return f.ms * std::max(1.0, double(w) * h / f.pixels); };
    return before.pixels > 0.0 ? std::min(scaled(last), scaled(before)) : scaled(last);
}

bool ResolutionRule::full_first(int w, int h, bool interactive, double now_ms) const {
    if (last.pixels == 0.0) return false;  // no full image measured yet
    const double estimate = estimate_ms(w, h);
    if (estimate < budget_ms) return true;
    // Over the budget: a drag tries again at once after the first image of a
    // size (a cold start), and now and then unless it is far over.
    const bool first_of_size = before.pixels != last.pixels;
    const bool retry = estimate < kSlowFactor * budget_ms && now_ms - last_at_ms >= kRetryMs;
    return interactive && (first_of_size || retry);
}

void ResolutionRule::learn(int w, int h, double render_ms, double now_ms) {
    before = last;
    last = {double(w) * h, render_ms};
    last_at_ms = now_ms;
}

namespace {

double now_ms() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

RenderWorker::RenderWorker(std::function<void()> on_result, unsigned threads, double frame_budget_ms)
    : on_result_(std::move(on_result)), threads_(threads) {
    rule_.budget_ms = frame_budget_ms;
    thread_ = std::thread([this] { run(); });
}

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
    Renderer renderer(&pool);  // keeps its buffers' capacity as coarse and full images alternate
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || pending_; });
        if (stopping_) return;
        const RenderRequest request = std::move(*pending_);
        pending_.reset();
        const std::uint64_t serial = submitted_;
        lock.unlock();

        // The first image: full or coarse, as the rule says.
        const RenderSettings& size = request.model.scene.render;
        const bool full = rule_.full_first(size.width, size.height, request.interactive, now_ms());
        RenderResult first = render(renderer, request, !full, serial);
        if (full && first.error.empty()) rule_.learn(size.width, size.height, first.milliseconds, now_ms());
        lock.lock();
        // A coarse image is followed by the full one unless the user is still
        // dragging or something newer is waiting.
        const bool final = full || request.interactive || pending_.has_value() || !first.error.empty();
        result_ = std::move(first);
        lock.unlock();
        if (on_result_) on_result_();
        if (!final) {
            RenderResult second = render(renderer, request, false, serial);
            if (second.error.empty()) rule_.learn(size.width, size.height, second.milliseconds, now_ms());
            lock.lock();
            const bool superseded = pending_.has_value();  // newest wins: drop a stale image
            if (!superseded) result_ = std::move(second);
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
            const int x0 = side == 0 ? 0 : split_x, x1 = side == 0 ? split_x : width;
            result.display_scale[side] = write_display_bytes(radiance, sized.render.overflow, x0, x1, result.rgb,
                                                             sized.render.color_space);
        }
        result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    } catch (const std::exception& e) {
        result.error = e.what();
        result.rgb.clear();
    }
    return result;
}

}  // namespace shadelab::editor
