// The artifact meshes: the properties that make each show its problem.
#include "core/formats/mesh_source.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>

namespace shadelab {
namespace {

// Every triangle winds counter-clockwise seen from +z (all artifact meshes face the camera).
void expect_front_facing(const Mesh& m) {
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << t / 3;
    }
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

std::uint32_t index_of(const Mesh& m, glm::vec3 p) {
    const auto it = std::find(m.positions.begin(), m.positions.end(), p);
    return static_cast<std::uint32_t>(it - m.positions.begin());
}

TEST(ArtifactShapes, TJunctionVertexIsOnTheBigQuadsEdgeButNotItsVertex) {
    const Mesh m = make_t_junction();
    expect_front_facing(m);
    EXPECT_EQ(m.triangle_count(), 6u);
    const std::uint32_t c = index_of(m, {0, 0, 0});
    ASSERT_LT(c, m.positions.size());
    EXPECT_EQ(m.normals[c], glm::vec3(0, 0, 1));  // the dome's top
    // The big quad: the two triangles with x <= 0 everywhere. C is in neither.
    int big = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const bool left = std::all_of(m.indices.begin() + t, m.indices.begin() + t + 3,
                                      [&](std::uint32_t v) { return m.positions[v].x <= 0; });
        if (!left) continue;
        ++big;
        for (int k = 0; k < 3; ++k) EXPECT_NE(m.indices[t + k], c);
    }
    EXPECT_EQ(big, 2);
    // The big quad's edge ends at (0, +-1), whose dome normals lean away from +z.
    EXPECT_LT(m.normals[index_of(m, {0, 1, 0})].z, 0.9f);
}

TEST(ArtifactShapes, CorrugatedNormalsPointStraightUpAtRidgesAndValleys) {
    const int rows = 3, ridges = 4;
    const Mesh m = make_corrugated(rows, ridges);
    expect_front_facing(m);
    EXPECT_EQ(m.triangle_count(), std::size_t(2 * rows * 2 * ridges));
    float lowest = 1, highest = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        lowest = std::min(lowest, m.positions[v].z);
        highest = std::max(highest, m.positions[v].z);
        if (std::abs(m.positions[v].x) < 1.0f - 1e-6f) {  // interior columns
            EXPECT_NEAR(m.normals[v].x, 0.0f, 1e-6f);
            EXPECT_NEAR(m.normals[v].z, 1.0f, 1e-6f);
        }
    }
    EXPECT_EQ(lowest, 0.0f);
    EXPECT_EQ(highest, 0.25f);  // real ridges, which the normals do not show
    // ... while the faces themselves lean: face normal of the first face, by hand:
    // (0,0,0) -> (0.25, 0, 0.25): normal (-1, 0, 1)/sqrt 2.
    const glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]], c = m.positions[m.indices[2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_NEAR(face.x, -std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(face.z, std::sqrt(0.5f), 1e-6f);
}

TEST(ArtifactShapes, QuadPairHasTheSameCornersSplitAlongOppositeDiagonals) {
    const Mesh m = make_quad_pair();
    expect_front_facing(m);
    ASSERT_EQ(m.positions.size(), 8u);
    ASSERT_EQ(m.triangle_count(), 4u);
    for (int k = 0; k < 4; ++k) {  // the right square is the left one moved by 1.1 in x
        EXPECT_NEAR(m.positions[4 + k].x - m.positions[k].x, 1.1f, 1e-6f);
        EXPECT_EQ(m.positions[4 + k].y, m.positions[k].y);
        EXPECT_EQ(m.normals[4 + k], m.normals[k]);
    }
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));  // the bright top-left corner
    // Left: both triangles use corner 0; right: only one uses corner 4.
    const auto uses = [&](std::size_t t, std::uint32_t v) {
        return m.indices[3 * t] == v || m.indices[3 * t + 1] == v || m.indices[3 * t + 2] == v;
    };
    EXPECT_TRUE(uses(0, 0) && uses(1, 0));
    EXPECT_TRUE(uses(2, 4) != uses(3, 4));
}

TEST(ArtifactShapes, BuildMeshKnowsThem) {
    MeshSpec spec;
    spec.shape = MeshShape::t_junction;
    EXPECT_EQ(build_mesh(spec).triangle_count(), 6u);
    spec.shape = MeshShape::quad_pair;
    EXPECT_EQ(build_mesh(spec).triangle_count(), 4u);
    spec.shape = MeshShape::corrugated;
    spec.stacks = 2;
    spec.slices = 5;
    EXPECT_EQ(build_mesh(spec).triangle_count(), std::size_t(2 * 2 * 10));
}

}  // namespace
}  // namespace shadelab
