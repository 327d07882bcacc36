// Where the editor keeps a preset's file mesh: absolute while editing,
// relative to the preset's folder when the file lies inside it.
#include "core/formats/mesh_source.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

MeshSpec file_mesh(const std::string& path) { return MeshSpec{MeshShape::file, 48, 96, path}; }

TEST(MeshPath, ARelativeFileIsFoundFromThePresetFolder) {
    EXPECT_EQ(mesh_found_from(file_mesh("meshes/chair.glb"), "/data/presets").path, "/data/presets/meshes/chair.glb");
    EXPECT_EQ(mesh_found_from(file_mesh("../chair.glb"), "/data/presets").path, "/data/chair.glb");
    EXPECT_EQ(mesh_found_from(file_mesh("/abs/chair.glb"), "/data/presets").path, "/abs/chair.glb");
}

TEST(MeshPath, OnlyFileMeshesWithAPathChange) {
    MeshSpec sphere{MeshShape::sphere, 6, 10, "ignored.glb"};
    EXPECT_EQ(mesh_found_from(sphere, "/data").path, "ignored.glb");
    EXPECT_EQ(mesh_relative_to(sphere, "/data").path, "ignored.glb");
    EXPECT_EQ(mesh_found_from(file_mesh(""), "/data").path, "");
}

TEST(MeshPath, SavingWritesAPathRelativeToTheFolderWhenTheFileIsInsideIt) {
    EXPECT_EQ(mesh_relative_to(file_mesh("/data/presets/meshes/chair.glb"), "/data/presets").path, "meshes/chair.glb");
    EXPECT_EQ(mesh_relative_to(file_mesh("/data/presets/chair.glb"), "/data/presets/").path, "chair.glb");
    // Outside the folder the absolute path is kept: "../" paths break when either moves.
    EXPECT_EQ(mesh_relative_to(file_mesh("/elsewhere/chair.glb"), "/data/presets").path, "/elsewhere/chair.glb");
    EXPECT_EQ(mesh_relative_to(file_mesh("/data/presets-old/chair.glb"), "/data/presets").path, "/data/presets-old/chair.glb");
}

TEST(MeshPath, FoundThenSavedIntoTheSameFolderGivesBackTheOriginal) {
    for (const char* original : {"chair.glb", "meshes/chair.gltf", "a/b/c.glb"}) {
        const MeshSpec absolute = mesh_found_from(file_mesh(original), "/data/presets");
        EXPECT_EQ(mesh_relative_to(absolute, "/data/presets").path, original);
    }
}

}  // namespace
}  // namespace shadelab
