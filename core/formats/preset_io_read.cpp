// Reading a preset's JSON document into a Preset: every field checked against
// the field table (core/model/fields.h), every problem naming its field.
#include "core/formats/preset_io_json.h"

#include "core/model/enum_names.h"
#include "core/model/fields.h"

#include <algorithm>
#include <cmath>

namespace shadelab::preset_json {

namespace {

// Walks a JSON document, knowing where it is, so every error names its field.
class Reader {
public:
    // With `problems`, a field that cannot be read is noted there and the reading
    // goes on with the next field (`shadelab preset validate` lists them all);
    // without, the first problem is thrown.
    Reader(const std::string& source, std::vector<std::string>* warnings, Preset& preset,
           std::vector<PresetError>* problems = nullptr)
        : source_(source), warnings_(warnings), preset_(preset), problems_(problems) {}

    // Runs `read`; a problem in it is noted, when problems are collected, or thrown.
    template <class F>
    void recover(F&& read) {
        if (!problems_) return read();
        try {
            read();
        } catch (const PresetError& e) {
            problems_->push_back(e);
        }
    }

    // Calls read(value) if `object` has `key`.
    template <class F>
    void optional_field(const Json& object, const char* key, F&& read) {
        if (auto it = object.find(key); it != object.end()) recover([&] { read(*it); });
    }

    [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
        throw PresetError(source_, path, reason);
    }

    // Checks that `object` is an object whose keys are all in `known`; keeps the others.
    void expect_object(const Json& object, const std::string& path, const std::string& pointer,
                       std::initializer_list<std::string_view> known) {
        if (!object.is_object()) fail(path, "expected an object, got " + shown(object));
        for (const auto& [key, value] : object.items()) {
            if (std::find(known.begin(), known.end(), key) != known.end()) continue;
            const std::string field = path.empty() ? key : path + "." + key;
            preset_.unknown_fields.emplace_back(pointer + "/" + pointer_token(key), value.dump());
            if (warnings_) warnings_->push_back(source_ + ": " + field + ": unknown field, kept as it is");
        }
    }

    // One number of `field` (or one channel of it), at `path`.
    double number(const Json& value, const std::string& path, const Field& field) const {
        std::string range = field_range_text(field);
        if (field.type == FieldType::number && !field.unit.empty()) range += " " + std::string(field.unit);
        if (!value.is_number() || !field_accepts(field, value.get<double>()))
            fail(path, "expected a number " + range + ", got " + shown(value));
        return value.get<double>();
    }

    // An integer of `field`, at least `lo` (the shape's minimum for subdivisions).
    int integer(const Json& value, const std::string& path, const Field& field, int lo) const {
        const int hi = static_cast<int>(field.max);
        const std::string range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (!value.is_number_integer() && !(value.is_number_float() && std::floor(value.get<double>()) == value.get<double>()))
            fail(path, "expected an integer " + range + ", got " + shown(value));
        const double x = value.get<double>();
        if (!(x >= lo && x <= hi)) fail(path, "expected an integer " + range + ", got " + shown(value));
        return static_cast<int>(x);
    }

    // Three numbers of an rgb or vec3 field, each within its range.
    glm::dvec3 vec3(const Json& value, const std::string& path, const Field& field) const {
        const std::string range = field_range_text(field);
        if (!value.is_array() || value.size() != 3)
            fail(path, "expected an array of 3 numbers " + range + ", got " + shown(value));
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) v[i] = number(value[i], path + "[" + std::to_string(i) + "]", field);
        if (field.nonzero && v == glm::dvec3(0.0)) fail(path, "must not be [0, 0, 0]");
        return v;
    }

    bool boolean(const Json& value, const std::string& path) const {
        if (!value.is_boolean()) fail(path, "expected true or false, got " + shown(value));
        return value.get<bool>();
    }

    std::string string(const Json& value, const std::string& path) const {
        if (!value.is_string()) fail(path, "expected a string, got " + shown(value));
        return value.get<std::string>();
    }

