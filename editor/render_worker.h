// Background rendering for the preview: the UI never waits for the renderer.
//
// submit() hands over the newest state and returns at once; the worker thread
// renders the newest request it has (older ones that were never started are
// dropped: newest wins), first at a quarter of the resolution, then, unless
// the request is interactive (a slider is being dragged) or a newer one has
// arrived, at full resolution. take() returns the newest finished image.
#pragma once

#include "core/mesh.h"
#include "editor/document.h"

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace shadelab {
class Renderer;
}

namespace shadelab::editor {

struct RenderRequest {
    Model model;
    // When set, the image is split: columns left of `split` (a fraction of the
    // width) show `model`, the others show `compare`, with the same camera.
    std::optional<Model> compare;
    float split = 0.5f;
    bool interactive = false;  // coarse only: the user is still dragging
};

struct RenderResult {
    std::uint64_t serial = 0;  // the submit() that produced it
    bool coarse = false;
    int width = 0, height = 0;  // of this image (coarse images are smaller)
    std::vector<std::uint8_t> rgb;  // display bytes, 3 per pixel, rows from the top
    // Per side (0: model, 1: compare): the overflow factor the displayed value
    // is radiance times (1 for clamp, 1/largest for normalise).
    float display_scale[2] = {1.0f, 1.0f};
    double milliseconds = 0.0;     // render time of this image (both sides)
    std::size_t triangles = 0;
    std::string error;             // non-empty when the request could not be rendered
    RenderRequest request;         // what was rendered
};

class RenderWorker {
public:
    // `on_result` runs on the worker thread after each published image (the
    // editor wakes its event loop with it). `threads` sizes the render pool.
    explicit RenderWorker(std::function<void()> on_result = {}, unsigned threads = 0);
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    // Never blocks on a render: stores the request and wakes the worker.
    std::uint64_t submit(RenderRequest request);
    // The newest image finished since the last call, if any. Never blocks on a render.
    std::optional<RenderResult> take();
    // True until the newest request's final image has been published.
    bool busy() const;
    // The serial of the newest submit().
    std::uint64_t submit_count() const;
    // Blocks until not busy (tests and --screenshot only; the UI never calls it).
    void wait_idle();

    static constexpr int kCoarseFactor = 4;

private:
    void run();
    RenderResult render(Renderer& renderer, const RenderRequest& request, bool coarse, std::uint64_t serial);

    std::function<void()> on_result_;
    unsigned threads_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::optional<RenderRequest> pending_;
    std::uint64_t submitted_ = 0, finished_ = 0;  // serials
    std::optional<RenderResult> result_;
    bool stopping_ = false;
    MeshSpec mesh_spec_;  // the mesh below is built from it (worker thread only)
    std::optional<Mesh> mesh_;
    std::thread thread_;
};

}  // namespace shadelab::editor
