// render(material, scene, mesh) -> linear radiance; then the overflow treatment.
#pragma once

#include "core/illumination.h"
#include "core/image.h"
#include "core/mesh.h"
#include "core/model.h"
#include "core/raster.h"

#include <cstdint>
#include <vector>

namespace shadelab {

class ThreadPool;

// Draws meshes with the seed's shading models over a z-buffer. A Renderer
// keeps its buffers between frames so that rendering the same size again
// allocates nothing; it holds no other state.
class Renderer {
public:
    explicit Renderer(ThreadPool* pool = nullptr) : pool_(pool) {}

    // The image of `mesh` made of `material`, lit and seen as `scene` says, at
    // scene.render.width x height: linear radiance, unclamped, the background
    // where no surface is. Overflow is a separate step (apply_overflow).
    const Image& render(const Material& material, const Scene& scene, const Mesh& mesh);

    // The depth buffer of the last render: 1/w of the nearest surface, 0 where none.
    const std::vector<float>& depth() const { return depth_; }

private:
    ThreadPool* pool_;
    Image radiance_;
    std::vector<float> depth_;
    std::vector<glm::vec4> clip_;            // per vertex
    std::vector<glm::vec3> vertex_radiance_; // per vertex, Gouraud
    std::vector<glm::vec3> face_radiance_;   // per triangle, flat
    std::vector<std::vector<ScreenTriangle>> chunk_triangles_;
    std::vector<std::vector<std::uint32_t>> bins_;  // screen triangles per band of rows
    std::vector<ScreenTriangle> triangles_;
};

// The seed's two answers to intensities above 1: clamp each channel to [0,1],
// or divide the whole image by its largest channel value.
Image apply_overflow(const Image& radiance, Overflow overflow);

}  // namespace shadelab
