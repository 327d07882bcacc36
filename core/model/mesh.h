// Indexed triangle meshes, in world space, counter-clockwise seen from outside.
#pragma once

#include "core/model/model.h"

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

// The artifact meshes (docs/presets.md), each made to show one of the seed's
// problems of interpolated shading. All lie in the z = 0 plane facing +z.
//
// A T-junction: the square [-1,0]x[-1,1] as one big quad beside two small
// quads [0,1]x[-1,0] and [0,1]x[0,1]. Their shared vertex C = (0,0) lies on the
// big quad's edge but is not one of its vertices. Normals are those of a dome,
// normalize(x, y, 1.5), so C's normal differs from the big quad's edge.
Mesh make_t_junction();
// A corrugated sheet over [-1,1]^2: `ridges` ridges of height 0.25 along y
// (a triangle wave in x), `rows` rows in y. Each vertex normal is the average
// of the normals of the planar quads that meet there, so it points straight up
// at every ridge and valley; only the left and right edges lean.
Mesh make_corrugated(int rows, int ridges);
// Two unit squares side by side (centres x = -0.55 and 0.55) with the same
// corner normals: (0,0,1) at the top-left corner, tilted about 60 degrees away
// at the other three. The left square is split along the diagonal through the
// top-left corner, the right one along the other diagonal.
Mesh make_quad_pair();

}  // namespace shadelab
