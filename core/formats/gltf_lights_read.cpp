// KHR_lights_punctual lights and a glTF camera read back as a Phong scene
// (docs/gltf.md, "The file's lights and camera"): the inverse of gltf_write.cpp's lights and camera.
#include "core/formats/gltf_tinygltf.h"
#include "core/formats/light_units.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab::gltf_detail {

using tinygltf::Value;

namespace {

// The light a node places, or -1: its KHR_lights_punctual extension's "light".
int light_of(const tinygltf::Node& node) {
    const auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return -1;
    const Value& index = it->second.Get("light");
    return index.IsInt() ? index.GetNumberAsInt() : -1;
}

// Where a node's -z points in the world (glTF lights and cameras look down their -z),
// or nothing when its transform collapses the axis.
std::optional<glm::dvec3> minus_z(const glm::dmat4& world) {
    const glm::dvec3 axis = -glm::dvec3(world[2]);
    const double length = glm::length(axis);
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    return axis / length;
}

// The camera at the node: the eye at its origin, looking down its -z with its +y up.
// glTF has no target, so the target is the point of the line of sight nearest the
// world's origin (where the file's object usually is, and where Shadelab's export puts
// it); when the origin is behind the eye, the point as far ahead as the origin is away.
Camera camera_at(const tinygltf::Camera& gltf, const glm::dmat4& world, const std::string& where,
                 std::vector<std::string>& warnings) {
    Camera camera;
    const std::optional<glm::dvec3> forward = minus_z(world);
    if (!forward) {
        warnings.push_back(where + ": its transform has no -z axis; the default camera is used");
        return camera;
    }
    camera.eye = glm::dvec3(world[3]);
    double ahead = glm::dot(-camera.eye, *forward);
    if (!(ahead > 1e-9)) ahead = std::max(glm::length(camera.eye), 1.0);
    camera.target = camera.eye + ahead * *forward;
    glm::dvec3 up = glm::dvec3(world[1]);
    up -= glm::dot(up, *forward) * *forward;
    if (glm::length(up) > 1e-12) camera.up = glm::normalize(up);
    else camera.up = std::abs(forward->y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    if (gltf.type == "perspective") {
        const double yfov = gltf.perspective.yfov;
        if (yfov > 0 && yfov < M_PI) camera.fov_y = yfov * 180.0 / M_PI;
        else warnings.push_back(where + ": yfov " + std::to_string(yfov) + " is not in (0, pi); the field of view stays " +
                                std::to_string(camera.fov_y) + " degrees");
    }
    return camera;
}

// A light's units, as its extras name them (Shadelab's export writes them there): spec unless "unitless".
LightUnits units_of(const tinygltf::Light& gltf) {
    if (gltf.extras.IsObject() && gltf.extras.Has("units") && gltf.extras.Get("units").IsString() &&
        gltf.extras.Get("units").Get<std::string>() == "unitless")
        return LightUnits::unitless;
    return LightUnits::spec;
}

// A light's attenuation, as Shadelab's export records it in the light's extras, else the
// default c1 = 1 (no falloff), the attenuation the intensity is then matched for.
Attenuation attenuation_of(const tinygltf::Light& gltf) {
    Attenuation a;
    if (!gltf.extras.IsObject() || !gltf.extras.Has("attenuation")) return a;
    const Value& v = gltf.extras.Get("attenuation");
    double c[3];
    const char* keys[3] = {"c1", "c2", "c3"};
    for (int i = 0; i < 3; ++i) {
        if (!v.IsObject() || !v.Has(keys[i]) || !v.Get(keys[i]).IsNumber()) return a;
        c[i] = v.Get(keys[i]).GetNumberAsDouble();
        if (!(c[i] >= 0) || !std::isfinite(c[i])) return a;
    }
    if (!(c[0] + c[1] + c[2] > 0)) return a;
    return {c[0], c[1], c[2]};
}

// OpenGL's spot cone from glTF's: the cutoff is the outer cone angle; the exponent inverts
// the export's inner angle acos(0.5^(1/e)), the angle at which cos^e falls to 1/2, so
// e = ln(1/2) / ln(cos inner); an inner angle at 0.99 x the outer (or beyond) is e = 0.
void read_cone(const tinygltf::SpotLight& spot, Light& light, const std::string& where, std::vector<std::string>& warnings) {
    double outer = spot.outerConeAngle;
    if (!(outer > 0) || !std::isfinite(outer)) {
        warnings.push_back(where + ".spot.outerConeAngle: not above 0; using glTF's default pi/4");
        outer = M_PI / 4;
    } else if (outer > M_PI / 2) {
        warnings.push_back(where + ".spot.outerConeAngle: above pi/2; clamped to pi/2 (a spot_cutoff of 90)");
        outer = M_PI / 2;
    }
    light.spot_cutoff = outer * 180.0 / M_PI;
    const double inner = std::isfinite(spot.innerConeAngle) ? spot.innerConeAngle : 0.0;
    if (inner >= 0.99 * outer * (1.0 - 1e-12)) light.spot_exponent = 0.0;
    else if (!(inner > 0)) light.spot_exponent = 128.0;
    else light.spot_exponent = std::clamp(std::log(0.5) / std::log(std::cos(inner)), 0.0, 128.0);
}

struct Placed {
    int light;
    std::string field;
    glm::dmat4 world;
};

}  // namespace

std::optional<Scene> read_gltf_scene(const tinygltf::Model& model, const std::string& source,
                                     std::vector<std::string>& warnings) {
    std::vector<Placed> placed;
    std::optional<Camera> camera;
    visit_nodes(model, source, [&](int, const tinygltf::Node& node, const std::string& field, const glm::dmat4& world) {
        if (const int l = light_of(node); l >= 0) placed.push_back({l, field, world});
        if (node.camera >= 0 && !camera) {
            if (static_cast<std::size_t>(node.camera) < model.cameras.size())
                camera = camera_at(model.cameras[static_cast<std::size_t>(node.camera)], world, source + ": " + field, warnings);
            else warnings.push_back(source + ": " + field + ".camera: refers to a camera that is not there; ignored");
        }
    });
    Scene scene;
    scene.lights.clear();
    if (camera) scene.camera = *camera;  // first: the lights' strengths are matched at its target
    for (const Placed& p : placed) {
        const std::string where = source + ": " + p.field + ".extensions.KHR_lights_punctual.light";
        if (static_cast<std::size_t>(p.light) >= model.lights.size()) {
            warnings.push_back(where + ": refers to lights[" + std::to_string(p.light) + "], but there are " +
                               std::to_string(model.lights.size()) + "; ignored");
            continue;
        }
        if (scene.lights.size() == static_cast<std::size_t>(kMaxLights)) {
            warnings.push_back(source + ": the file places " + std::to_string(placed.size()) + " lights; Shadelab keeps the first " +
                               std::to_string(kMaxLights));
            break;
        }
        const tinygltf::Light& gltf = model.lights[static_cast<std::size_t>(p.light)];
        const std::string field = source + ": " + item("lights", static_cast<std::size_t>(p.light));
        Light light;
        if (gltf.type == "point") light.type = LightType::point;
        else if (gltf.type == "directional") light.type = LightType::directional;
        else if (gltf.type == "spot") light.type = LightType::spot;
        else {
            warnings.push_back(field + ".type: \"" + gltf.type + "\" is not point, directional or spot; ignored");
            continue;
        }
        Color colour(1.0);
        if (gltf.color.size() == 3) {
            for (int i = 0; i < 3; ++i) colour[i] = std::isfinite(gltf.color[i]) ? std::max(gltf.color[i], 0.0) : 0.0;
        } else if (!gltf.color.empty()) {
            warnings.push_back(field + ".color: not 3 numbers, using [1, 1, 1]");
        }
        light.diffuse = light.specular = colour;
        const std::optional<glm::dvec3> axis = minus_z(p.world);
        if (!axis && light.type != LightType::point)
            warnings.push_back(source + ": " + p.field + ": its transform has no -z axis; the light shines along -z");
        if (light.type == LightType::directional) light.direction = axis.value_or(glm::dvec3(0, 0, -1));
        else light.position = glm::dvec3(p.world[3]);
        if (light.type == LightType::spot) {
            light.spot_direction = axis.value_or(glm::dvec3(0, 0, -1));
            read_cone(gltf.spot, light, field, warnings);
        }
        if (light.type != LightType::directional) light.attenuation = attenuation_of(gltf);
        if (gltf.range > 0)
            warnings.push_back(field + ".range: Phong lights have no range; ignored");
        double intensity = gltf.intensity;
        if (!(intensity >= 0) || !std::isfinite(intensity)) {
            warnings.push_back(field + ".intensity: not a finite number >= 0; using 0");
            intensity = 0.0;
        }
        // The inverse of the export's light units (docs/gltf.md): P = I / (683 pi d^2 f_att), or / (683 pi).
        light.intensity = phong_light_strength(intensity, light.type, light_at_target(light, scene), units_of(gltf));
        scene.lights.push_back(light);
    }
    if (scene.lights.empty()) return std::nullopt;
    return scene;
}

}  // namespace shadelab::gltf_detail
