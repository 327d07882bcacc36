// shadelab.library(): the user's presets and the shipped ones, listed, found,
// loaded and saved into as the editor and `shadelab preset` do
// (core/library/preset_library.h, docs/presets.md).
#include "python/src/bindings.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <dlfcn.h>

#include <cstdlib>

namespace shadelab::python {

namespace {

// This module's own file.
std::filesystem::path module_file() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&module_file), &info) == 0 || !info.dli_fname) return {};
    return std::filesystem::path(info.dli_fname);
}

PresetPtr load_entry(const PresetLibrary& library, const std::string& name) {
    std::vector<std::string> warnings;
    auto handle = std::make_shared<PresetHandle>();
    const std::filesystem::path path = library.resolve(name);
    handle->preset = library.load(name, &warnings);
    handle->source = path.string();
    handle->folder = path.parent_path();
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    return handle;
}

}  // namespace

PresetLibrary python_library() {
    // Installed, the module lies in <prefix>/SHADELAB_PYTHON_DIR/shadelab and the
    // presets in <prefix>/share: the search is made as for an executable in
    // <prefix>/bin. In the build tree the module itself is inside the build
    // folder, for which the search offers the source tree's presets.
    const char* env = std::getenv("SHADELAB_PRESETS_DIR");
    const std::filesystem::path self = module_file();
    const std::filesystem::path as_installed = self.parent_path() / SHADELAB_PYTHON_TO_BINDIR / "shadelab";
    std::vector<ShippedPresetsCandidate> search = shipped_presets_search(env, as_installed);
    const std::vector<ShippedPresetsCandidate> in_build = shipped_presets_search(env, self);
    search.insert(search.end(), in_build.begin(), in_build.end());
    return PresetLibrary(choose_shipped_presets_dir(search), default_user_library_dir());
}

void bind_library(py::module_& m) {
    py::class_<LibraryEntry>(m, "LibraryEntry", "One preset of the library, as `shadelab preset list` shows it.")
        .def_readonly("name", &LibraryEntry::name, "The library name (the file name without .json).")
        .def_readonly("category", &LibraryEntry::category, "\"materials\", \"rigs\", \"artifacts\" or \"user\".")
        .def_property_readonly("origin", [](const LibraryEntry& e) {
            return e.origin == PresetOrigin::shipped ? "shipped" : "user";
        })
        .def_readonly("path", &LibraryEntry::path)
        .def_readonly("shadows_shipped", &LibraryEntry::shadows_shipped)
        .def_readonly("title", &LibraryEntry::title, "The preset's \"name\" field.")
        .def_readonly("description", &LibraryEntry::description)
        .def_readonly("has_material", &LibraryEntry::has_material)
        .def_readonly("has_scene", &LibraryEntry::has_scene)
        .def_readonly("problem", &LibraryEntry::problem, "Why the file does not load; empty when it does.")
        .def("__repr__", [](const LibraryEntry& e) {
            return "<shadelab.LibraryEntry " + e.name + " (" + e.category + ")>";
        });

    py::class_<PresetLibrary>(m, "Library", R"doc(
The preset library: the user's own presets ($XDG_DATA_HOME/shadelab/presets) and
the shipped ones. A user preset shadows a shipped one of the same name; every
write is atomic and keeps the previous file as NAME.json.bak.

    lib = shadelab.library()
    [e.name for e in lib.list() if e.category == "materials"]
    lib.save("my-gold", p))doc")
        .def_property_readonly("user_dir", &PresetLibrary::user_dir)
        .def_property_readonly("shipped_dir", &PresetLibrary::shipped_dir)
        .def("list", &PresetLibrary::list, "Every preset: the user's first, then the shipped ones by category.")
        .def("find", &PresetLibrary::find, py::arg("name"), "The entry `name` resolves to, or None.")
        .def("__contains__", [](const PresetLibrary& l, const std::string& name) { return l.find(name).has_value(); })
        .def("__iter__", [](const PresetLibrary& l) { return py::iter(py::cast(l.list())); })
        .def("__len__", [](const PresetLibrary& l) { return l.list().size(); })
        .def("load", &load_entry, py::arg("name"), "Loads the preset `name` (the user's if there is one).")
        .def("save", [](const PresetLibrary& l, const std::string& name, const PresetHandle& h) {
            return l.save(name, h.preset);
        }, py::arg("name"), py::arg("preset"), "Saves as the user preset `name` (replacing it, keeping a .bak); returns the path.")
        .def("save_as", [](const PresetLibrary& l, const std::string& name, const PresetHandle& h) {
            return l.save_as(name, h.preset);
        }, py::arg("name"), py::arg("preset"), "Like save(), but refuses to replace a user preset that exists.")
        .def("rename", &PresetLibrary::rename, py::arg("old"), py::arg("new"))
        .def("duplicate", &PresetLibrary::duplicate, py::arg("name"), py::arg("new"))
        .def("remove", &PresetLibrary::remove, py::arg("name"), "Deletes a user preset (kept as NAME.json.bak).")
        .def("user_path", &PresetLibrary::user_path, py::arg("name"), "Where the user preset `name` lives.")
        .def("__repr__", [](const PresetLibrary& l) {
            return "<shadelab.Library user=" + l.user_dir().string() + " shipped=" + l.shipped_dir().string() + ">";
        });

    m.def("library", [](const std::optional<std::filesystem::path>& user_dir,
                        const std::optional<std::filesystem::path>& shipped_dir) {
        const PresetLibrary found = python_library();
        return PresetLibrary(shipped_dir.value_or(found.shipped_dir()), user_dir.value_or(found.user_dir()));
    }, py::arg("user_dir") = py::none(), py::arg("shipped_dir") = py::none(),
          "The preset library: the user's ($XDG_DATA_HOME/shadelab/presets) and the shipped presets\n"
          "($SHADELAB_PRESETS_DIR, else those installed beside the module). Either folder may be given.");
}

}  // namespace shadelab::python
