// The benchmark scenes of issue 7, shared by our renderer and the llvmpipe reference.
#pragma once

#include "core/model/mesh.h"
#include "core/model/model.h"

#include <memory>
#include <string>
#include <vector>

namespace shadelab::bench {

// One frame to draw: a material, a scene and the mesh the scene names.
struct Frame {
    Material material;
    Scene scene;
    std::shared_ptr<const Mesh> mesh;
};

// A benchmark scene: one frame, or a batch of frames drawn one after another.
struct BenchScene {
    std::string name;   // e.g. "sphere_phong_512_4lights"
    std::string group;  // which table of docs/BENCHMARKS.md it belongs to
    std::vector<Frame> frames;
};

// `n` point lights spread over the front of the sphere, with attenuation.
std::vector<Light> point_lights(int n);

// The default preset's scene with `lights` point lights, at size x size.
Frame sphere_frame(int size, Shading shading, int lights, std::shared_ptr<const Mesh> mesh);

// Every scene of the issue: sizes, shading models, light counts, the 1M-triangle mesh,
// and the 24 classic presets at 256^2 (presets/materials, the classic table of
// docs/presets.md; a CSV of the same table when they are missing).
std::vector<BenchScene> all_scenes();

}  // namespace shadelab::bench
