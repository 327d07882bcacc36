// glTF 2.0 meshes as preview meshes (docs/gltf.md): the default scene's node
// hierarchy walked, every accessor and index checked before it is read, the
// triangles moved into the unit sphere.
#include "core/formats/gltf_io.h"

#include "core/formats/gltf_tinygltf.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace shadelab {

namespace fs = std::filesystem;
using namespace gltf_detail;

// ---------------------------------------------------------------- checked access

namespace {

template <class T>
const T& checked_index(const std::vector<T>& items, long long index, const char* what, const std::string& field,
                       const std::string& source) {
    if (index < 0 || static_cast<unsigned long long>(index) >= items.size())
        throw GltfError(source, field + ": refers to " + item(what, static_cast<std::size_t>(std::max(index, 0LL))) +
                                    (index < 0 ? " (negative index " + std::to_string(index) + ")" : "") + ", but there are " +
                                    std::to_string(items.size()));
    return items[static_cast<std::size_t>(index)];
}

std::string component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE (5120)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE (5121)";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT (5122)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT (5123)";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT (5124)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT (5125)";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT (5126)";
        default: return std::to_string(type);
    }
}

// An accessor's elements, every byte of which lies inside its buffer.
struct ElementRange {
    const unsigned char* first = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
};

ElementRange checked_accessor(const tinygltf::Model& model, int index, const std::string& field, int type,
                              std::initializer_list<int> component_types, const std::string& source) {
    const tinygltf::Accessor& accessor = checked_index(model.accessors, index, "accessors", field, source);
    const std::string where = item("accessors", static_cast<std::size_t>(index));
    if (accessor.sparse.isSparse) throw GltfError(source, where + ": sparse accessors are not supported");
    if (accessor.type != type)
        throw GltfError(source, where + " (" + field + "): expected type " + (type == TINYGLTF_TYPE_VEC3 ? "VEC3" : "SCALAR") +
                                    ", got type code " + std::to_string(accessor.type));
    if (std::find(component_types.begin(), component_types.end(), accessor.componentType) == component_types.end()) {
        std::string expected;
        for (int t : component_types) expected += (expected.empty() ? "" : " or ") + component_name(t);
        throw GltfError(source, where + " (" + field + "): componentType " + component_name(accessor.componentType) +
                                    ", expected " + expected);
    }
    if (accessor.count == 0) throw GltfError(source, where + ": count is 0");
    if (accessor.count > kMaxGltfElements)
        throw GltfError(source, where + ": count " + std::to_string(accessor.count) + " is more than the " +
                                    std::to_string(kMaxGltfElements) + " this reads");
    if (accessor.bufferView < 0) throw GltfError(source, where + ": has no bufferView (all zeros), nothing to draw");
    const tinygltf::BufferView& view =
        checked_index(model.bufferViews, accessor.bufferView, "bufferViews", where + ".bufferView", source);
    const std::string view_name = item("bufferViews", static_cast<std::size_t>(accessor.bufferView));
    const tinygltf::Buffer& buffer = checked_index(model.buffers, view.buffer, "buffers", view_name + ".buffer", source);
    const std::uint64_t buffer_size = buffer.data.size();
    const std::uint64_t view_offset = view.byteOffset, view_length = view.byteLength;
    if (view_offset > buffer_size || view_length > buffer_size - view_offset)
        throw GltfError(source, view_name + ": bytes [" + std::to_string(view_offset) + ", " +
                                    std::to_string(view_offset + view_length) + ") lie outside " +
                                    item("buffers", static_cast<std::size_t>(view.buffer)) + ", which has " +
                                    std::to_string(buffer_size) + " bytes");
    const std::uint64_t component_size = static_cast<std::uint64_t>(tinygltf::GetComponentSizeInBytes(accessor.componentType));
    const std::uint64_t element_size = component_size * (type == TINYGLTF_TYPE_VEC3 ? 3 : 1);
    const std::uint64_t stride = view.byteStride == 0 ? element_size : view.byteStride;
    if (stride < element_size)
        throw GltfError(source, view_name + ": byteStride " + std::to_string(stride) + " is smaller than the " +
                                    std::to_string(element_size) + "-byte elements of " + where);
    const std::uint64_t offset = accessor.byteOffset;
    // count <= 2^26 and stride < 2^32 (tinygltf reads it as an int), so this cannot overflow.
    const std::uint64_t end = offset + (static_cast<std::uint64_t>(accessor.count) - 1) * stride + element_size;
    if (offset > view_length || end > view_length)
        throw GltfError(source, where + ": reads bytes [" + std::to_string(offset) + ", " + std::to_string(end) + ") of " +
                                    view_name + ", which has " + std::to_string(view_length) + " bytes");
    ElementRange range;
    range.first = buffer.data.data() + view_offset + offset;
    range.stride = static_cast<std::size_t>(stride);
    range.count = accessor.count;
    range.component_type = accessor.componentType;
    return range;
}

