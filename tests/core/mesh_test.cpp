#include "core/model/mesh.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace shadelab {
namespace {

TEST(Mesh, UvSphereFollowsTheDocumentedConvention) {
    const int stacks = 4, slices = 6;
    const Mesh s = make_uv_sphere(stacks, slices);
    ASSERT_EQ(s.positions.size(), std::size_t((stacks + 1) * (slices + 1)));
    EXPECT_EQ(s.triangle_count(), std::size_t(2 * slices * (stacks - 1)));
    // Vertex (i, j) = (sin t sin p, cos t, sin t cos p), t = pi i / stacks, p = 2 pi j / slices.
    const int i = 1, j = 2;
    const double t = M_PI * i / stacks, p = 2 * M_PI * j / slices;
    const glm::vec3 v = s.positions[i * (slices + 1) + j];
    EXPECT_NEAR(v.x, std::sin(t) * std::sin(p), 1e-6);
    EXPECT_NEAR(v.y, std::cos(t), 1e-6);
    EXPECT_NEAR(v.z, std::sin(t) * std::cos(p), 1e-6);
    EXPECT_EQ(s.positions[0], glm::vec3(0, 1, 0));  // the north pole is +y
    // Quad (1, 0) is split along (1,0)-(2,1): its triangles are (1,0)(2,0)(2,1) and (1,0)(2,1)(1,1).
    const auto id = [&](int a, int b) { return std::uint32_t(a * (slices + 1) + b); };
    bool first = false, second = false;
    for (std::size_t k = 0; k < s.indices.size(); k += 3) {
        if (s.indices[k] == id(1, 0) && s.indices[k + 1] == id(2, 0) && s.indices[k + 2] == id(2, 1)) first = true;
        if (s.indices[k] == id(1, 0) && s.indices[k + 1] == id(2, 1) && s.indices[k + 2] == id(1, 1)) second = true;
    }
    EXPECT_TRUE(first && second);
}

// Every triangle of a closed convex shape winds counter-clockwise seen from outside.
void expect_outward(const Mesh& m) {
    for (std::size_t k = 0; k < m.indices.size(); k += 3) {
        const glm::vec3 a = m.positions[m.indices[k]], b = m.positions[m.indices[k + 1]], c = m.positions[m.indices[k + 2]];
        const glm::vec3 face = glm::cross(b - a, c - a);
        const glm::vec3 n = m.normals[m.indices[k]] + m.normals[m.indices[k + 1]] + m.normals[m.indices[k + 2]];
        ASSERT_GT(glm::dot(face, n), 0.0f) << "triangle " << k / 3;
    }
}

TEST(Mesh, ShapesWindOutward) {
    expect_outward(make_uv_sphere(8, 16));
    expect_outward(make_cube());
    expect_outward(make_torus(8, 16));
    expect_outward(make_plane(3, 4));
}

TEST(Mesh, AveragedNormalsOfACubeCornerPointDiagonally) {
    Mesh cube;  // three faces of a corner sharing vertex 0 at the origin
    cube.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    cube.indices = {0, 2, 1, 0, 3, 2, 0, 1, 3};
    average_face_normals(cube);
    const float k = -1.0f / std::sqrt(3.0f);
    EXPECT_NEAR(cube.normals[0].x, k, 1e-6f);
    EXPECT_NEAR(cube.normals[0].y, k, 1e-6f);
    EXPECT_NEAR(cube.normals[0].z, k, 1e-6f);
}

}  // namespace
}  // namespace shadelab
