// shadelab.load / loads / Preset: preset files read, edited and written as the
// CLI reads, edits (`--set`) and writes them (docs/presets.md, docs/python.md).
#include "python/src/bindings.h"

#include "core/formats/atomic_file.h"
#include "core/formats/preset_overrides.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cerrno>
#include <system_error>

namespace shadelab::python {

namespace {

// Problems that do not stop a load (unknown fields) reach Python as warnings.
void warn_all(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) != 0) throw py::error_already_set();
}

PresetPtr handle_of(Preset preset, std::string source, std::filesystem::path folder) {
    auto handle = std::make_shared<PresetHandle>();
    handle->preset = std::move(preset);
    handle->source = std::move(source);
    handle->folder = std::move(folder);
    return handle;
}

// A missing or unreadable file is an OSError naming it, as open() raises.
void check_readable(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        errno = ENOENT;
        PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
        throw py::error_already_set();
    }
}

// A library name, unless it looks like a file (as `shadelab export-mtl` tells them apart).
bool names_a_file(const std::string& text) {
    return text.find('/') != std::string::npos || std::filesystem::path(text).extension() == ".json";
}

PresetPtr load(const py::object& path_like) {
    const std::string path_or_name = py::str(py::module_::import("os").attr("fspath")(path_like));
    std::vector<std::string> warnings;
    PresetPtr handle;
    if (!names_a_file(path_or_name)) {
        const PresetLibrary library = python_library();
        if (library.find(path_or_name)) {
            const std::filesystem::path path = library.resolve(path_or_name);
            handle = handle_of(library.load(path_or_name, &warnings), path.string(), path.parent_path());
        }
    }
    if (!handle) {
        const std::filesystem::path path(path_or_name);
        check_readable(path);
        handle = handle_of(load_preset(path, &warnings), path.string(), path.parent_path());
    }
    warn_all(warnings);
    return handle;
}

PresetPtr loads(std::string_view text, const std::string& source) {
    std::vector<std::string> warnings;
    PresetPtr handle = handle_of(parse_preset(text, source, &warnings), source, {});
    warn_all(warnings);
    return handle;
}

void save(const PresetHandle& handle, const std::filesystem::path& path, bool keep_backup) {
    write_file_atomically(path, format_preset(handle.preset), AtomicWriteOptions{.keep_backup = keep_backup});
}

std::vector<std::string> validate(const PresetHandle& handle) {
    std::vector<std::string> messages;
    for (const PresetError& e : preset_problems(format_preset(handle.preset), handle.source)) messages.push_back(e.what());
    return messages;
}

std::string repr(const PresetHandle& handle) {
    std::string kind = handle.preset.material && handle.preset.scene ? "material and scene"
                       : handle.preset.material                        ? "material"
                       : handle.preset.scene                           ? "scene"
                                                                       : "empty";
    return "<shadelab.Preset " + py::repr(py::str(handle.preset.name)).cast<std::string>() + " (" + kind + ") from " +
           handle.source + ">";
}

}  // namespace

