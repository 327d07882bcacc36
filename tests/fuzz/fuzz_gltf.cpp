// glTF / GLB import on arbitrary bytes (the format is told by the content, as
// `shadelab import` and `--mesh FILE` tell it): tinygltf plus our own checked
// reading of accessors, buffer views, buffers, nodes and materials.
//
// The only documented failure is a GltfError whose message starts with the
// file's name. A mesh that loads has every index in range, one finite unit
// normal per vertex and every vertex inside the unit sphere; every material
// either imports as a valid preset (its canonical text a fixed point) or says
// why not, naming the file.
#include "core/formats/gltf_io.h"
#include "core/formats/preset_io.h"

#include <glm/geometric.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace {

namespace fs = std::filesystem;

const std::string kSource = "fuzz.gltf";

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_gltf: %s\n%s\n", what, detail.c_str());
    std::abort();
}

void check_error(const shadelab::GltfError& e) {
    const std::string what = e.what();
    if (what.rfind(kSource + ": ", 0) != 0 || what.size() <= kSource.size() + 2)
        fail("a GltfError that does not name the file", what);
}

// An empty folder for relative buffer URIs, so that the files beside the fuzzer never matter.
struct EmptyFolder {
    fs::path path;
    EmptyFolder() {
        std::error_code ec;
        path = fs::temp_directory_path(ec) / ("shadelab-fuzz-gltf-" + std::to_string(::getpid()));
        fs::create_directories(path, ec);
    }
    ~EmptyFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

void check_mesh(const shadelab::Mesh& mesh) {
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) fail("a mesh whose index count is not a multiple of 3", "");
    if (mesh.normals.size() != mesh.positions.size()) fail("a mesh without one normal per vertex", "");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) fail("an index beyond the vertices", std::to_string(i));
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || glm::length(p) > 1.0f + 1e-4f)
            fail("a vertex outside the unit sphere", std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z));
    for (const glm::vec3& n : mesh.normals)
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z) || std::abs(glm::length(n) - 1.0f) > 1e-3f)
            fail("a normal that is not a finite unit vector",
                 std::to_string(n.x) + " " + std::to_string(n.y) + " " + std::to_string(n.z));
}

void check_material(const shadelab::GltfMaterial& m) {
    if (!m.preset) {
        if (m.error.rfind(kSource + ": ", 0) != 0) fail("a material refused without naming the file", m.error);
        return;
    }
    const std::string once = shadelab::format_preset(*m.preset);
    try {
        if (shadelab::format_preset(shadelab::parse_preset(once, "imported.json")) != once)
            fail("an imported preset whose canonical text is not a fixed point", once);
    } catch (const shadelab::PresetError& e) {
        fail("an imported preset that is not valid", std::string(e.what()) + "\n" + once);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const EmptyFolder folder;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        check_mesh(shadelab::parse_gltf_mesh(bytes, kSource, folder.path));
    } catch (const shadelab::GltfError& e) {
        check_error(e);
    }
    try {
        for (const shadelab::GltfMaterial& m : shadelab::parse_gltf_materials(bytes, kSource, folder.path)) check_material(m);
    } catch (const shadelab::GltfError& e) {
        check_error(e);
    }
    return 0;
}
