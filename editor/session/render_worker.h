// Background rendering for the preview: the UI never waits for the renderer.
//
// submit() hands over the newest state and returns at once; the worker thread
// renders the newest request it has (older ones that were never started are
// dropped: newest wins). take() returns the newest finished image.
//
// Full or coarse first (ResolutionRule below). A request goes straight to full
// resolution when its full image is expected within the frame budget, 12 ms.
// The next frame begins a 60 Hz frame (16.7 ms) after the one that submitted
// the request, and the request leaves a millisecond or two into it: 12 ms
// leaves about 3 ms for that, the worker's wake-up and a render slower than
// expected. (Measured on a loaded 2-core machine, docs/BENCHMARKS.md: full
// 512^2 images of 9 to 10 ms made the next frame for 92 to 97 % of a drag's
// edits.) The expected time is the last full image's, scaled up by the pixel count when
// the request is larger (render time grows at most in proportion to pixels),
// or the one before it if that is less (one busy moment does not count).
// Otherwise, and before any full image was measured, a coarse image
// (1/kCoarseFactor of the width and height) comes first, then the full one,
// unless the request is interactive (a slider is being dragged: the next
// request is already coming). Slow full images are not the last word: a drag
// tries full resolution again at once after the first image of a size (which
// also paid for the renderer's new buffers), and every kRetryMs unless it is
// expected to take over kSlowFactor x the budget (a scene that is really slow
// is not made to stutter).
//
// A request's first image is always published (a drag always makes progress);
// a full image that follows a coarse one is dropped when a newer request is
// waiting (stale: the newer request's image comes next).
#pragma once

#include "core/model/mesh.h"
#include "core/render/colour_map.h"
#include "core/render/histogram.h"
#include "core/render/term_view.h"
#include "editor/session/document.h"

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
    bool interactive = false;  // the user is still dragging: no full image after a coarse one
    // What the preview shows. Only a term view renders terms (render_terms); the
    // combined view is Renderer::render alone, as it costs nothing extra.
    ViewSpec view;
    bool histogram = false;  // count the shown image's channels (RenderResult::histogram)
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
    std::optional<Legend> legend;        // the false-colour views' (both sides share it)
    std::optional<Histogram> histogram;  // when asked: of the radiance the view shows, or of
                                         // the combined radiance under a false-colour view
    std::string error;             // non-empty when the request could not be rendered
    RenderRequest request;         // what was rendered
};

// Whether a request's first image is full or coarse: the rule above, over
// what the worker has measured (plain data; times in milliseconds).
struct ResolutionRule {
    static constexpr double kFrameBudgetMs = 12.0;
    static constexpr double kRetryMs = 250.0;
    static constexpr double kSlowFactor = 2.0;  // over kSlowFactor x the budget: no retries
    double budget_ms = kFrameBudgetMs;

    // `now_ms`: a steady clock's time when the request is taken.
    bool full_first(int width, int height, bool interactive, double now_ms) const;
    // After each full image: its size, render time, and when it finished.
    void learn(int width, int height, double render_ms, double now_ms);
    // What a full image of this size is expected to take.
    double estimate_ms(int width, int height) const;

    struct Full {
        double pixels = 0.0;  // 0: none yet
        double ms = 0.0;      // its render time
    };
    Full last, before;        // the last two full images
    double last_at_ms = 0.0;  // when the last one finished
};

class RenderWorker {
public:
    static constexpr int kCoarseFactor = 4;

    // `on_result` runs on the worker thread after each published image (the
    // editor wakes its event loop with it). `threads` sizes the render pool.
    // `frame_budget_ms` is the rule's budget (tests pass 0 or a huge one).
    explicit RenderWorker(std::function<void()> on_result = {}, unsigned threads = 0,
                          double frame_budget_ms = ResolutionRule::kFrameBudgetMs);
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
    ResolutionRule rule_;  // worker thread only
    std::thread thread_;
};

}  // namespace shadelab::editor
