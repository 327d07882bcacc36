// shadelab.render: a preset to linear radiance, a numpy array that owns the
// renderer's own buffer (no copy), drawn with the GIL released on a thread pool.
#include "python/src/bindings.h"

#include "core/formats/gltf_io.h"
#include "core/formats/mesh_source.h"
#include "core/model/fields.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"
#include "core/render/thread_pool.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>

namespace shadelab::python {

namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "an Image's pixels are packed RGB floats");

std::mutex pool_mutex;
ThreadPool* pool = nullptr;

// One pool, one thread per core, made on first use. It is never destroyed:
// joining its workers while the interpreter shuts down gains nothing. A forked
// child (multiprocessing) has none of the workers, so it makes a pool of its own.
ThreadPool* shared_pool() {
    std::lock_guard lock(pool_mutex);
    if (!pool) {
        static const bool registered = [] { return pthread_atfork(nullptr, nullptr, [] { pool = nullptr; }) == 0; }();
        (void)registered;
        pool = new ThreadPool(0);
    }
    return pool;
}

// What render() draws: the preset's material (the defaults when it has none)
// and scene (likewise), at the size asked for.
struct RenderInput {
    Material material;
    Scene scene;
    std::filesystem::path folder;
};

void check_size(const char* name, const std::optional<int>& value, const Field& field) {
    if (value && !field_accepts(field, *value))
        throw py::value_error(std::string("render(): ") + name + ": expected an integer " + field_range_text(field) +
                              ", got " + std::to_string(*value));
}

RenderInput render_input(const PresetHandle& handle, std::optional<int> width, std::optional<int> height) {
    check_size("width", width, preset_field("scene.render.width"));
    check_size("height", height, preset_field("scene.render.height"));
    RenderInput input{handle.preset.material.value_or(Material{}), handle.preset.scene.value_or(Scene{}), handle.folder};
    if (width) input.scene.render.width = *width;
    if (height) input.scene.render.height = *height;
    return input;
}

// The C++ work of one call, the same for render() and the benchmark's C++ timing.
Image render_image(const RenderInput& input, ThreadPool* threads, std::vector<std::string>* warnings) {
    const Mesh mesh = build_mesh(input.scene.mesh, input.folder, warnings);
    Renderer renderer(threads);
    renderer.render(input.material, input.scene, mesh);
    return renderer.take_image();
}

struct PoolChoice {
    std::optional<ThreadPool> own;
    ThreadPool* chosen = nullptr;
};
void choose_pool(PoolChoice& choice, std::optional<int> threads) {
    if (threads && *threads < 1) throw py::value_error("render(): threads: expected an integer >= 1, got " + std::to_string(*threads));
    if (!threads) choice.chosen = shared_pool();
    else if (*threads > 1) choice.chosen = &choice.own.emplace(static_cast<unsigned>(*threads));
}

// The names of aov= as a request; "combined" adds nothing (it is always there).
TermRequest term_request(const std::vector<std::string>& names) {
    TermRequest request;
    for (const std::string& name : names) {
        if (name == "combined") continue;
        const std::optional<TermSpec> spec = parse_term(name);
        if (!spec)
            throw py::value_error("render(): aov: no term named '" + name +
                                  "' (terms: emission, ambient, diffuse, specular, global_ambient, normal, combined, and per "
                                  "light light<i>, n_dot_l<i>, spec_cos<i>, f_att<i>, spot<i>, <i> from 0)");
        if (std::find(request.terms.begin(), request.terms.end(), *spec) != request.terms.end())
            throw py::value_error("render(): aov: " + name + " is named twice");
        request.terms.push_back(*spec);
    }
    return request;
}

// render(aov=[...]): the term render, whose images the arrays share (no copy): one
// capsule owns the TermRender, and every array holds it.
py::dict render_aov(const RenderInput& input, ThreadPool* threads, const std::vector<std::string>& names) {
    const TermRequest request = term_request(names);
    std::vector<std::string> warnings;
    TermRender* render = nullptr;
    std::string error;
    {
        py::gil_scoped_release release;
        try {
            const Mesh mesh = build_mesh(input.scene.mesh, input.folder, &warnings);
            Renderer renderer(threads);
            render = new TermRender(render_terms(renderer, input.material, input.scene, mesh, request));
        } catch (const TermRequestError& e) {
            error = e.what();
        }
    }
    if (!render) throw py::value_error("render(): aov: " + error);
    py::capsule owner(render, [](void* p) { delete static_cast<TermRender*>(p); });
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    const py::ssize_t w = render->width, h = render->height, f = sizeof(float);
    py::dict result;
    result["combined"] = py::array_t<float>({h, w, py::ssize_t(3)}, {w * 3 * f, 3 * f, f},
                                            reinterpret_cast<float*>(render->combined.pixels.data()), owner);
    for (TermImage& term : render->terms) {
        const py::ssize_t c = term.channels;
        if (c == 1) result[py::str(term.name)] = py::array_t<float>({h, w}, {w * f, f}, term.pixels.data(), owner);
        else result[py::str(term.name)] = py::array_t<float>({h, w, c}, {w * c * f, c * f, f}, term.pixels.data(), owner);
    }
    result["covered"] = py::array_t<std::uint8_t>({h, w}, {w, py::ssize_t(1)}, render->covered.data(), owner);
    return result;
}

