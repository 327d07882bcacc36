// shadelab.display: radiance to the 8-bit display bytes `shadelab render`
// writes, by the overflow rule of docs/model.md (core/render/display.h).
#include "python/src/bindings.h"

#include "core/model/enum_names.h"
#include "core/model/fields.h"
#include "core/render/display.h"

#include <pybind11/numpy.h>


namespace shadelab::python {

namespace {

// The overflow rule a display() call names: a rule's name, or the preset whose scene says it.
Overflow overflow_of(const py::object& overflow) {
    if (py::isinstance<PresetHandle>(overflow))
        return overflow.cast<const PresetHandle&>().preset.scene.value_or(Scene{}).render.overflow;
    const std::string name = py::str(overflow);
    if (const auto rule = parse_enum<Overflow>(name)) return *rule;
    std::string known;
    for (std::string_view c : preset_field("scene.render.overflow").choices) known += (known.empty() ? "" : ", ") + std::string(c);
    throw py::value_error("display(): overflow: expected one of " + known + " (or a Preset), got " +
                          py::repr(overflow).cast<std::string>());
}

}  // namespace

void bind_images(py::module_& m) {
    m.def("display", [](const py::object& image, const py::object& overflow) {
        const Overflow rule = overflow_of(overflow);
        const Image radiance = image_from_array(image, "display()");
        std::vector<std::uint8_t> rgb(radiance.pixels.size() * 3);
        {
            py::gil_scoped_release release;
            write_display_bytes(radiance, rule, 0, radiance.width, rgb);
        }
        return bytes_to_array(std::move(rgb), radiance.width, radiance.height);
    }, py::arg("image"), py::arg("overflow") = "clamp", R"doc(
The 8-bit display pixels of a radiance image: exactly the bytes `shadelab render` writes to a PNG.

image: float32 (or any real) array of shape (height, width, 3), as render() returns.
overflow: "clamp" (each channel to [0,1]) or "normalize" (the whole image divided
    by its largest channel value), the rules of docs/model.md; or a Preset, whose
    scene.render.overflow is used, as the CLI does.
Returns a numpy.ndarray of uint8, shape (height, width, 3): round(255 I), no gamma.

    pixels = shadelab.display(shadelab.render(p), overflow=p))doc");
}

}  // namespace shadelab::python
