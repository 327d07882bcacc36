// The preset format, read and written. The only file that includes nlohmann/json.
#include "core/formats/preset_io.h"

#include "core/model/enum_names.h"
#include "core/formats/preset_overrides.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace shadelab {

using Json = nlohmann::ordered_json;

PresetError::PresetError(std::string source, std::string field, std::string reason)
    : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + reason),
      source_(std::move(source)), field_(std::move(field)), reason_(std::move(reason)) {}

namespace {

// A short rendering of an offending value for error messages.
std::string shown(const Json& value) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

// A key as a JSON pointer reference token (RFC 6901): ~ is ~0 and / is ~1.
std::string pointer_token(const std::string& key) {
    std::string token;
    for (char c : key) {
        if (c == '~') token += "~0";
        else if (c == '/') token += "~1";
        else token += c;
    }
    return token;
}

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

    double number(const Json& value, const std::string& path, double lo, double hi, bool lo_open,
                  const std::string& range) const {
        if (!value.is_number()) fail(path, "expected a number " + range + ", got " + shown(value));
        const double x = value.get<double>();
        if (!std::isfinite(x) || x < lo || x > hi || (lo_open && x == lo))
            fail(path, "expected a number " + range + ", got " + shown(value));
        return x;
    }

    int integer(const Json& value, const std::string& path, int lo, int hi) const {
        const std::string range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (!value.is_number_integer() && !(value.is_number_float() && std::floor(value.get<double>()) == value.get<double>()))
            fail(path, "expected an integer " + range + ", got " + shown(value));
        const double x = value.get<double>();
        if (!(x >= lo && x <= hi)) fail(path, "expected an integer " + range + ", got " + shown(value));
        return static_cast<int>(x);
    }

