// shadelab_bench: our renderer and Mesa's llvmpipe on the scenes of issue 7, in one run.
//
//   shadelab_bench [Google Benchmark flags] [--summary=FILE] [--ours-only]
//
// --ours-only skips llvmpipe (for profiling our renderer).
// Each scene is drawn by `ours/<scene>` (core's Renderer on a pool of one thread per
// core), `ours_1thread/<scene>` (the Renderer without a pool, on the calling thread)
// and by `llvmpipe/<scene>` (llvmpipe at its default thread count). Before the
// benchmarks, the same program runs itself once more with LP_NUM_THREADS=1 to time
// llvmpipe on one thread (llvmpipe reads the variable once per process). At the end
// it prints a Markdown table: medians and our time divided by llvmpipe's per scene.
#include "bench/llvmpipe.h"
#include "bench/scenes.h"

#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace shadelab::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// --llvmpipe-child: median milliseconds per supported scene, one "name ms" line each.
int run_llvmpipe_child() {
    Llvmpipe gl;
    for (const BenchScene& scene : all_scenes()) {
        if (!std::all_of(scene.frames.begin(), scene.frames.end(), Llvmpipe::supports)) continue;
        for (const Frame& f : scene.frames) gl.draw(f);  // warm up: upload, compile
        std::vector<double> ms, cpu_ms;
        const auto start = std::chrono::steady_clock::now();
        while (ms.size() < 5 || (seconds_since(start) < 1.0 && ms.size() < 200)) {
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = process_cpu_ms();
            for (const Frame& f : scene.frames) gl.draw(f);
            ms.push_back(seconds_since(t0) * 1e3);
            cpu_ms.push_back(process_cpu_ms() - c0);
        }
        std::printf("%s %.4f %.4f\n", scene.name.c_str(), median(ms), median(cpu_ms));
    }
    return 0;
}

struct Timing {
    double wall_ms = -1, cpu_ms = -1;
};

std::map<std::string, Timing> llvmpipe_single_thread(const char* self) {
    std::map<std::string, Timing> result;
    const std::string command = std::string("LP_NUM_THREADS=1 '") + self + "' --llvmpipe-child";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    char name[256];
    double ms = 0, cpu = 0;
    while (std::fscanf(pipe, "%255s %lf %lf", name, &ms, &cpu) == 3) result[name] = {ms, cpu};
    pclose(pipe);
    return result;
}

struct Shared {
    std::vector<BenchScene> scenes;
    std::map<std::string, double> covered_pixel_lights;  // per scene: covered pixels x lights, summed over frames
    ThreadPool pool;
    Renderer renderer{&pool};
    Renderer single_thread;
    std::unique_ptr<Llvmpipe> gl;
};

void ours(benchmark::State& state, Shared* shared, const BenchScene* scene) {
    for (auto _ : state)
        for (const Frame& f : scene->frames) benchmark::DoNotOptimize(shared->renderer.render(f.material, f.scene, *f.mesh));
    state.counters["covered_px_x_lights"] = shared->covered_pixel_lights[scene->name];
}

void ours_1thread(benchmark::State& state, Shared* shared, const BenchScene* scene) {
    for (const Frame& f : scene->frames) shared->single_thread.render(f.material, f.scene, *f.mesh);  // buffers
    for (auto _ : state)
        for (const Frame& f : scene->frames)
            benchmark::DoNotOptimize(shared->single_thread.render(f.material, f.scene, *f.mesh));
}

void llvmpipe(benchmark::State& state, Shared* shared, const BenchScene* scene) {
    for (const Frame& f : scene->frames) shared->gl->draw(f);  // upload and compile outside the timing
    for (auto _ : state)
        for (const Frame& f : scene->frames) shared->gl->draw(f);
}

// Keeps the median (or the only) real time of every benchmark, in milliseconds.
class SummaryReporter : public benchmark::ConsoleReporter {
public:
    std::map<std::string, Timing> ms;
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            const double unit = run.time_unit == benchmark::kMillisecond ? 1.0 : 1e-3;
            const Timing t{run.GetAdjustedRealTime() * unit, run.GetAdjustedCPUTime() * unit};
            const std::string name = run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args);
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") ms[name] = t, medians_.insert(name);
            if (run.run_type == Run::RT_Iteration && !medians_.count(name)) ms[name] = t;
        }
        ConsoleReporter::ReportRuns(runs);
    }

private:
    std::set<std::string> medians_;
};

// How fast this machine runs the simplest work there is: eight independent chains of
// 64-bit additions, so that nothing but the core's issue rate limits them (at four per
// cycle, a 2.6 GHz core would do 10.4 per ns).
// Best of five runs of 10^8 additions, in additions per nanosecond. Printed with the
// results so that absolute times from a shared or throttled machine can be read.
double additions_per_ns() {
    constexpr int kRounds = 12'500'000;
    double best = 0.0;
    for (int run = 0; run < 5; ++run) {
        long chain[8] = {0, 1, 2, 3, 4, 5, 6, 7};
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < kRounds; ++i)
            for (long& c : chain) {
                c += 3;
                __asm__ volatile("" : "+r"(c));  // keeps each addition, and the chains apart
            }
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
        long sum = 0;
        for (long c : chain) sum += c;
        if (sum != 8L * 3 * kRounds + 28) std::abort();
        best = std::max(best, 8.0 * kRounds / ns);
    }
    return best;
}

