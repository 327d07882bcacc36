// Preset thumbnails, rendered on a background thread of their own (so they
// never delay the preview) and cached by file and modification time.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace shadelab::editor {

struct Thumbnail {
    std::filesystem::path path;
    std::filesystem::file_time_type modified{};
    int size = 0;
    std::vector<std::uint8_t> rgb;  // size x size x 3, rows from the top; empty on error
    std::string error;
};

class ThumbnailRenderer {
public:
    // `on_ready` runs on the thumbnail thread after each image (wakes the UI loop).
    explicit ThumbnailRenderer(std::function<void()> on_ready = {}, int size = 96);
    ~ThumbnailRenderer();
    ThumbnailRenderer(const ThumbnailRenderer&) = delete;
    ThumbnailRenderer& operator=(const ThumbnailRenderer&) = delete;

    // Queues the preset file for rendering. Never blocks on a render.
    void request(const std::filesystem::path& path, std::filesystem::file_time_type modified);
    // The thumbnails finished since the last call.
    std::vector<Thumbnail> take();
    // Blocks until the queue is empty (tests only).
    void wait_idle();

    int size() const { return size_; }

private:
    void run();

    std::function<void()> on_ready_;
    int size_;
    std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::deque<std::pair<std::filesystem::path, std::filesystem::file_time_type>> queue_;
    std::vector<Thumbnail> done_;
    bool working_ = false, stopping_ = false;
    std::thread thread_;
};

// Renders one thumbnail: the preset's material and scene (defaults for the
// part it lacks) on its mesh, at size x size, tessellation capped for speed.
Thumbnail render_thumbnail(const std::filesystem::path& path, int size);

}  // namespace shadelab::editor
