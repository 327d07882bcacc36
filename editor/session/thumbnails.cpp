#include "editor/session/thumbnails.h"

#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"
#include "core/render/display.h"
#include "core/render/renderer.h"

#include <algorithm>

namespace shadelab::editor {

Thumbnail render_thumbnail(const std::filesystem::path& path, int size) {
    Thumbnail t;
    t.path = path;
    t.size = size;
    try {
        const Preset preset = load_preset(path);
        Model model;
        apply_preset(preset, model);
        Scene& scene = model.scene;
        scene.render.width = scene.render.height = size;
        // A thumbnail is small: 32 x 64 subdivisions are more than its pixels show.
        scene.mesh.stacks = std::min(scene.mesh.stacks, 32);
        scene.mesh.slices = std::min(scene.mesh.slices, 64);
        Renderer renderer;
        t.rgb = render_display(model, build_mesh(scene.mesh, path.parent_path()), renderer).rgb;
    } catch (const std::exception& e) {
        t.error = e.what();
    }
    return t;
}

ThumbnailRenderer::ThumbnailRenderer(std::function<void()> on_ready, int size)
    : on_ready_(std::move(on_ready)), size_(size), thread_([this] { run(); }) {}

ThumbnailRenderer::~ThumbnailRenderer() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void ThumbnailRenderer::request(const std::filesystem::path& path, std::filesystem::file_time_type modified) {
    {
        std::lock_guard lock(mutex_);
        queue_.emplace_back(path, modified);
    }
    wake_.notify_all();
}

std::vector<Thumbnail> ThumbnailRenderer::take() {
    std::lock_guard lock(mutex_);
    std::vector<Thumbnail> out = std::move(done_);
    done_.clear();
    return out;
}

void ThumbnailRenderer::wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty() && !working_; });
}

void ThumbnailRenderer::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (stopping_) return;
        auto [path, modified] = queue_.front();
        queue_.pop_front();
        working_ = true;
        lock.unlock();
        Thumbnail t = render_thumbnail(path, size_);
        t.modified = modified;
        lock.lock();
        done_.push_back(std::move(t));
        working_ = false;
        if (queue_.empty()) idle_.notify_all();
        lock.unlock();
        if (on_ready_) on_ready_();
        lock.lock();
    }
}

}  // namespace shadelab::editor
