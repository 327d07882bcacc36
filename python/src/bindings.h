// What the files of the Python module share: the Preset handle Python holds,
// the edits every setter goes through, and one bind_* function per concern
// (docs/python.md).
#pragma once

#include "core/formats/preset_io.h"

#include "core/library/preset_library.h"
#include "core/render/image.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace shadelab::python {

namespace py = pybind11;

// A Python `Preset`: the core preset, and where it came from (named in
// messages; a glTF mesh path is relative to its folder, docs/gltf.md).
struct PresetHandle {
    Preset preset;
    std::string source = "<preset>";
    std::filesystem::path folder;  // empty: the current folder
};
using PresetPtr = std::shared_ptr<PresetHandle>;

// Sets the field at `path` (the grammar of `--set`, core/formats/preset_overrides.h)
// to `value`, converted to JSON, through the loader: the preset is changed
// only when the loader accepts the result, else ValueError names the field.
void set_field(PresetHandle& handle, std::string_view path, const py::handle& value);
// The value at `path` as Python data (tuples for rgb/vec3); a field the
// preset leaves out reads as the field table's default.
py::object get_field(const PresetHandle& handle, std::string_view path);
// The preset as Python data (json.loads of its canonical text).
py::object preset_data(const PresetHandle& handle);
// `value` as JSON text (tuples and numpy arrays become lists).
std::string to_json(const py::handle& value);

// The preset library of a Python process: the user's, and the shipped presets
// found from where the module lies (installed, or in the build tree).
PresetLibrary python_library();

// An image from a float array of shape (height, width, 3); ValueError names `function`.
Image image_from_array(const py::handle& array, const char* function);
// A uint8 (height, width, 3) array that owns `bytes`.
py::array_t<std::uint8_t> bytes_to_array(std::vector<std::uint8_t> bytes, int width, int height);

// Every core error as the Python exception a user expects: bad input is a
// ValueError naming the file and the field, a file that cannot be read or
// written an OSError. Registered by each of the package's modules.
void register_errors();

// A PresetError as the ValueError Python sees: "<source>: <field>: <reason>".
[[noreturn]] void raise_value_error(const PresetError& error);

void bind_presets(py::module_& m);
void bind_fields(py::module_& m);
void bind_render(py::module_& m);
void bind_images(py::module_& m);
void bind_interchange(py::module_& m);
void bind_library(py::module_& m);

}  // namespace shadelab::python