std::vector<glm::vec3> read_vec3s(const tinygltf::Model& model, int index, const std::string& field, const std::string& source) {
    const ElementRange r = checked_accessor(model, index, field, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, source);
    std::vector<glm::vec3> out(r.count);
    for (std::size_t i = 0; i < r.count; ++i) {
        std::memcpy(&out[i], r.first + i * r.stride, sizeof(glm::vec3));
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
            throw GltfError(source, item("accessors", static_cast<std::size_t>(index)) + " (" + field + "): element " +
                                        std::to_string(i) + " is not a finite number");
    }
    return out;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const std::string& field,
                                        const std::string& source) {
    const ElementRange r = checked_accessor(model, index, field, TINYGLTF_TYPE_SCALAR,
                                            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                            source);
    std::vector<std::uint32_t> out(r.count);
    for (std::size_t i = 0; i < r.count; ++i) {
        const unsigned char* p = r.first + i * r.stride;
        if (r.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            out[i] = p[0];
        } else if (r.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            out[i] = v;
        } else {
            std::memcpy(&out[i], p, 4);
        }
    }
    return out;
}

glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& field, const std::string& source) {
    const auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    const auto check = [&](const std::vector<double>& v, std::size_t size, const char* name) {
        if (!v.empty() && (v.size() != size || !finite(v)))
            throw GltfError(source, field + "." + name + ": expected " + std::to_string(size) + " finite numbers");
    };
    check(node.matrix, 16, "matrix");
    check(node.translation, 3, "translation");
    check(node.rotation, 4, "rotation");
    check(node.scale, 3, "scale");
    if (!node.matrix.empty()) return glm::make_mat4(node.matrix.data());  // both column-major
    glm::dmat4 m(1.0);
    if (!node.translation.empty()) m = glm::translate(m, glm::make_vec3(node.translation.data()));
    if (!node.rotation.empty()) {
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF: x, y, z, w
        const double len = glm::length(q);
        if (!(len > 0)) throw GltfError(source, field + ".rotation: a zero quaternion");
        m *= glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) m = glm::scale(m, glm::make_vec3(node.scale.data()));
    return m;
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        default: return "an unknown mode";
    }
}

// One primitive's triangles, transformed by `transform`, appended to `out`.
void append_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const glm::dmat4& transform,
                      const std::string& field, const std::string& source, Mesh& out, std::vector<std::string>& warnings) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        warnings.push_back(source + ": " + field + ": mode " + std::to_string(mode) + " (" + mode_name(mode) +
                           ") skipped: only triangles are drawn");
        return;
    }
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        warnings.push_back(source + ": " + field + ": no POSITION attribute, skipped");
        return;
    }
    Mesh part;
    part.positions = read_vec3s(model, position->second, field + ".attributes.POSITION", source);
    const std::size_t vertex_count = part.positions.size();
    if (const auto normal = primitive.attributes.find("NORMAL"); normal != primitive.attributes.end()) {
        part.normals = read_vec3s(model, normal->second, field + ".attributes.NORMAL", source);
        if (part.normals.size() != vertex_count)
            throw GltfError(source, field + ".attributes: NORMAL has " + std::to_string(part.normals.size()) +
                                        " elements, POSITION " + std::to_string(vertex_count));
    }
    std::vector<std::uint32_t> order;
    if (primitive.indices >= 0) {
        order = read_indices(model, primitive.indices, field + ".indices", source);
        for (std::size_t i = 0; i < order.size(); ++i)
            if (order[i] >= vertex_count)
                throw GltfError(source, field + ".indices: index " + std::to_string(i) + " is " + std::to_string(order[i]) +
                                            ", but there are " + std::to_string(vertex_count) + " vertices");
    } else {
        order.resize(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    // glTF 2.0 specification, "Primitive topologies": triangle i of a strip is
    // (i, i+1, i+2) with every other one reversed; of a fan, (i+1, i+2, 0).
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            warnings.push_back(source + ": " + field + ": " + std::to_string(order.size()) +
                               " indices is not a multiple of 3; the last " + std::to_string(order.size() % 3) + " ignored");
        part.indices.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(order.size() / 3 * 3));
    } else {
        for (std::size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                if (i % 2 == 0) part.indices.insert(part.indices.end(), {order[i], order[i + 1], order[i + 2]});
                else part.indices.insert(part.indices.end(), {order[i + 1], order[i], order[i + 2]});
            } else {
                part.indices.insert(part.indices.end(), {order[i + 1], order[i + 2], order[0]});
            }
        }
    }
    if (out.indices.size() + part.indices.size() > kMaxGltfElements || out.positions.size() + vertex_count > kMaxGltfElements)
        throw GltfError(source, field + ": the meshes hold more than " + std::to_string(kMaxGltfElements) +
                                    " vertices or indices in all");

    for (std::size_t i = 0; i < part.positions.size(); ++i) {
        const glm::dvec3 world(transform * glm::dvec4(part.positions[i], 1.0));
        constexpr double kFloatMax = std::numeric_limits<float>::max();
        if (!(std::abs(world.x) <= kFloatMax && std::abs(world.y) <= kFloatMax && std::abs(world.z) <= kFloatMax))
            throw GltfError(source, field + ": the node transforms move vertex " + std::to_string(i) +
                                        " beyond the range of a float (check the scale, matrix and translation of its nodes)");
        part.positions[i] = glm::vec3(world);
    }
    const glm::dmat3 linear(transform);
    const double det = glm::determinant(linear);
    if (det < 0)  // a mirroring transform turns counter-clockwise triangles clockwise: turn them back
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) std::swap(part.indices[t + 1], part.indices[t + 2]);
    bool normals_ok = !part.normals.empty() && det != 0;
    if (normals_ok) {
        const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
        for (glm::vec3& n : part.normals) {
            const glm::dvec3 m = normal_matrix * glm::dvec3(n);
            const double len = glm::length(m);
            if (!(len > 0) || !std::isfinite(len)) {
                normals_ok = false;
                break;
            }
            n = glm::vec3(m / len);
        }
        if (!normals_ok) warnings.push_back(source + ": " + field + ": zero-length normals, recomputed from the faces");
    }
    if (!normals_ok) average_face_normals(part);

    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    for (std::uint32_t i : part.indices) out.indices.push_back(base + i);
}

}  // namespace

