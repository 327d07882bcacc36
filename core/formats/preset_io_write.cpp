// Writing a preset: the canonical text of format version 1 (docs/presets.md). The
// OpenGL fields (emission, a light's ambient, spot lights, attenuation_limit, two_sided)
// and color_space
// are written only where they differ from their defaults, so that a preset that does
// not use them keeps the text it had before they existed.
#include "core/formats/preset_io_json.h"

#include "core/model/enum_names.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace shadelab {

namespace preset_json {

namespace {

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

Json preset_document(const Preset& preset) {
    Json root;
    root["shadelab"] = kPresetFormatVersion;
    if (!preset.name.empty()) root["name"] = preset.name;
    if (!preset.description.empty()) root["description"] = preset.description;
    if (preset.material) {
        const Material& m = *preset.material;
        root["material"] = {{"ka", write_vec3(m.ka)}, {"kd", write_vec3(m.kd)}, {"ks", write_vec3(m.ks)},
                            {"shininess", m.shininess}};
        if (m.emission != Material{}.emission) root["material"]["emission"] = write_vec3(m.emission);
    }
    if (preset.scene) {
        const Scene& s = *preset.scene;
        Json lights = Json::array();
        for (const Light& l : s.lights) {
            Json light;
            light["type"] = std::string(enum_name(l.type));
            const bool positional = l.type != LightType::directional;
            if (positional) light["position"] = write_vec3(l.position);
            else light["direction"] = write_vec3(l.direction);
            if (l.ambient != Light{}.ambient) light["ambient"] = write_vec3(l.ambient);
            light["diffuse"] = write_vec3(l.diffuse);
            light["specular"] = write_vec3(l.specular);
            if (positional)
                light["attenuation"] = {{"c1", l.attenuation.c1}, {"c2", l.attenuation.c2}, {"c3", l.attenuation.c3}};
            if (l.type == LightType::spot) {
                light["spot_direction"] = write_vec3(l.spot_direction);
                light["spot_cutoff"] = l.spot_cutoff;
                light["spot_exponent"] = l.spot_exponent;
            }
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
        const RenderSettings defaults{};
        Json& render = root["scene"]["render"];
        if (r.attenuation_limit != defaults.attenuation_limit) render["attenuation_limit"] = r.attenuation_limit;
        if (r.two_sided != defaults.two_sided) render["two_sided"] = r.two_sided;
        if (r.color_space != defaults.color_space) render["color_space"] = std::string(enum_name(r.color_space));
    }
    for (const auto& [pointer, value] : preset.unknown_fields) {
        const Json::json_pointer where(pointer);
        // Keep an unknown field only where its parent object still exists.
        if (root.contains(where.parent_pointer()) && root[where.parent_pointer()].is_object())
            root[where] = Json::parse(value);
    }
    return root;
}

}  // namespace preset_json

std::string format_preset(const Preset& preset) {
    std::string text;
    preset_json::write_canonical(preset_json::preset_document(preset), 0, text);
    return text + "\n";
}

}  // namespace shadelab
