// shadelab._files: what needs OpenImageIO, in a module of its own that
// shadelab loads on first use (OpenImageIO's libraries take longer to load
// than all the rest of the package): image files written as `shadelab render`
// writes them, and presets imported from MTL, glTF and images.
#include "python/src/bindings.h"

#include "core/formats/image_io.h"
#include "core/formats/preset_import.h"
#include "core/render/display.h"
#include "core/render/renderer.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cerrno>

namespace shadelab::python {

namespace {

using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// The image write_image writes, as the CLI makes it: display bytes as they
// are; radiance as is for a float format, else with the preset's overflow
// rule (clamp without a preset) applied first.
Image written_image(const py::object& array, const std::filesystem::path& path, const PresetHandle* preset) {
    if (py::isinstance<py::array_t<std::uint8_t>>(array)) {
        const ByteArray a = ByteArray::ensure(array);
        if (a.ndim() != 3 || a.shape(2) != 3)
            throw py::value_error("write_image(): expected an image of shape (height, width, 3)");
        std::vector<std::uint8_t> rgb(a.data(), a.data() + a.size());
        return image_from_display_bytes(rgb, static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
    }
    Image image = image_from_array(array, "write_image()");
    if (!is_float_format(path)) {
        const Overflow overflow = preset ? preset->preset.scene.value_or(Scene{}).render.overflow : Overflow::clamp;
        apply_overflow_in_place(image, overflow);
    }
    return image;
}

void write_file(const std::filesystem::path& path, const py::object& array, const std::optional<PresetPtr>& preset, int bits) {
    if (bits != 8 && bits != 16) throw py::value_error("write_image(): bits: expected 8 or 16, got " + std::to_string(bits));
    if (!can_write_format(path))
        throw py::value_error("write_image(): " + path.string() + ": no image format has the extension \"" +
                              path.extension().string() + "\"");
    const Image image = written_image(array, path, preset ? preset->get() : nullptr);
    ImageWriteOptions options;
    options.bits = bits;
    if (preset) options.preset_json = format_preset((*preset)->preset);
    // Display bytes are written as they are; radiance in the preset's colour space.
    const bool bytes = py::isinstance<py::array_t<std::uint8_t>>(array);
    if (preset && !bytes) options.color_space = (*preset)->preset.scene.value_or(Scene{}).render.color_space;
    py::gil_scoped_release release;
    write_image(path, image, options);
}

std::vector<PresetPtr> import_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        errno = ENOENT;
        PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
        throw py::error_already_set();
    }
    std::vector<std::string> warnings;
    std::vector<Preset> presets;
    {
        py::gil_scoped_release release;
        presets = import_presets(path, &warnings);
    }
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    std::vector<PresetPtr> handles;
    for (Preset& p : presets) {
        auto h = std::make_shared<PresetHandle>();
        h->preset = std::move(p);
        h->source = path.string();
        h->folder = path.parent_path();
        handles.push_back(std::move(h));
    }
    return handles;
}

}  // namespace

}  // namespace shadelab::python

PYBIND11_MODULE(_files, m) {
    using namespace shadelab::python;
    // The Preset type is the one shadelab._shadelab registers.
    py::module_::import("shadelab._shadelab");
    register_errors();
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) std::rethrow_exception(error);
        } catch (const shadelab::PresetImportError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    m.def("write_image", &write_file, py::arg("path"), py::arg("image"), py::arg("preset") = py::none(),
          py::arg("bits") = 8);
    m.def("import_file", &import_file, py::arg("path"));
}
