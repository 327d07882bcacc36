// shadelab_profile_frame [SIZE] [LIGHTS] [FRAMES] [SHADING] [TRIANGLES] [THREADS]: renders
// the default sphere (SIZE² pixels, LIGHTS point lights, SHADING phong|gouraud|flat, a UV
// sphere of about TRIANGLES triangles, default the preset's 48 × 96) FRAMES times, on the
// calling thread or on a pool of THREADS (counting the caller), and nothing else, for
// profilers: `valgrind --tool=callgrind` counts the instructions of exactly these frames
// (run it with FRAMES and with 0, and divide the difference by FRAMES), `perf record`
// samples them without the benchmark's scene set-up. It prints the fastest and the median
// frame: on a loaded machine the fastest frame is the steadier figure for comparing builds.
#include "bench/scenes.h"

#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

int main(int argc, char** argv) {
    using namespace shadelab;
    const int size = argc > 1 ? std::atoi(argv[1]) : 512;
    const int lights = argc > 2 ? std::atoi(argv[2]) : 4;
    const int frames = argc > 3 ? std::atoi(argv[3]) : 10;
    const char* shading_name = argc > 4 ? argv[4] : "phong";
    const long triangles = argc > 5 ? std::atol(argv[5]) : 0;
    const int threads = argc > 6 ? std::atoi(argv[6]) : 1;
    const Shading shading = !std::strcmp(shading_name, "gouraud") ? Shading::gouraud
                            : !std::strcmp(shading_name, "flat")  ? Shading::flat
                                                                  : Shading::phong;
    // A UV sphere of s stacks and 2s slices has 4 s (s - 1) triangles.
    const int stacks = triangles > 0 ? int(std::lround((1.0 + std::sqrt(1.0 + double(triangles))) / 2.0)) : 48;
    const auto mesh = std::make_shared<const Mesh>(make_uv_sphere(stacks, 2 * stacks));
    const bench::Frame frame = bench::sphere_frame(size, shading, lights, mesh);
    std::unique_ptr<ThreadPool> pool = threads > 1 ? std::make_unique<ThreadPool>(unsigned(threads)) : nullptr;
    Renderer renderer(pool.get());
    double sum = 0.0;
    std::vector<double> ms;
    for (int f = 0; f <= frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        sum += renderer.render(frame.material, frame.scene, *frame.mesh).pixels[0].x;
        if (f > 0) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("%d frames of %d² with %d lights, %s shading, %zu triangles", frames + 1, size, lights, shading_name,
                mesh->triangle_count());
    if (!ms.empty()) std::printf(": fastest %.3f ms, median %.3f ms", ms.front(), ms[ms.size() / 2]);
    std::printf("\n");
    return std::isfinite(sum) ? 0 : 1;
}
