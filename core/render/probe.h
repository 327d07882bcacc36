// The pixel inspector's arithmetic: which surface a pixel shows and every term
// of the illumination equation there, the way the renderer computed it.
//
// probe_pixel() uses the renderer's own conventions (make_projection,
// setup_triangle, rasterize, the top-left rule, the z-buffer's strict
// nearer-wins order) to find the visible triangle, and illumination.h's
// light_terms for the terms, so the breakdown is the rendered value taken
// apart, not a second model.
#pragma once

#include "core/shading/illumination.h"
#include "core/model/mesh.h"
#include "core/model/model.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadelab {

struct LightContribution {
    std::size_t light = 0;  // index into scene.lights
    // The terms at the probed point (for flat shading: the polygon's centroid
    // with its face normal), with L, R or H, N.L, R.V or N.H, d and f_att.
    LightTerms terms;
    // What this light adds to the displayed radiance. Phong and flat shading:
    // terms.diffuse and terms.specular. Gouraud: the vertex values
    // interpolated across the triangle, as the renderer does.
    glm::vec3 ambient{0.0f};   // the light's own f_att spot La,i ka, as diffuse below
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

struct PixelProbe {
    bool hit = false;          // false: the pixel shows the background
    int x = 0, y = 0;          // the pixel, row 0 at the top
    std::uint32_t triangle = 0;
    Shading shading = Shading::phong;
    glm::vec3 position{0.0f};       // P: the interpolated (flat: centroid) surface point
    glm::vec3 normal{0.0f};         // N, unit
    glm::vec3 view{0.0f};           // V, unit, from P to the viewer
    glm::vec3 barycentric{0.0f};    // within the source triangle
    glm::vec3 ambient{0.0f};        // La ka
    glm::vec3 emission{0.0f};       // ke
    std::vector<LightContribution> lights;  // enabled lights only, in scene order
    glm::vec3 radiance{0.0f};       // ke + ambient + sum of the lights' terms: the pixel before overflow
};

// Probes pixel (x, y) of the image render(material, scene, mesh) produces at
// scene.render.width x height. Pixels outside the image give hit = false.
PixelProbe probe_pixel(const Material& material, const Scene& scene, const Mesh& mesh, int x, int y);

}  // namespace shadelab
