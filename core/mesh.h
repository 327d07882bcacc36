// Indexed triangle meshes, in world space, counter-clockwise seen from outside.
#pragma once

#include "core/model.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace shadelab {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // one unit normal per position
    std::vector<std::uint32_t> indices;  // three per triangle

    std::size_t triangle_count() const { return indices.size() / 3; }
};

// Gouraud's vertex normals for a mesh that has none: at each vertex, the
// normalised average of the unit normals of the faces that meet there.
void average_face_normals(Mesh& mesh);

// The UV sphere of docs/model.md: radius 1 at the origin, vertex (i, j) at
// theta = pi i / stacks, phi = 2 pi j / slices, p = n = (sin t sin p, cos t, sin t cos p);
// quad (i, j) -> (i,j)(i+1,j)(i+1,j+1) and (i,j)(i+1,j+1)(i,j+1), pole triangles dropped.
Mesh make_uv_sphere(int stacks, int slices);
// An axis-aligned cube inscribed in the unit sphere, one flat normal per face.
Mesh make_cube();
// A torus in the xz plane: ring radius 0.7, tube radius 0.3, exact normals.
Mesh make_torus(int tube_segments, int ring_segments);
// The square [-1,1]^2 in the plane z = 0 facing +z, cut into rows x columns quads.
Mesh make_plane(int rows, int columns);

// The mesh a MeshSpec names.
Mesh build_mesh(const MeshSpec& spec);

}  // namespace shadelab