    template <class E>
    E enumeration(const Json& value, const std::string& path, const Field& field) const {
        std::string choices;
        for (std::string_view name : field.choices) choices += (choices.empty() ? "\"" : ", \"") + std::string(name) + "\"";
        if (value.is_string())
            if (auto e = parse_enum<E>(value.get<std::string>())) return *e;
        fail(path, "expected one of " + choices + ", got " + shown(value));
    }

private:
    const std::string& source_;
    std::vector<std::string>* warnings_;
    Preset& preset_;
    std::vector<PresetError>* problems_;
};

const Field& field(std::string_view path) { return preset_field(path); }

Material read_material(Reader& r, const Json& j) {
    r.expect_object(j, "material", "/material", {"ka", "kd", "ks", "shininess", "emission"});
    Material m;
    r.optional_field(j, "ka", [&](const Json& v) { m.ka = r.vec3(v, "material.ka", field("material.ka")); });
    r.optional_field(j, "kd", [&](const Json& v) { m.kd = r.vec3(v, "material.kd", field("material.kd")); });
    r.optional_field(j, "ks", [&](const Json& v) { m.ks = r.vec3(v, "material.ks", field("material.ks")); });
    r.optional_field(j, "shininess", [&](const Json& v) {
        m.shininess = r.number(v, "material.shininess", field("material.shininess"));
    });
    r.optional_field(j, "emission", [&](const Json& v) {
        m.emission = r.vec3(v, "material.emission", field("material.emission"));
    });
    return m;
}

Light read_light(Reader& r, const Json& j, const std::string& path, const std::string& pointer) {
    r.expect_object(j, path, pointer,
                    {"type", "position", "direction", "ambient", "diffuse", "specular", "attenuation", "spot_direction",
                     "spot_cutoff", "spot_exponent", "intensity", "enabled"});
    Light light;
    auto type = j.find("type");
    if (type == j.end()) r.fail(path + ".type", "required field missing (\"point\", \"directional\" or \"spot\")");
    light.type = r.enumeration<LightType>(*type, path + ".type", field("scene.lights[].type"));
    // Reads member `key` of the light as the table's field scene.lights[].key.
    auto vec3_member = [&](const char* key, Vec3& out) {
        r.optional_field(j, key, [&](const Json& v) {
            out = r.vec3(v, path + "." + key, field("scene.lights[]." + std::string(key)));
        });
    };
    vec3_member("position", light.position);
    vec3_member("direction", light.direction);
    vec3_member("diffuse", light.diffuse);
    vec3_member("specular", light.specular);
    vec3_member("ambient", light.ambient);
    vec3_member("spot_direction", light.spot_direction);
    // A pair, not a structured binding: clang 14 (the fuzz build) lets no lambda capture one.
    for (const auto& member : {std::pair<const char*, double*>{"spot_cutoff", &light.spot_cutoff},
                               {"spot_exponent", &light.spot_exponent}})
        r.optional_field(j, member.first, [&](const Json& v) {
            *member.second = r.number(v, path + "." + member.first, field("scene.lights[]." + std::string(member.first)));
        });
    r.optional_field(j, "intensity", [&](const Json& v) {
        light.intensity = r.number(v, path + ".intensity", field("scene.lights[].intensity"));
    });
    r.optional_field(j, "enabled", [&](const Json& v) { light.enabled = r.boolean(v, path + ".enabled"); });
    r.optional_field(j, "attenuation", [&](const Json& a) {
        const std::string apath = path + ".attenuation";
        r.expect_object(a, apath, pointer + "/attenuation", {"c1", "c2", "c3"});
        Attenuation& att = light.attenuation;
        // (pairs, not structured bindings: clang 14, the fuzz build's, cannot capture those)
        for (const auto& entry : {std::pair<const char*, double*>{"c1", &att.c1}, {"c2", &att.c2}, {"c3", &att.c3}})
            r.optional_field(a, entry.first, [&, key = entry.first, out = entry.second](const Json& v) {
                *out = r.number(v, apath + "." + key, field("scene.lights[].attenuation." + std::string(key)));
            });
    });
    return light;
}

Camera read_camera(Reader& r, const Json& c) {
    r.expect_object(c, "scene.camera", "/scene/camera", {"eye", "target", "up", "fov_y"});
    Camera cam;
    r.optional_field(c, "eye", [&](const Json& v) { cam.eye = r.vec3(v, "scene.camera.eye", field("scene.camera.eye")); });
    r.optional_field(c, "target", [&](const Json& v) {
        cam.target = r.vec3(v, "scene.camera.target", field("scene.camera.target"));
    });
    r.optional_field(c, "up", [&](const Json& v) { cam.up = r.vec3(v, "scene.camera.up", field("scene.camera.up")); });
    r.optional_field(c, "fov_y", [&](const Json& v) {
        cam.fov_y = r.number(v, "scene.camera.fov_y", field("scene.camera.fov_y"));
    });
    if (cam.eye == cam.target) r.fail("scene.camera.target", "must differ from scene.camera.eye");
    return cam;
}

MeshSpec read_mesh(Reader& r, const Json& m, MeshSpec mesh) {
    r.expect_object(m, "scene.mesh", "/scene/mesh", {"shape", "path", "stacks", "slices"});
    r.optional_field(m, "shape", [&](const Json& v) {
        mesh.shape = r.enumeration<MeshShape>(v, "scene.mesh.shape", field("scene.mesh.shape"));
    });
    // The fewest subdivisions that still make the shape; shapes of a fixed
    // layout (cube, t-junction, quad-pair) ignore them.
    for (const auto& entry : {std::pair<const char*, int*>{"stacks", &mesh.stacks}, {"slices", &mesh.slices}}) {
        const char* key = entry.first;
        int* out = entry.second;
        const Field& f = field("scene.mesh." + std::string(key));
        r.optional_field(m, key, [&](const Json& v) {
            *out = r.integer(v, "scene.mesh." + std::string(key), f, field_min_for(f, mesh.shape));
        });
    }
    r.optional_field(m, "path", [&](const Json& v) { mesh.path = r.string(v, "scene.mesh.path"); });
    if (mesh.shape == MeshShape::file && mesh.path.empty())
        r.fail("scene.mesh.path", "required when the shape is \"file\" (a .gltf or .glb file)");
    return mesh;
}

RenderSettings read_render(Reader& r, const Json& s, RenderSettings rs) {
    r.expect_object(s, "scene.render", "/scene/render",
                    {"width", "height", "background", "shading", "specular_model", "viewer", "overflow",
                     "perspective_correct", "attenuation_limit", "two_sided", "color_space"});
    const Field& width = field("scene.render.width");
    const Field& height = field("scene.render.height");
    r.optional_field(s, "width", [&](const Json& v) { rs.width = r.integer(v, "scene.render.width", width, int(width.min)); });
    r.optional_field(s, "height", [&](const Json& v) {
        rs.height = r.integer(v, "scene.render.height", height, int(height.min));
    });
    r.optional_field(s, "background", [&](const Json& v) {
        rs.background = r.vec3(v, "scene.render.background", field("scene.render.background"));
    });
    r.optional_field(s, "shading", [&](const Json& v) {
        rs.shading = r.enumeration<Shading>(v, "scene.render.shading", field("scene.render.shading"));
    });
    r.optional_field(s, "specular_model", [&](const Json& v) {
        rs.specular_model = r.enumeration<SpecularModel>(v, "scene.render.specular_model", field("scene.render.specular_model"));
    });
    r.optional_field(s, "viewer", [&](const Json& v) {
        rs.viewer = r.enumeration<Viewer>(v, "scene.render.viewer", field("scene.render.viewer"));
    });
    r.optional_field(s, "overflow", [&](const Json& v) {
        rs.overflow = r.enumeration<Overflow>(v, "scene.render.overflow", field("scene.render.overflow"));
    });
    r.optional_field(s, "perspective_correct", [&](const Json& v) {
        rs.perspective_correct = r.boolean(v, "scene.render.perspective_correct");
    });
    r.optional_field(s, "attenuation_limit", [&](const Json& v) {
        rs.attenuation_limit = r.boolean(v, "scene.render.attenuation_limit");
    });
    r.optional_field(s, "two_sided", [&](const Json& v) { rs.two_sided = r.boolean(v, "scene.render.two_sided"); });
    r.optional_field(s, "color_space", [&](const Json& v) {
        rs.color_space = r.enumeration<ColorSpace>(v, "scene.render.color_space", field("scene.render.color_space"));
    });
    return rs;
}

Scene read_scene(Reader& r, const Json& j) {
    r.expect_object(j, "scene", "/scene", {"ambient", "lights", "camera", "mesh", "render"});
    Scene scene;
    r.optional_field(j, "ambient", [&](const Json& v) { scene.ambient = r.vec3(v, "scene.ambient", field("scene.ambient")); });
    r.optional_field(j, "lights", [&](const Json& v) {
        const auto most = static_cast<std::size_t>(field("scene.lights").max);
        if (!v.is_array()) r.fail("scene.lights", "expected an array of lights, got " + shown(v));
        if (v.size() > most)
            r.fail("scene.lights", "at most " + std::to_string(most) + " lights, got " + std::to_string(v.size()));
        scene.lights.clear();
        for (std::size_t i = 0; i < v.size(); ++i)
            r.recover([&] {
                scene.lights.push_back(read_light(r, v[i], "scene.lights[" + std::to_string(i) + "]",
                                                  "/scene/lights/" + std::to_string(i)));
            });
    });
    r.optional_field(j, "camera", [&](const Json& c) { scene.camera = read_camera(r, c); });
    r.optional_field(j, "mesh", [&](const Json& m) { scene.mesh = read_mesh(r, m, scene.mesh); });
    r.optional_field(j, "render", [&](const Json& s) { scene.render = read_render(r, s, scene.render); });
    return scene;
}

}  // namespace

