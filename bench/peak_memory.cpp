// shadelab_peak_memory [SIZE]: renders the default sphere (Phong, 4 point lights)
// at SIZE x SIZE (default 2048) and prints the process's peak resident memory
// (getrusage ru_maxrss) after start-up, after the render, and after the overflow step,
// which clamps the image in place once it is moved out of the renderer, as `shadelab render` does.
#include "bench/scenes.h"

#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace {
double peak_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}
}  // namespace

int main(int argc, char** argv) {
    using namespace shadelab;
    const int size = argc > 1 ? std::atoi(argv[1]) : 2048;
    const auto mesh = std::make_shared<const Mesh>(make_uv_sphere(48, 96));
    const bench::Frame frame = bench::sphere_frame(size, Shading::phong, 4, mesh);
    const double start = peak_mib();
    ThreadPool pool;
    Renderer renderer(&pool);
    renderer.render(frame.material, frame.scene, *frame.mesh);
    renderer.render(frame.material, frame.scene, *frame.mesh);  // a second frame allocates nothing more
    const double rendered = peak_mib();
    // As `shadelab render` does: the image moved out of the renderer, clamped in place.
    Image display = renderer.take_image();
    apply_overflow_in_place(display, Overflow::clamp);
    const double overflowed = peak_mib();
    std::printf("{\"size\": %d, \"peak_mib_startup\": %.1f, \"peak_mib_render\": %.1f, \"peak_mib_render_and_clamp\": %.1f}\n",
                size, start, rendered, overflowed);
    return display.pixels.empty() ? 1 : 0;
}
