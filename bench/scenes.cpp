#include "bench/scenes.h"

#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shadelab::bench {

std::vector<Light> point_lights(int n) {
    std::vector<Light> lights;
    for (int k = 0; k < n; ++k) {
        Light light;
        const double angle = 2.0 * M_PI * k / n;
        light.position = {3.0 * std::cos(angle) + 1.0, 3.0 * std::sin(angle) + 1.0, 4.0};
        light.diffuse = light.specular = Color(1.0 / std::sqrt(double(n)));
        light.attenuation = {1.0, 0.02, 0.005};
        lights.push_back(light);
    }
    return lights;
}

Frame sphere_frame(int size, Shading shading, int lights, std::shared_ptr<const Mesh> mesh) {
    Frame frame;
    frame.scene.render.width = frame.scene.render.height = size;
    frame.scene.render.shading = shading;
    frame.scene.lights = point_lights(lights);
    frame.mesh = std::move(mesh);
    return frame;
}

namespace {

const char* shading_name(Shading s) { return s == Shading::phong ? "phong" : s == Shading::gouraud ? "gouraud" : "flat"; }

// The classic table, n = fraction * 128 (the OpenGL Programming Guide's teapots).
std::vector<Material> classic_materials_from_csv() {
    std::vector<Material> materials;
    std::ifstream in(SHADELAB_SOURCE_DIR "/../shared/data/classic-opengl-materials.csv");
    if (!in) in.open("/work/shared/data/classic-opengl-materials.csv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line.substr(line.find_first_of("0123456789")));
        Material m;
        fields >> m.ka.r >> m.ka.g >> m.ka.b >> m.kd.r >> m.kd.g >> m.kd.b >> m.ks.r >> m.ks.g >> m.ks.b >> m.shininess;
        m.shininess *= 128.0;
        if (fields) materials.push_back(m);
    }
    return materials;
}

// The shipped presets when there are 24 of them, each with its own scene.
std::vector<Frame> classic_presets(int size, const std::shared_ptr<const Mesh>& sphere) {
    std::vector<Frame> frames;
    const std::filesystem::path dir = SHADELAB_SOURCE_DIR "/presets/materials";
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(dir))
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.size() >= 24) {
        for (const auto& file : files) {
            if (frames.size() == 24) break;
            const Preset preset = load_preset(file);
            Frame frame;
            frame.material = preset.material.value_or(Material{});
            frame.scene = preset.scene.value_or(Scene{});
            frame.mesh = frame.scene.mesh.shape == MeshShape::sphere && frame.scene.mesh.stacks == 48 &&
                                 frame.scene.mesh.slices == 96
                             ? sphere
                             : std::make_shared<const Mesh>(build_mesh(frame.scene.mesh));
            frames.push_back(frame);
        }
    } else {
        for (const Material& m : classic_materials_from_csv()) {
            Frame frame;
            frame.material = m;
            frame.mesh = sphere;
            frames.push_back(frame);
        }
    }
    for (Frame& f : frames) f.scene.render.width = f.scene.render.height = size;
    return frames;
}

}  // namespace

std::vector<BenchScene> all_scenes() {
    const auto sphere = std::make_shared<const Mesh>(make_uv_sphere(48, 96));
    std::vector<BenchScene> scenes;
    const auto add = [&](std::string group, Frame frame, int lights, std::string suffix = "") {
        const RenderSettings& r = frame.scene.render;
        const std::string name = std::string("sphere_") + shading_name(r.shading) + "_" + std::to_string(r.width) + "_" +
                                 std::to_string(lights) + "lights" + suffix;
        scenes.push_back({name, std::move(group), {std::move(frame)}});
    };
    for (int size : {256, 512, 1024, 2048}) add("pixels", sphere_frame(size, Shading::phong, 4, sphere), 4);
    for (int lights : {1, 8, 16}) add("lights", sphere_frame(512, Shading::phong, lights, sphere), lights);
    for (Shading s : {Shading::gouraud, Shading::flat}) add("shading", sphere_frame(512, s, 4, sphere), 4);
    // 1 million triangles: 2 slices (stacks - 1) = 2 * 1000 * 500.
    const auto million = std::make_shared<const Mesh>(make_uv_sphere(501, 1000));
    for (Shading s : {Shading::phong, Shading::gouraud})
        add("triangles", sphere_frame(512, s, 4, million), 4, "_1Mtriangles");
    scenes.push_back({"presets_24_256", "presets", classic_presets(256, sphere)});
    return scenes;
}

}  // namespace shadelab::bench