namespace gltf_detail {

bool visit_nodes(const tinygltf::Model& model, const std::string& source, const NodeVisitor& visit) {
    // Which nodes to start from: the default scene, else the first, else every root node.
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene_index = model.defaultScene >= 0 ? model.defaultScene : 0;
        roots = checked_index(model.scenes, scene_index, "scenes", "scene", source).nodes;
    } else {
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && static_cast<std::size_t>(child) < model.nodes.size()) is_child[child] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    // Depth first, without recursion; a node met twice (a cycle, or a child of
    // two parents, both invalid glTF) is an error, not an endless loop.
    std::vector<bool> visited(model.nodes.size(), false);
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = checked_index(model.nodes, index, "nodes", "the node hierarchy", source);
        const std::string field = item("nodes", static_cast<std::size_t>(index));
        if (visited[static_cast<std::size_t>(index)])
            throw GltfError(source, field + ": reached twice in the node hierarchy (a cycle or a node with two parents)");
        visited[static_cast<std::size_t>(index)] = true;
        const glm::dmat4 transform = parent * local_transform(node, field, source);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(transform[c][r]))
                    throw GltfError(source, field + ": its transform, with its parents', is not finite (a scale or matrix too large)");
        visit(index, node, field, transform);
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
            stack.emplace_back(*child, transform);
    }
    return !roots.empty();
}

}  // namespace gltf_detail

Mesh parse_gltf_mesh(std::string_view bytes, const std::string& source, const fs::path& base_dir,
                     std::vector<std::string>* warnings_out) {
    const tinygltf::Model model = load_model(bytes, source, base_dir);
    std::vector<std::string> warnings;
    Mesh mesh;

    const bool any_node = visit_nodes(model, source, [&](int, const tinygltf::Node& node, const std::string& field,
                                                         const glm::dmat4& transform) {
        if (node.mesh >= 0) {
            const tinygltf::Mesh& m = checked_index(model.meshes, node.mesh, "meshes", field + ".mesh", source);
            for (std::size_t p = 0; p < m.primitives.size(); ++p)
                append_primitive(model, m.primitives[p], transform,
                                 item("meshes", static_cast<std::size_t>(node.mesh)) + "." + item("primitives", p), source,
                                 mesh, warnings);
        }
    });
    if (!any_node && model.nodes.empty())  // meshes but no nodes: show every mesh untransformed
        for (std::size_t m = 0; m < model.meshes.size(); ++m)
            for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
                append_primitive(model, model.meshes[m].primitives[p], glm::dmat4(1.0),
                                 item("meshes", m) + "." + item("primitives", p), source, mesh, warnings);

    if (mesh.indices.empty()) throw GltfError(source, "no triangles to draw (no mesh node with a triangle primitive)");
    // Into the unit sphere at the origin: centre of the bounding box, farthest vertex at distance 1.
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
    if (!(radius > 0) || !std::isfinite(radius)) throw GltfError(source, "every vertex is at the same point");
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - centre) / radius);
    if (warnings_out) warnings_out->insert(warnings_out->end(), warnings.begin(), warnings.end());
    return mesh;
}

Mesh load_gltf_mesh(const fs::path& path, std::vector<std::string>* warnings) {
    const std::string source = path.string();
    return parse_gltf_mesh(read_whole_file(path, source), source, folder_of(path), warnings);
}

}  // namespace shadelab