// The Markdown table of docs/BENCHMARKS.md: wall-clock medians, process CPU time
// (all threads) and the headline ratios, ours / llvmpipe.
std::string summary_table(const Shared& shared, const SummaryReporter& report, const std::map<std::string, Timing>& single) {
    std::ostringstream out;
    out << "| scene | ours (ms) | llvmpipe (ms) | **ours / llvmpipe** | ours 1 thread (ms) | llvmpipe 1 thread (ms) "
           "| ours / llvmpipe, 1 thread each | ours CPU (ms) | llvmpipe CPU (ms) | CPU ratio | ns per covered pixel x light |\n";
    out << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    const auto get = [](const std::map<std::string, Timing>& m, const std::string& k) {
        const auto it = m.find(k);
        return it == m.end() ? Timing{} : it->second;
    };
    const auto cell = [](double v, const char* format) {
        char text[64];
        if (!(v >= 0)) return std::string("n/a");
        std::snprintf(text, sizeof text, format, v);
        return std::string(text);
    };
    const auto ratio = [](double a, double b) { return a >= 0 && b > 0 ? a / b : -1.0; };
    for (const BenchScene& scene : shared.scenes) {
        const Timing o = get(report.ms, "ours/" + scene.name), g = get(report.ms, "llvmpipe/" + scene.name);
        const Timing o1 = get(report.ms, "ours_1thread/" + scene.name);
        const Timing g1 = get(single, scene.name);
        if (o.wall_ms < 0 && g.wall_ms < 0) continue;  // filtered out of this run
        const auto it = shared.covered_pixel_lights.find(scene.name);
        const double pl = it == shared.covered_pixel_lights.end() ? -1 : it->second;
        out << "| " << scene.name << " | " << cell(o.wall_ms, "%.3f") << " | " << cell(g.wall_ms, "%.3f") << " | **"
            << cell(ratio(o.wall_ms, g.wall_ms), "%.3f") << "** | " << cell(o1.wall_ms, "%.3f") << " | "
            << cell(g1.wall_ms, "%.3f") << " | " << cell(ratio(o1.wall_ms, g1.wall_ms), "%.3f") << " | " << cell(o.cpu_ms, "%.3f") << " | "
            << cell(g.cpu_ms, "%.3f") << " | " << cell(ratio(o.cpu_ms, g.cpu_ms), "%.3f") << " | "
            << cell(pl > 0 && o.wall_ms >= 0 ? o.wall_ms * 1e6 / pl : -1, "%.2f") << " |\n";
    }
    return out.str();
}

}  // namespace
}  // namespace shadelab::bench

int main(int argc, char** argv) {
    using namespace shadelab;
    using namespace shadelab::bench;
    if (argc > 1 && std::strcmp(argv[1], "--llvmpipe-child") == 0) return run_llvmpipe_child();
    std::string summary_path;
    bool with_llvmpipe = true;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--summary=", 10) == 0) summary_path = argv[i] + 10;
        else if (std::strcmp(argv[i], "--ours-only") == 0) with_llvmpipe = false;
        else args.push_back(argv[i]);
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());

    std::map<std::string, Timing> single;
    if (with_llvmpipe) {
        std::cerr << "llvmpipe on one thread (LP_NUM_THREADS=1), in a child process...\n";
        single = llvmpipe_single_thread(std::filesystem::read_symlink("/proc/self/exe").c_str());
    }

    Shared shared;
    shared.scenes = all_scenes();
    if (with_llvmpipe) shared.gl = std::make_unique<Llvmpipe>();
    for (const BenchScene& scene : shared.scenes) {
        double covered = 0;
        for (const Frame& f : scene.frames) {
            shared.renderer.render(f.material, f.scene, *f.mesh);
            const auto& depth = shared.renderer.depth();
            covered += double(std::count_if(depth.begin(), depth.end(), [](float d) { return d > 0.0f; })) *
                       double(std::max<std::size_t>(1, f.scene.lights.size()));
        }
        shared.covered_pixel_lights[scene.name] = covered;
        benchmark::RegisterBenchmark(("ours/" + scene.name).c_str(), ours, &shared, &scene)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
        benchmark::RegisterBenchmark(("ours_1thread/" + scene.name).c_str(), ours_1thread, &shared, &scene)
            ->Unit(benchmark::kMillisecond)->UseRealTime();
        if (with_llvmpipe && std::all_of(scene.frames.begin(), scene.frames.end(), Llvmpipe::supports))
            benchmark::RegisterBenchmark(("llvmpipe/" + scene.name).c_str(), llvmpipe, &shared, &scene)
                ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
    }
    SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    std::ostringstream calibration;
    calibration.precision(2);
    calibration << std::fixed << "Machine: " << additions_per_ns()
                << " independent integer additions per ns (best of 5; four per cycle at 2.6 GHz would be 10.4)\n\n";
    const std::string table = calibration.str() + summary_table(shared, reporter, single);
    std::cout << "\nReference: " << (shared.gl ? shared.gl->renderer_name() : "none") << "; our pool: " << shared.pool.size() << " threads\n\n"
              << table;
    if (!summary_path.empty()) std::ofstream(summary_path) << table;
    return 0;
}