py::object render(const PresetHandle& handle, std::optional<int> width, std::optional<int> height,
                  std::optional<std::vector<std::string>> aov, std::optional<int> threads) {
    const RenderInput input = render_input(handle, width, height);
    PoolChoice pools;
    choose_pool(pools, threads);
    if (aov) return render_aov(input, pools.chosen, *aov);
    std::vector<std::string> warnings;
    Image* image = nullptr;
    {
        py::gil_scoped_release release;
        image = new Image(render_image(input, pools.chosen, &warnings));
    }
    py::capsule owner(image, [](void* p) { delete static_cast<Image*>(p); });
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    const py::ssize_t w = image->width, h = image->height, pixel = sizeof(glm::vec3);
    return py::array_t<float>({h, w, py::ssize_t(3)}, {w * pixel, pixel, py::ssize_t(sizeof(float))},
                              reinterpret_cast<float*>(image->pixels.data()), owner);
}

// The median seconds of `repeat` calls of the C++ work render() does, timed in
// C++: what bench/python_overhead.py compares render() with.
double cpp_render_seconds(const PresetHandle& handle, std::optional<int> width, std::optional<int> height, int repeat) {
    const RenderInput input = render_input(handle, width, height);
    ThreadPool* threads = shared_pool();
    std::vector<double> seconds;
    py::gil_scoped_release release;
    for (int i = 0; i < std::max(repeat, 1); ++i) {
        const auto start = std::chrono::steady_clock::now();
        const Image image = render_image(input, threads, nullptr);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    return seconds[seconds.size() / 2];
}

}  // namespace

void bind_render(py::module_& m) {
    m.def("render", &render, py::arg("preset"), py::arg("width") = py::none(), py::arg("height") = py::none(),
          py::arg("aov") = py::none(), py::kw_only(), py::arg("threads") = py::none(), R"doc(
Renders a preset with Shadelab's CPU renderer and returns its linear radiance.

Returns a numpy.ndarray of float32, shape (height, width, 3), rows from the
top: the intensity of each channel before the overflow rule (values may
exceed 1). shadelab.display() turns it into the bytes `shadelab render`
writes to a PNG. The array owns the renderer's buffer; nothing is copied.

width, height: the image size (default: the preset's scene.render size), each
    in the range of the field table.
threads: None (default) draws on a shared pool of one thread per core;
    1 draws on the calling thread alone (one render per process, as a Dask
    worker does); N > 1 on a pool of N threads made for this call.

The GIL is released while it draws, so other Python threads run meanwhile.
A glTF mesh ("shape": "file") is found relative to the preset's file.
ValueError for a size out of range or a mesh file that cannot be read.

aov: a list of term names, as `shadelab render --aov` takes them (ambient,
    diffuse, specular, emission, global_ambient, normal, light0, n_dot_l0,
    spec_cos0, f_att0, spot0, ...). Then a dict is returned instead, in the
    list's order: each term's float32 array, (height, width, 3) for colour
    terms and the normal, (height, width) for the scalar fields, plus
    "combined" (the radiance, (height, width, 3)) and "covered" (uint8
    (height, width), 1 where a surface is). On covered pixels
    ((emission + ambient) + diffuse) + specular, summed in float32 in that
    order, equals combined exactly; elsewhere every term is 0 and combined is
    the background. The arrays share the render's buffers (no copy).
    ValueError for an unknown name or a light the scene does not have.

    image = shadelab.render(shadelab.load("gold"), 256, 256)
    image.shape   # (256, 256, 3)
    terms = shadelab.render(shadelab.load("gold"), 64, 64, aov=["diffuse", "specular"])
    terms["diffuse"].shape   # (64, 64, 3))doc");
    m.def("_cpp_render_seconds", &cpp_render_seconds, py::arg("preset"), py::arg("width") = py::none(),
          py::arg("height") = py::none(), py::arg("repeat") = 20,
          "Benchmark helper: the median seconds of the C++ work of render(), timed in C++.");
}

}  // namespace shadelab::python