void bind_presets(py::module_& m) {
    py::class_<PresetHandle, PresetPtr> preset(m, "Preset", R"doc(
A Shadelab preset: a material, a scene (lights, camera, mesh, render settings), or both.

Read one with shadelab.load() or shadelab.loads(). Fields read and write as
attributes, each checked against the field table as the loader checks a file:

    p = shadelab.load("gold")
    p.material.kd = (0.8, 0.2, 0.1)
    p.scene.lights[0].position = [1, 2, 3]
    p.set("shininess", 80)          # the grammar of `shadelab render --set`
    p.save("gold-red.json")

A value the loader refuses raises ValueError naming the field, and the preset
is left as it was.)doc");
    preset.def(py::init([] { return loads("{\"shadelab\": 1}", "<new preset>"); }),
               "An empty preset (no material, no scene): what {\"shadelab\": 1} reads as.");
    preset.def("dumps", [](const PresetHandle& h) { return format_preset(h.preset); },
               "The preset's canonical JSON text, exactly what save() and the CLI write.");
    preset.def("save", [](const PresetHandle& h, const std::filesystem::path& path, bool keep_backup) {
                   py::gil_scoped_release release;
                   save(h, path, keep_backup);
               },
               py::arg("path"), py::kw_only(), py::arg("keep_backup") = false,
               "Writes the canonical text to `path` atomically: the file is replaced whole or not at all\n"
               "(keep_backup keeps the old file as PATH.bak). OSError when it cannot be written.");
    preset.def("validate", &validate,
               "Every problem of the preset as `shadelab preset validate` words it (empty: none).");
    preset.def("set", [](PresetHandle& h, const std::string& path, const py::object& value) { set_field(h, path, value); },
               py::arg("path"), py::arg("value"),
               "Sets one field by its `--set` path (\"scene.lights[0].position\", or an alias such as\n"
               "\"shininess\"); lights[N] with N the number of lights appends one. ValueError if refused.");
    preset.def("get", [](const PresetHandle& h, const std::string& path) {
                   return get_field(h, expand_field_alias(path));
               },
               py::arg("path"), "The value of one field by its `--set` path.");
    preset.def("copy", [](const PresetHandle& h) { return std::make_shared<PresetHandle>(h); }, "An independent copy.");
    preset.def("__copy__", [](const PresetHandle& h) { return std::make_shared<PresetHandle>(h); });
    preset.def("__deepcopy__", [](const PresetHandle& h, py::dict) { return std::make_shared<PresetHandle>(h); });
    preset.def("to_dict", &preset_data, "The preset as plain Python data (what json.loads(dumps()) gives).");
    preset.def("__eq__", [](const PresetHandle& a, const PresetHandle& b) {
        return format_preset(a.preset) == format_preset(b.preset);
    });
    preset.def("__repr__", &repr);
    preset.def_property("name", [](const PresetHandle& h) { return h.preset.name; },
                        [](PresetHandle& h, const py::object& v) { set_field(h, "name", v); }, "The display name.");
    preset.def_property("description", [](const PresetHandle& h) { return h.preset.description; },
                        [](PresetHandle& h, const py::object& v) { set_field(h, "description", v); });
    preset.def_property_readonly("has_material", [](const PresetHandle& h) { return h.preset.material.has_value(); });
    preset.def_property_readonly("has_scene", [](const PresetHandle& h) { return h.preset.scene.has_value(); });
    preset.def_property_readonly("source", [](const PresetHandle& h) { return h.source; },
                                 "The file (or text) the preset was read from, as messages name it.");
    // Pickled as its canonical text, so presets travel to Dask workers.
    preset.def(py::pickle(
        [](const PresetHandle& h) { return py::make_tuple(format_preset(h.preset), h.source, h.folder.string()); },
        [](const py::tuple& t) {
            auto h = std::make_shared<PresetHandle>();
            h->preset = parse_preset(t[0].cast<std::string>(), t[1].cast<std::string>());
            h->source = t[1].cast<std::string>();
            h->folder = t[2].cast<std::string>();
            return h;
        }));

    m.def("load", &load, py::arg("path_or_name"), R"doc(
Reads a preset file, or a preset of the library by its name ("gold", "three-point").

A name without "/" and not ending in ".json" is looked up in the user's library
first, then in the shipped presets (shadelab.library()). Unknown fields are
kept and reported as warnings. OSError when the file is missing, ValueError
(naming the file and the field) when it is not a valid preset.)doc");
    m.def("validate_file", [](const py::object& path_like) {
        const std::filesystem::path path(py::str(py::module_::import("os").attr("fspath")(path_like)).cast<std::string>());
        check_readable(path);
        std::vector<std::string> messages;
        for (const PresetError& e : preset_problems(read_preset_text(path), path.string())) messages.push_back(e.what());
        return messages;
    }, py::arg("path"), R"doc(
Every problem of a preset file, one message per problem as `shadelab preset validate`
prints them ("<file>: <field>: <reason>"); empty when the file is a valid preset.
Unlike load(), a bad field does not hide the fields after it.)doc");
    m.def("loads", &loads, py::arg("text"), py::arg("source") = "<string>",
          "Parses preset JSON text; `source` names it in messages. ValueError when it is not a valid preset.");
}

}  // namespace shadelab::python