Preset read_document(const Json& root, const std::string& source, std::vector<std::string>* warnings,
                     std::vector<PresetError>* problems) {
    Preset preset;
    std::vector<std::string> local_warnings;
    Reader r(source, &local_warnings, preset, problems);
    r.expect_object(root, "", "", {"shadelab", "name", "description", "material", "scene"});
    auto version = root.find("shadelab");
    if (version == root.end()) r.fail("shadelab", "required field missing (the format version, 1)");
    if (!version->is_number() || std::floor(version->get<double>()) != version->get<double>() ||
        version->get<double>() < 1)
        r.fail("shadelab", "expected the format version 1, got " + shown(*version));
    if (version->get<double>() > kPresetFormatVersion)
        r.fail("shadelab", "format version " + shown(*version) + " is newer than this Shadelab reads (" +
                               std::to_string(kPresetFormatVersion) + "); update Shadelab to open it");
    r.optional_field(root, "name", [&](const Json& v) { preset.name = r.string(v, "name"); });
    r.optional_field(root, "description", [&](const Json& v) { preset.description = r.string(v, "description"); });
    r.optional_field(root, "material", [&](const Json& v) { preset.material = read_material(r, v); });
    r.optional_field(root, "scene", [&](const Json& v) { preset.scene = read_scene(r, v); });
    if (warnings) warnings->insert(warnings->end(), local_warnings.begin(), local_warnings.end());
    return preset;
}

}  // namespace shadelab::preset_json
