// shadelab.export_gltf / export_mtl: a preset's material as glTF 2.0 or
// Wavefront MTL, the files `shadelab export` and `shadelab export-mtl` write
// (docs/gltf.md, docs/presets.md).
#include "python/src/bindings.h"

#include "core/formats/atomic_file.h"
#include "core/formats/file_kind.h"
#include "core/formats/gltf_io.h"
#include "core/formats/mesh_source.h"
#include "core/formats/mtl_io.h"
#include "core/model/enum_names.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace shadelab::python {

namespace {

void warn_all(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

// The preview mesh of an export, as `shadelab export --mesh` chooses it:
// "preset" (the preset's own), a shape name, a .gltf/.glb file, or None.
std::optional<Mesh> export_mesh(const PresetHandle& handle, const py::object& mesh, std::vector<std::string>& warnings) {
    if (mesh.is_none()) return std::nullopt;
    const std::string choice = py::str(mesh);
    MeshSpec spec = handle.preset.scene.value_or(Scene{}).mesh;
    std::filesystem::path base = handle.folder;
    if (choice != "preset") {
        if (auto shape = parse_enum<MeshShape>(choice); shape && *shape != MeshShape::file) {
            spec.shape = *shape;
        } else {
            spec.shape = MeshShape::file;  // a file named here is relative to the current folder
            spec.path = choice;
            base.clear();
        }
    }
    py::gil_scoped_release release;
    return build_mesh(spec, base, &warnings);
}

void export_gltf(const PresetHandle& handle, const std::filesystem::path& path, const py::object& mesh, bool lights,
                 double metallic) {
    const std::string ext = lower_extension(path);
    if (ext != ".gltf" && ext != ".glb")
        throw py::value_error("export_gltf(): " + path.string() + ": the file name must end in .gltf or .glb");
    if (!(metallic >= 0.0 && metallic <= 1.0))
        throw py::value_error("export_gltf(): metallic: expected a number in [0,1], got " + std::to_string(metallic));
    std::vector<std::string> warnings;
    GltfExportOptions options;
    options.binary = ext == ".glb";
    options.lights = lights;
    options.metallic = metallic;
    options.mesh = export_mesh(handle, mesh, warnings);
    {
        py::gil_scoped_release release;
        const std::vector<std::string> more = write_gltf(path, handle.preset, options);
        warnings.insert(warnings.end(), more.begin(), more.end());
    }
    warn_all(warnings);
}

py::object export_mtl(const PresetHandle& handle, const std::optional<std::filesystem::path>& path,
                      const std::optional<std::string>& name) {
    if (!handle.preset.material)
        throw py::value_error(handle.source + ": has no material to export (it is a scene-only preset)");
    const std::string newmtl = name ? *name
                               : !handle.preset.name.empty() ? handle.preset.name
                                                             : std::filesystem::path(handle.source).stem().string();
    std::string comment = "From the Shadelab preset " + handle.source;
    if (!handle.preset.description.empty()) comment += "\n" + handle.preset.description;
    const std::string text = format_mtl(newmtl, *handle.preset.material, comment);
    if (!path) return py::str(text);
    write_file_atomically(*path, text);
    return py::none();
}

}  // namespace

void bind_interchange(py::module_& m) {
    m.def("export_gltf", &export_gltf, py::arg("preset"), py::arg("path"), py::kw_only(),
          py::arg("mesh") = "preset", py::arg("lights") = false, py::arg("metallic") = 0.0, R"doc(
Writes the preset's material as a glTF 2.0 asset, as `shadelab export` does (docs/gltf.md).

path: OUT.gltf (JSON, buffer embedded) or OUT.glb; written atomically.
mesh: "preset" (default: the preset's own mesh), a shape name ("sphere", "torus", ...),
    a .gltf/.glb file to put the material on, or None for the material alone.
lights: also write the scene's lights (KHR_lights_punctual) and its camera.
metallic: metallicFactor in [0,1] (0 keeps kd and ks exactly).
What glTF cannot hold, or what had to be clamped, is reported as a warning.)doc");
    m.def("export_mtl", &export_mtl, py::arg("preset"), py::arg("path") = py::none(), py::kw_only(),
          py::arg("name") = py::none(), R"doc(
The preset's material as Wavefront MTL, as `shadelab export-mtl` writes it.

path: the .mtl file to write atomically; None returns the text instead.
name: the newmtl name (default: the preset's name, else its file's stem).
ValueError for a scene-only preset.)doc");
}

}  // namespace shadelab::python