    // Three numbers; `lo`/`hi` bound each channel.
    glm::dvec3 vec3(const Json& value, const std::string& path, double lo, double hi, const std::string& range) const {
        if (!value.is_array() || value.size() != 3)
            fail(path, "expected an array of 3 numbers " + range + ", got " + shown(value));
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) v[i] = number(value[i], path + "[" + std::to_string(i) + "]", lo, hi, false, range);
        return v;
    }

    glm::dvec3 finite_vec3(const Json& value, const std::string& path) const {
        const double big = std::numeric_limits<double>::max();
        return vec3(value, path, -big, big, "(finite)");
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
    E enumeration(const Json& value, const std::string& path) const {
        std::string choices;
        for (const auto& [v, name] : EnumNames<E>::table) choices += (choices.empty() ? "\"" : ", \"") + std::string(name) + "\"";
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

Material read_material(Reader& r, const Json& j) {
    r.expect_object(j, "material", "/material", {"ka", "kd", "ks", "shininess"});
    Material m;
    const std::string unit = "in [0,1]";
    r.optional_field(j, "ka", [&](const Json& v) { m.ka = r.vec3(v, "material.ka", 0, 1, unit); });
    r.optional_field(j, "kd", [&](const Json& v) { m.kd = r.vec3(v, "material.kd", 0, 1, unit); });
    r.optional_field(j, "ks", [&](const Json& v) { m.ks = r.vec3(v, "material.ks", 0, 1, unit); });
    r.optional_field(j, "shininess", [&](const Json& v) {
        m.shininess = r.number(v, "material.shininess", 0, 1e6, true, "in (0, 1000000]");
    });
    return m;
}

Light read_light(Reader& r, const Json& j, const std::string& path, const std::string& pointer) {
    r.expect_object(j, path, pointer,
                    {"type", "position", "direction", "diffuse", "specular", "attenuation", "intensity", "enabled"});
    Light light;
    auto type = j.find("type");
    if (type == j.end()) r.fail(path + ".type", "required field missing (\"point\" or \"directional\")");
    light.type = r.enumeration<LightType>(*type, path + ".type");
    const double big = std::numeric_limits<double>::max();
    r.optional_field(j, "position", [&](const Json& v) { light.position = r.finite_vec3(v, path + ".position"); });
    r.optional_field(j, "direction", [&](const Json& v) {
        light.direction = r.finite_vec3(v, path + ".direction");
        if (light.direction == glm::dvec3(0.0)) r.fail(path + ".direction", "must not be [0, 0, 0]");
    });
    r.optional_field(j, "diffuse", [&](const Json& v) { light.diffuse = r.vec3(v, path + ".diffuse", 0, big, ">= 0"); });
    r.optional_field(j, "specular", [&](const Json& v) { light.specular = r.vec3(v, path + ".specular", 0, big, ">= 0"); });
    r.optional_field(j, "intensity", [&](const Json& v) { light.intensity = r.number(v, path + ".intensity", 0, big, false, ">= 0"); });
    r.optional_field(j, "enabled", [&](const Json& v) { light.enabled = r.boolean(v, path + ".enabled"); });
    r.optional_field(j, "attenuation", [&](const Json& a) {
        const std::string apath = path + ".attenuation";
        r.expect_object(a, apath, pointer + "/attenuation", {"c1", "c2", "c3"});
        r.optional_field(a, "c1", [&](const Json& v) { light.attenuation.c1 = r.number(v, apath + ".c1", 0, big, false, ">= 0"); });
        r.optional_field(a, "c2", [&](const Json& v) { light.attenuation.c2 = r.number(v, apath + ".c2", 0, big, false, ">= 0"); });
        r.optional_field(a, "c3", [&](const Json& v) { light.attenuation.c3 = r.number(v, apath + ".c3", 0, big, false, ">= 0"); });
    });
    return light;
}

Scene read_scene(Reader& r, const Json& j) {
    r.expect_object(j, "scene", "/scene", {"ambient", "lights", "camera", "mesh", "render"});
    Scene scene;
    const double big = std::numeric_limits<double>::max();
    r.optional_field(j, "ambient", [&](const Json& v) { scene.ambient = r.vec3(v, "scene.ambient", 0, big, ">= 0"); });
    r.optional_field(j, "lights", [&](const Json& v) {
        if (!v.is_array()) r.fail("scene.lights", "expected an array of lights, got " + shown(v));
        if (v.size() > static_cast<std::size_t>(kMaxLights))
            r.fail("scene.lights", "at most " + std::to_string(kMaxLights) + " lights, got " + std::to_string(v.size()));
        scene.lights.clear();
        for (std::size_t i = 0; i < v.size(); ++i)
            r.recover([&] {
                scene.lights.push_back(read_light(r, v[i], "scene.lights[" + std::to_string(i) + "]",
                                                  "/scene/lights/" + std::to_string(i)));
            });
    });
    r.optional_field(j, "camera", [&](const Json& c) {
        r.expect_object(c, "scene.camera", "/scene/camera", {"eye", "target", "up", "fov_y"});
        Camera& cam = scene.camera;
        r.optional_field(c, "eye", [&](const Json& v) { cam.eye = r.finite_vec3(v, "scene.camera.eye"); });
        r.optional_field(c, "target", [&](const Json& v) { cam.target = r.finite_vec3(v, "scene.camera.target"); });
        r.optional_field(c, "up", [&](const Json& v) {
            cam.up = r.finite_vec3(v, "scene.camera.up");
            if (cam.up == glm::dvec3(0.0)) r.fail("scene.camera.up", "must not be [0, 0, 0]");
        });
        r.optional_field(c, "fov_y", [&](const Json& v) {
            cam.fov_y = r.number(v, "scene.camera.fov_y", 0, 179.9, true, "in (0, 179.9] degrees");
        });
        if (cam.eye == cam.target) r.fail("scene.camera.target", "must differ from scene.camera.eye");
    });
    r.optional_field(j, "mesh", [&](const Json& m) {
        r.expect_object(m, "scene.mesh", "/scene/mesh", {"shape", "path", "stacks", "slices"});
        MeshSpec& mesh = scene.mesh;
        r.optional_field(m, "shape", [&](const Json& v) { mesh.shape = r.enumeration<MeshShape>(v, "scene.mesh.shape"); });
        // The fewest subdivisions that still make the shape (docs/preset.schema.json says the same);
        // shapes of a fixed layout (cube, t-junction, quad-pair) ignore them.
        const int min_stacks = mesh.shape == MeshShape::sphere ? 2 : mesh.shape == MeshShape::torus ? 3 : 1;
        const int min_slices = mesh.shape == MeshShape::sphere || mesh.shape == MeshShape::torus ? 3 : 1;
        r.optional_field(m, "stacks", [&](const Json& v) { mesh.stacks = r.integer(v, "scene.mesh.stacks", min_stacks, kMaxTessellation); });
        r.optional_field(m, "slices", [&](const Json& v) { mesh.slices = r.integer(v, "scene.mesh.slices", min_slices, kMaxTessellation); });
        r.optional_field(m, "path", [&](const Json& v) { mesh.path = r.string(v, "scene.mesh.path"); });
        if (mesh.shape == MeshShape::file && mesh.path.empty())
            r.fail("scene.mesh.path", "required when the shape is \"file\" (a .gltf or .glb file)");
    });
    r.optional_field(j, "render", [&](const Json& s) {
        r.expect_object(s, "scene.render", "/scene/render",
                        {"width", "height", "background", "shading", "specular_model", "viewer", "overflow",
                         "perspective_correct"});
        RenderSettings& rs = scene.render;
        r.optional_field(s, "width", [&](const Json& v) { rs.width = r.integer(v, "scene.render.width", 1, kMaxImageSide); });
        r.optional_field(s, "height", [&](const Json& v) { rs.height = r.integer(v, "scene.render.height", 1, kMaxImageSide); });
        r.optional_field(s, "background", [&](const Json& v) { rs.background = r.vec3(v, "scene.render.background", 0, 1, "in [0,1]"); });
        r.optional_field(s, "shading", [&](const Json& v) { rs.shading = r.enumeration<Shading>(v, "scene.render.shading"); });
        r.optional_field(s, "specular_model", [&](const Json& v) {
            rs.specular_model = r.enumeration<SpecularModel>(v, "scene.render.specular_model");
        });
        r.optional_field(s, "viewer", [&](const Json& v) { rs.viewer = r.enumeration<Viewer>(v, "scene.render.viewer"); });
        r.optional_field(s, "overflow", [&](const Json& v) { rs.overflow = r.enumeration<Overflow>(v, "scene.render.overflow"); });
        r.optional_field(s, "perspective_correct", [&](const Json& v) {
            rs.perspective_correct = r.boolean(v, "scene.render.perspective_correct");
        });
    });
    return scene;
}

// "line L, column C" of a byte offset, for JSON syntax errors.
std::string text_position(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Json write_vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

// A number in the shortest text that reads back as the same double:
// integral values without a fraction ("35", not "35.0"), -0 as "-0.0" (a bare
// "-0" would read back as the integer 0).
std::string number_text(double x) {
    if (!std::isfinite(x)) return "null";  // never produced: every number read or written is finite
    if (x == 0) return std::signbit(x) ? "-0.0" : "0";
    if (std::floor(x) == x && std::fabs(x) < 9007199254740992.0) return std::to_string(static_cast<long long>(x));
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
    return error == std::errc() ? std::string(buffer, end) : Json(x).dump();
}

std::string scalar_text(const Json& value) {
    if (value.is_number_float()) return number_text(value.get<double>());
    return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool is_scalar(const Json& value) { return !value.is_object() && !value.is_array(); }

// The canonical layout: objects one member per line with a 2-space indent,
// arrays of scalars on one line ("[0.1, 0.2, 0.3]"), other arrays one element per line.
void write_canonical(const Json& value, int indent, std::string& out) {
    const std::string inner(indent + 2, ' '), outer(indent, ' ');
    if (value.is_object()) {
        if (value.empty()) return void(out += "{}");
        out += "{\n";
        bool first = true;
        for (const auto& [key, member] : value.items()) {
            if (!first) out += ",\n";
            first = false;
            out += inner + Json(key).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
            write_canonical(member, indent + 2, out);
        }
        out += "\n" + outer + "}";
    } else if (value.is_array()) {
        if (value.empty()) return void(out += "[]");
        const bool inline_array = std::all_of(value.begin(), value.end(), is_scalar);
        out += inline_array ? "[" : "[\n";
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (i > 0) out += inline_array ? ", " : ",\n";
            if (!inline_array) out += inner;
            write_canonical(value[i], indent + 2, out);
        }
        out += inline_array ? "]" : "\n" + outer + "]";
    } else {
        out += scalar_text(value);
    }
}

Json write_mesh(const MeshSpec& mesh) {
    Json j = {{"shape", std::string(enum_name(mesh.shape))}};
    if (!mesh.path.empty()) j["path"] = mesh.path;
    j["stacks"] = mesh.stacks;
    j["slices"] = mesh.slices;
    return j;
}

}  // namespace

namespace {

// The document of a preset's text; a syntax error is a PresetError naming the place.
Json parse_document(std::string_view text, const std::string& source) {
    Json root;
    try {
        root = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 2:
        // syntax error while parsing value - <reason>": keep only the reason.
        std::string reason = e.what();
        if (auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
        if (auto dash = reason.find(" - "); dash != std::string::npos) reason = reason.substr(dash + 3);
        throw PresetError(source, "", text_position(text, e.byte == 0 ? 0 : e.byte - 1) + ": invalid JSON: " + reason);
    } catch (const Json::exception& e) {  // e.g. a number too large for a double
        std::string reason = e.what();
        if (auto bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
        throw PresetError(source, "", "invalid JSON: " + reason);
    }
    return root;
}

// Reads a preset from its document; every problem names its field.
Preset read_document(const Json& root, const std::string& source, std::vector<std::string>* warnings,
                     std::vector<PresetError>* problems = nullptr) {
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

}  // namespace

Preset parse_preset(std::string_view text, const std::string& source, std::vector<std::string>* warnings) {
    return read_document(parse_document(text, source), source, warnings);
}

std::vector<PresetError> preset_problems(std::string_view text, const std::string& source,
                                         std::vector<std::string>* warnings) {
    std::vector<PresetError> problems;
    try {
        read_document(parse_document(text, source), source, warnings, &problems);
    } catch (const PresetError& e) {  // the text is no JSON, or no preset of this format at all
        problems.push_back(e);
    }
    return problems;
}

std::string read_preset_text(const std::filesystem::path& path) {
    const std::string source = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw PresetError(source, "", "is a directory, not a preset file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PresetError(source, "", "cannot open the file (missing or unreadable)");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw PresetError(source, "", "read error");
    return text.str();
}

Preset load_preset(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    return parse_preset(read_preset_text(path), path.string(), warnings);
}

// Command-line overrides (core/formats/preset_overrides.h), applied to the document.
namespace {

std::string describe(const Json& value) {
    if (value.is_object()) return "an object";
    if (value.is_array()) return "an array of " + std::to_string(value.size());
    if (value.is_string()) return "a string";
    if (value.is_boolean()) return "true or false";
    if (value.is_null()) return "null";
    return "a number";
}

// The override's JSON pointer: /scene/lights/0/position.
std::string override_pointer(const PresetOverride& o) {
    std::string pointer;
    for (const FieldStep& s : o.steps) {
        pointer += '/';  // appended apart: g++ 12 warns (-Wrestrict, a false positive) on "/" + string here
        pointer += s.index ? std::to_string(*s.index) : pointer_token(s.key);
    }
    return pointer;
}

// True when one of two paths is the other or lies inside it ("a.b" and "a.b[1]").
bool paths_overlap(const std::string& a, const std::string& b, std::string_view separators) {
    const std::string& shorter = a.size() <= b.size() ? a : b;
    const std::string& longer = a.size() <= b.size() ? b : a;
    if (longer.compare(0, shorter.size(), shorter) != 0) return false;
    return longer.size() == shorter.size() || separators.find(longer[shorter.size()]) != std::string_view::npos;
}

void apply_override(Json& root, const PresetOverride& o, const Json& defaults, const std::string& source) {
    auto fail = [&](const std::string& reason) { throw PresetError(source, o.origin + " " + o.path, reason); };
    const Json value = Json::parse(o.value);
    Json* node = &root;
    const Json* fallback = &defaults;  // the same place in a preset with every default written out
    std::vector<FieldStep> walked;
    for (std::size_t i = 0; i < o.steps.size(); ++i) {
        const FieldStep& step = o.steps[i];
        const bool last = i + 1 == o.steps.size();
        const std::string here = walked.empty() ? std::string("the preset") : field_path_text(walked);
        if (!step.index) {
            if (!node->is_object()) fail(here + " is " + describe(*node) + ", not an object");
            const Json* child_fallback = nullptr;
            if (fallback && fallback->is_object())
                if (auto it = fallback->find(step.key); it != fallback->end()) child_fallback = &*it;
            if (last) {
                (*node)[step.key] = value;
                return;
            }
            // A missing object is created empty (its fields default anyway); a
            // missing list starts as the default one, so lights[0] is the default key light.
            if (!node->contains(step.key))
                (*node)[step.key] = child_fallback && child_fallback->is_array() ? *child_fallback : Json::object();
            node = &(*node)[step.key];
            fallback = child_fallback;
        } else {
            if (!node->is_array()) fail(here + " is " + describe(*node) + ", not an array");
            const std::size_t index = *step.index, count = node->size();
            if (index > count) {
                if (here == "scene.lights")
                    fail("no light " + std::to_string(index) + " (the preset has " + std::to_string(count) + ")");
                fail("no element " + std::to_string(index) + " (" + here + " has " + std::to_string(count) + ")");
            }
            fallback = fallback && fallback->is_array() && index < fallback->size() ? &(*fallback)[index] : nullptr;
            if (index == count) node->push_back(last ? value : Json::object());  // [count] appends
            else if (last) (*node)[index] = value;
            if (last) return;
            node = &(*node)[index];
        }
        walked.push_back(step);
    }
}

}  // namespace

PresetOverride make_override(std::string_view path, std::string_view value, const std::string& origin) {
    PresetOverride o;
    o.origin = origin;
    o.path = expand_field_alias(path);
    o.steps = parse_field_path(o.path, origin);
    o.path = field_path_text(o.steps);
    const std::string shown_text = origin + " " + std::string(path) + "=" + std::string(value);
    if (value.empty()) throw PresetError(shown_text, "", "no value after '='");
    try {
        o.value = Json::parse(value.begin(), value.end()).dump();
    } catch (const Json::exception& e) {
        // A bare word (flat, blinn-phong) is a string; text that looks like
        // JSON but is not (a number, a list, an object, a quoted string) is an error.
        const char first = value.front();
        if (std::string_view("[{\"-+.0123456789").find(first) != std::string_view::npos) {
            std::string reason = e.what();
            if (auto dash = reason.find(" - "); dash != std::string::npos) reason = reason.substr(dash + 3);
            throw PresetError(shown_text, "", "the value is not valid JSON: " + reason);
        }
        try {
            o.value = Json(std::string(value)).dump();
        } catch (const Json::type_error&) {  // a JSON string must be UTF-8 (a Latin-1 terminal, a stray byte)
            throw PresetError(shown_text, "", "the value is not valid UTF-8 text");
        }
    }
    return o;
}

PresetOverride parse_override(std::string_view text, const std::string& origin) {
    const std::size_t equals = text.find('=');
    if (equals == std::string_view::npos)
        throw PresetError(origin + " " + std::string(text), "", "expected PATH=VALUE, e.g. material.shininess=100");
    return make_override(text.substr(0, equals), text.substr(equals + 1), origin);
}

Preset parse_preset(std::string_view text, const std::string& source, const PresetEdits& edits,
                    std::vector<std::string>* warnings) {
    Json root = parse_document(text, source);
    if (edits.scene || !edits.overrides.empty()) {
        if (!root.is_object()) throw PresetError(source, "", "expected an object, got " + shown(root));
        if (edits.scene) {
            Preset rig;
            rig.scene = *edits.scene;
            root["scene"] = Json::parse(format_preset(rig))["scene"];
        }
        Preset all_defaults;
        all_defaults.material = Material{};
        all_defaults.scene = Scene{};
        const Json defaults = Json::parse(format_preset(all_defaults));
        for (const PresetOverride& o : edits.overrides) apply_override(root, o, defaults, source);
    }
    std::vector<std::string> local_warnings;
    Preset preset;
    try {
        preset = read_document(root, source, &local_warnings);
    } catch (const PresetError& e) {
        // An error in an overridden field is the override's: say so.
        for (auto o = edits.overrides.rbegin(); o != edits.overrides.rend(); ++o)
            if (!e.field().empty() && paths_overlap(e.field(), o->path, ".["))
                throw PresetError(e.source(), o->origin + " " + e.field(), e.reason());
        throw;
    }
    for (const PresetOverride& o : edits.overrides) {
        const std::string pointer = override_pointer(o);
        for (const auto& unknown : preset.unknown_fields)
            if (paths_overlap(unknown.first, pointer, "/"))
                throw PresetError(source, o.origin + " " + o.path, "no such field in the preset format");
    }
    if (warnings) warnings->insert(warnings->end(), local_warnings.begin(), local_warnings.end());
    return preset;
}

Preset load_preset(const std::filesystem::path& path, const PresetEdits& edits, std::vector<std::string>* warnings) {
    return parse_preset(read_preset_text(path), path.string(), edits, warnings);
}

std::string format_preset(const Preset& preset) {
    Json root;
    root["shadelab"] = kPresetFormatVersion;
    if (!preset.name.empty()) root["name"] = preset.name;
    if (!preset.description.empty()) root["description"] = preset.description;
    if (preset.material) {
        const Material& m = *preset.material;
        root["material"] = {{"ka", write_vec3(m.ka)}, {"kd", write_vec3(m.kd)}, {"ks", write_vec3(m.ks)},
                            {"shininess", m.shininess}};
    }
    if (preset.scene) {
        const Scene& s = *preset.scene;
        Json lights = Json::array();
        for (const Light& l : s.lights) {
            Json light;
            light["type"] = std::string(enum_name(l.type));
            if (l.type == LightType::point) light["position"] = write_vec3(l.position);
            else light["direction"] = write_vec3(l.direction);
            light["diffuse"] = write_vec3(l.diffuse);
            light["specular"] = write_vec3(l.specular);
            if (l.type == LightType::point)
                light["attenuation"] = {{"c1", l.attenuation.c1}, {"c2", l.attenuation.c2}, {"c3", l.attenuation.c3}};
            light["intensity"] = l.intensity;
            light["enabled"] = l.enabled;
            lights.push_back(light);
        }
        const Camera& c = s.camera;
        const RenderSettings& r = s.render;
        root["scene"] = {
            {"ambient", write_vec3(s.ambient)},
            {"lights", lights},
            {"camera", {{"eye", write_vec3(c.eye)}, {"target", write_vec3(c.target)}, {"up", write_vec3(c.up)}, {"fov_y", c.fov_y}}},
            {"mesh", write_mesh(s.mesh)},
            {"render",
             {{"width", r.width}, {"height", r.height}, {"background", write_vec3(r.background)},
              {"shading", std::string(enum_name(r.shading))}, {"specular_model", std::string(enum_name(r.specular_model))},
              {"viewer", std::string(enum_name(r.viewer))}, {"overflow", std::string(enum_name(r.overflow))},
              {"perspective_correct", r.perspective_correct}}},
        };
    }
    for (const auto& [pointer, value] : preset.unknown_fields) {
        const Json::json_pointer where(pointer);
        // Keep an unknown field only where its parent object still exists.
        if (root.contains(where.parent_pointer()) && root[where.parent_pointer()].is_object())
            root[where] = Json::parse(value);
    }
    std::string text;
    write_canonical(root, 0, text);
    return text + "\n";
}

}  // namespace shadelab
