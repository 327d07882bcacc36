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

// The colour space a display() call names: a name, a Preset, or None (the preset
// given as `overflow`, else classic).
ColorSpace color_space_of(const py::object& color_space, const py::object& overflow) {
    const py::object& source = color_space.is_none() ? overflow : color_space;
    if (py::isinstance<PresetHandle>(source))
        return source.cast<const PresetHandle&>().preset.scene.value_or(Scene{}).render.color_space;
    if (color_space.is_none()) return ColorSpace::classic;
    const std::string name = py::str(color_space);
    if (const auto space = parse_enum<ColorSpace>(name)) return *space;
    std::string known;
    for (std::string_view c : preset_field("scene.render.color_space").choices) known += (known.empty() ? "" : ", ") + std::string(c);
    throw py::value_error("display(): color_space: expected one of " + known + " (or a Preset), got " +
                          py::repr(color_space).cast<std::string>());
}

}  // namespace

void bind_images(py::module_& m) {
    m.def("display", [](const py::object& image, const py::object& overflow, const py::object& color_space) {
        const Overflow rule = overflow_of(overflow);
        const ColorSpace space = color_space_of(color_space, overflow);
        const Image radiance = image_from_array(image, "display()");
        std::vector<std::uint8_t> rgb(radiance.pixels.size() * 3);
        {
            py::gil_scoped_release release;
            write_display_bytes(radiance, rule, 0, radiance.width, rgb, space);
        }
        return bytes_to_array(std::move(rgb), radiance.width, radiance.height);
    }, py::arg("image"), py::arg("overflow") = "clamp", py::arg("color_space") = py::none(), R"doc(
The 8-bit display pixels of a radiance image: exactly the bytes `shadelab render` writes to a PNG.

image: float32 (or any real) array of shape (height, width, 3), as render() returns.
overflow: "clamp" (each channel to [0,1]) or "normalize" (the whole image divided
    by its largest channel value), the rules of docs/model.md; or a Preset, whose
    scene.render.overflow is used, as the CLI does.
color_space: "classic" (the values are display values) or "linear" (linear light,
    sRGB-encoded after the overflow step), docs/model.md; or a Preset. None (the
    default): the Preset given as overflow, if it is one, else "classic".
Returns a numpy.ndarray of uint8, shape (height, width, 3): round(255 I) (classic)
or round(255 encode_srgb(I)) (linear).

    pixels = shadelab.display(shadelab.render(p), overflow=p))doc");
}

}  // namespace shadelab::python
