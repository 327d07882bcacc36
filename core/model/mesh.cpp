#include "core/model/mesh.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <stdexcept>

namespace shadelab {

void average_face_normals(Mesh& mesh) {
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a],
                                          mesh.positions[c] - mesh.positions[a]);
        const float len = glm::length(face);
        if (!(len > 0.0f)) continue;  // a zero-area face has no normal to contribute
        for (std::uint32_t v : {a, b, c}) mesh.normals[v] += face / len;
    }
    for (glm::vec3& n : mesh.normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
    }
}

Mesh make_uv_sphere(int stacks, int slices) {
    Mesh mesh;
    const auto vertex = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
    for (int i = 0; i <= stacks; ++i) {
        const double theta = glm::pi<double>() * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2.0 * glm::pi<double>() * j / slices;
            const glm::vec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
        }
    }
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            if (i != stacks - 1)  // at the south pole (i+1, j) and (i+1, j+1) coincide
                mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
            if (i != 0)  // at the north pole (i, j) and (i, j+1) coincide
                mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
        }
    }
    return mesh;
}

Mesh make_cube() {
    Mesh mesh;
    const float h = 1.0f / std::sqrt(3.0f);  // corners on the unit sphere
    // For each face: its normal and two in-plane axes (u x v = n, so the quad winds counter-clockwise).
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& [n, u, v] : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            mesh.positions.push_back(h * (n + float(su) * u + float(sv) * v));
            mesh.normals.push_back(n);
        }
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

Mesh make_torus(int tube_segments, int ring_segments) {
    constexpr float ring_radius = 0.7f, tube_radius = 0.3f;
    Mesh mesh;
    const auto vertex = [ring_segments](int i, int j) { return static_cast<std::uint32_t>(i * (ring_segments + 1) + j); };
    for (int i = 0; i <= tube_segments; ++i) {
        const float a = 2.0f * glm::pi<float>() * i / tube_segments;  // around the tube
        for (int j = 0; j <= ring_segments; ++j) {
            const float b = 2.0f * glm::pi<float>() * j / ring_segments;  // around the ring
            const glm::vec3 radial(std::sin(b), 0.0f, std::cos(b));
            const glm::vec3 n = std::cos(a) * radial + std::sin(a) * glm::vec3(0, 1, 0);
            mesh.positions.push_back(ring_radius * radial + tube_radius * n);
            mesh.normals.push_back(n);
        }
    }
    for (int i = 0; i < tube_segments; ++i)
        for (int j = 0; j < ring_segments; ++j)
            mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1),
                                                     vertex(i, j), vertex(i + 1, j + 1), vertex(i + 1, j)});
    return mesh;
}

Mesh make_plane(int rows, int columns) {
    Mesh mesh;
    const auto vertex = [columns](int i, int j) { return static_cast<std::uint32_t>(i * (columns + 1) + j); };
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j) {
            mesh.positions.emplace_back(-1.0f + 2.0f * j / columns, -1.0f + 2.0f * i / rows, 0.0f);
            mesh.normals.emplace_back(0, 0, 1);
        }
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j)
            mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1),
                                                     vertex(i, j), vertex(i + 1, j + 1), vertex(i + 1, j)});
    return mesh;
}

Mesh make_t_junction() {
    Mesh mesh;
    // 0..3 the big quad's corners, 4..5 the small quads' right corners, 6 = C.
    const glm::vec3 p[] = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {1, 1, 0}, {0, 0, 0}, {1, 0, 0}};
    for (const glm::vec3& v : p) {
        mesh.positions.push_back(v);
        mesh.normals.push_back(glm::normalize(glm::vec3(v.x, v.y, 1.5f)));  // a dome's normals
    }
    mesh.indices = {0, 1, 2, 0, 2, 3,   // the big quad: C is not among its vertices
                    1, 4, 7, 1, 7, 6,   // lower small quad
                    6, 7, 5, 6, 5, 2};  // upper small quad
    return mesh;
}

Mesh make_corrugated(int rows, int ridges) {
    constexpr float height = 0.25f;
    Mesh mesh;
    const int columns = 2 * ridges;  // a valley-to-ridge and a ridge-to-valley face per ridge
    const auto vertex = [columns](int i, int j) { return static_cast<std::uint32_t>(i * (columns + 1) + j); };
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j)
            mesh.positions.emplace_back(-1.0f + 2.0f * j / columns, -1.0f + 2.0f * i / rows, j % 2 ? height : 0.0f);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j)
            mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1),
                                                     vertex(i, j), vertex(i + 1, j + 1), vertex(i + 1, j)});
    // Gouraud's vertex normal: the average of the normals of the polygons (here the planar
    // valley-to-ridge quads) that meet at the vertex. The two quads at a ridge or valley lean
    // equally left and right, so the average points straight up: the point of the shape.
    const auto quad_normal = [&](int j) {  // column j's quad; its normal does not depend on the row
        const glm::vec3 a = mesh.positions[vertex(0, j)], b = mesh.positions[vertex(0, j + 1)],
                        c = mesh.positions[vertex(1, j)];
        return glm::normalize(glm::cross(b - a, c - a));
    };
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j) {
            glm::vec3 sum(0.0f);
            if (j > 0) sum += quad_normal(j - 1);
            if (j < columns) sum += quad_normal(j);
            mesh.normals.push_back(glm::normalize(sum));
        }
    return mesh;
}

Mesh make_quad_pair() {
    Mesh mesh;
    for (const float centre : {-0.55f, 0.55f}) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        // Corners counter-clockwise from the top-left A: A, bottom-left D, bottom-right C, top-right B.
        for (const auto& [u, v] : {std::pair{0.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}}) {
            mesh.positions.emplace_back(centre - 0.5f + u, 0.5f - v, 0.0f);
            mesh.normals.push_back(glm::normalize(glm::vec3(2.0f * u, -2.0f * v, 1.0f)));  // A faces +z
        }
        if (centre < 0)  // along the diagonal A-C: both triangles share the bright corner
            mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        else  // along the diagonal D-B: one triangle has it, the other is all dark corners
            mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 3, base + 1, base + 2, base + 3});
    }
    return mesh;
}

}  // namespace shadelab
