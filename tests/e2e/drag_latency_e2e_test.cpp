// Issue 7's target for the editor: "dragging a slider at 512², the new image
// is on screen in the next frame". The real editor under Xvfb, a kd field
// dragged with xdotool for about two seconds, and its --frame-log read back:
// for each edit (a frame that submitted a new render request while the field
// was held), the first later frame that shows a full-resolution image of that
// request or a newer one.
#include "e2e/xvfb.h"

#include "core/render/image.h"
#include "core/formats/mesh_source.h"
#include "core/model/model.h"
#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

namespace shadelab {
namespace {

using namespace e2e;

// One line of --frame-log (editor/frame_log.h), read with nothing but the
// documented column order.
struct Frame {
    int frame = 0;
    double time_ms = 0;
    unsigned long long submitted = 0;
    int interactive = 0;
    unsigned long long shown = 0;
    int coarse = 0, width = 0, height = 0;
    double render_ms = 0;
};

std::vector<Frame> read_frames(const std::string& file) {
    std::vector<Frame> frames;
    std::istringstream in(read_file(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        Frame f;
        std::istringstream fields(line);
        fields >> f.frame >> f.time_ms >> f.submitted >> f.interactive >> f.shown >> f.coarse >> f.width >> f.height >> f.render_ms;
        if (fields) frames.push_back(f);
    }
    return frames;
}

// Frames from each drag edit to the first frame showing an image of it or of
// a newer edit (at full 512² resolution when `full`); 0 when that never happened.
std::vector<int> frames_to_image(const std::vector<Frame>& frames, bool full) {
    std::vector<int> latencies;
    for (std::size_t k = 1; k < frames.size(); ++k) {
        if (frames[k].submitted == frames[k - 1].submitted || !frames[k].interactive) continue;
        int latency = 0;
        for (std::size_t f = k + 1; f < frames.size() && !latency; ++f)
            if (frames[f].shown >= frames[k].submitted && (!full || (!frames[f].coarse && frames[f].width == 512 && frames[f].height == 512)))
                latency = int(f - k);
        latencies.push_back(latency);
    }
    return latencies;
}

// "1: 60  2: 3  3+: 1  never: 0": how many edits took how many frames.
struct Histogram {
    explicit Histogram(const std::vector<int>& latencies) : edits(int(latencies.size())) {
        for (int l : latencies) ++(l == 0 ? never : l == 1 ? next : l == 2 ? second : later);
    }
    std::string text() const {
        std::ostringstream s;
        s << "next frame " << next << " (" << 100 * next / std::max(1, edits) << " %), 2 frames " << second << ", 3 or more "
          << later << ", never " << never;
        return s.str();
    }
    int edits = 0, next = 0, second = 0, later = 0, never = 0;
};

// What the editor's worker takes for a full image of the same scene on this
// machine now (milliseconds, median of 9): the render and its display bytes,
// written into a buffer kept between frames as the worker does.
double full_render_ms() {
    ThreadPool pool;
    Renderer renderer(&pool);
    const Material material;
    const Scene scene;  // the default scene at 512 x 512, as the test's preset
    const Mesh mesh = build_mesh(scene.mesh);
    std::vector<std::uint8_t> bytes(std::size_t(scene.render.width) * scene.render.height * 3);
    std::vector<double> times;
    for (int i = 0; i < 10; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const Image& radiance = renderer.render(material, scene, mesh);
        for (std::size_t p = 0; p < radiance.pixels.size(); ++p)
            for (int c = 0; c < 3; ++c) bytes[3 * p + c] = to_display_byte(radiance.pixels[p][c]);
        if (i > 0) times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        std::this_thread::sleep_for(std::chrono::milliseconds(16));  // as between the frames of a drag
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

TEST(EditorDragLatency, At512EveryEditReachesTheScreenAndTheFrameLogShowsWhen) {
    if (!have("xvfb-run") || !have("xdotool")) GTEST_SKIP() << "needs xvfb-run and xdotool (make test installs them)";
    TempDir dir;
    // The default scene (the 9 024-triangle sphere, a key and a fill light)
    // at 512 x 512, the resolution the issue names.
    const std::string preset = dir.write("red.json", R"({"shadelab": 1, "name": "Red",
        "material": {"ka": [0.1, 0.0, 0.0], "kd": [0.8, 0.1, 0.1], "ks": [0.5, 0.5, 0.5], "shininess": 30},
        "scene": {"render": {"width": 512, "height": 512}}})");
    ASSERT_EQ(run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --screenshot '" + dir.path("layout.png") +
                                   "' --dump-layout '" + dir.path("layout.txt") + "'\n"),
              0)
        << read_file(dir.path("log"));
    const std::map<std::string, Rect> layout = read_layout(dir.path("layout.txt"));
    ASSERT_TRUE(layout.count("kd")) << read_file(dir.path("layout.txt"));
    const Rect kd = layout.at("kd");
    const double before_ms = full_render_ms();
    const int x = int((kd.x0 + kd.x1) / 2), y = int((kd.y0 + kd.y1) / 2);  // kd's green channel

    // Held down (ImGui 1.86 sees a press only if it lasts over a frame), then
    // 70 steps of 2 pixels, 30 ms apart, in one xdotool run: about two seconds.
    std::ostringstream script;
    script << start_editor(preset, "--frame-log '" + dir.path("frames.txt") + "'") << "xdotool mousemove " << x << " " << y
           << " mousedown 1\nsleep 0.15\nxdotool";
    for (int step = 1; step <= 70; ++step) script << " mousemove " << x + 2 * step << " " << y << " sleep 0.03";
    // Then wait, for as long as it takes (capped at a minute, which is no verdict),
    // until a frame shows the newest edit at full resolution, rather than a fixed
    // time a busy machine may not meet.
    script << "\nxdotool mouseup 1\nfor i in $(seq 600); do\n"
           << "  awk '!/^#/ { if ($3 > s) { s = $3; ok = 0 } if ($5 >= s && $6 == 0 && $7 == 512 && $8 == 512) ok = 1 }"
              " END { exit !ok }' '"
           << dir.path("frames.txt") << "' && break\n  sleep 0.1\ndone\nkill $pid\n";
    ASSERT_EQ(run_in_xvfb(dir, script.str()), 0) << read_file(dir.path("log"));

    const std::vector<Frame> frames = read_frames(dir.path("frames.txt"));
    const Histogram full(frames_to_image(frames, true)), any(frames_to_image(frames, false));
    const double render_ms = std::max(before_ms, full_render_ms());
    std::ostringstream report;
    report << full.edits << " edits in " << frames.size() << " frames. Full 512² image: " << full.text()
           << ". Any image: " << any.text() << ". A full render here now: " << render_ms << " ms";
    std::cout << report.str() << "\n";

    // The drag was seen. How many edits it made depends on how many frames a
    // busy machine draws in two seconds: reported, not asserted.
    ASSERT_GE(full.edits, 1) << report.str() << "\n" << read_file(dir.path("frames.txt"));
    // Every edit's image, or a newer one's, reached the screen at full resolution.
    EXPECT_EQ(full.never, 0) << report.str();
    EXPECT_EQ(any.never, 0) << report.str();
    // How many frames that took is the issue's target, and a speed goal: it is
    // measured by bench/editor_drag_latency.sh (docs/BENCHMARKS.md), not asserted
    // here, where ctest runs other tests beside this one on the same two cores.
    // The rule that decides full or coarse is tested with a fake clock in
    // tests/session/render_worker_test.cpp.
    std::cout << (render_ms < 4.0 ? "" : "The machine is busy (a render over a third of the 12 ms budget). ")
              << "Next-frame share, reported, not asserted: full " << 100 * full.next / std::max(1, full.edits) << " %, any "
              << 100 * any.next / std::max(1, any.edits) << " %\n";
}

TEST(EditorDragLatency, AFrameLogThatCannotBeWrittenIsABadArgument) {
    if (!have("xvfb-run")) GTEST_SKIP() << "needs xvfb-run (make test installs it)";
    TempDir dir;
    const std::string file = dir.path("no-such-folder/frames.txt");
    // The editor's own exit code, kept apart from xvfb-run's (which can fail to
    // clean up after a client that leaves within a few milliseconds).
    run_in_xvfb(dir, "code=0; \"$SHADELAB\" --frame-log '" + file + "' --screenshot '" + dir.path("shot.png") + "' || code=$?\n" +
                         "echo $code > '" + dir.path("code") + "'\nsleep 0.3\n");
    EXPECT_EQ(read_file(dir.path("code")), "2\n") << read_file(dir.path("log"));
    EXPECT_NE(read_file(dir.path("log")).find(file + ": cannot write the frame log"), std::string::npos) << read_file(dir.path("log"));
    EXPECT_FALSE(std::filesystem::exists(dir.path("shot.png")));
}

}  // namespace
}  // namespace shadelab
