// The edited model: plain data that the UI edits and the renderer reads.
//
// Every default lives here, once, next to the member it initialises. The
// defaults are those of preset format version 1 (docs/model.md): a preset that
// leaves a field out gets exactly the value written here. Each field's range,
// unit and help live in the field table, core/model/fields.h, which reads its
// defaults from here.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace shadelab {

using Vec3 = glm::dvec3;   // positions and directions, world space, right-handed, y up
using Color = glm::dvec3;  // RGB, one value per channel (the seed's lambda)

// The material's reflection coefficients (the seed's k_a, k_d, k_s, n).
struct Material {
    Color ka{0.24725, 0.1995, 0.0745};       // ambient reflection, each channel in [0,1]
    Color kd{0.75164, 0.60648, 0.22648};     // diffuse reflection, each channel in [0,1]
    Color ks{0.628281, 0.555802, 0.366065};  // specular reflection, each channel in [0,1]
    double shininess = 51.2;                 // the specular exponent n, > 0
    Color emission{0, 0, 0};                 // k_e, added unattenuated (GL_EMISSION), each channel >= 0

    bool operator==(const Material&) const = default;
};

// f_att = min(1 / (c1 + c2 d + c3 d^2), 1) for a point or spot light at distance d
// (without the cap when scene.render.attenuation_limit is false).
struct Attenuation {
    double c1 = 1.0;  // constant term, >= 0
    double c2 = 0.0;  // linear term, >= 0
    double c3 = 0.0;  // quadratic term, >= 0

    bool operator==(const Attenuation&) const = default;
};

enum class LightType { point, directional, spot };

// A spot light's cone: spot_cutoff = 180 turns it off (OpenGL's GL_SPOT_CUTOFF).
inline constexpr double kSpotCutoffOff = 180.0;

struct Light {
    LightType type = LightType::point;
    Vec3 position{3, 3, 4};      // point and spot lights: where the light is
    Vec3 direction{1, -1, -1};   // directional lights: where the light travels (L = -direction)
    Color ambient{0, 0, 0};      // L_a,i: the light's own ambient, each channel >= 0 (GL_AMBIENT)
    Color diffuse{1, 1, 1};      // L_d, each channel >= 0 (may exceed 1)
    Color specular{1, 1, 1};     // L_s, each channel >= 0 (may exceed 1)
    Attenuation attenuation{};   // point and spot lights; directional lights have f_att = 1
    Vec3 spot_direction{0, 0, -1};  // spot lights: the cone's axis D (GL_SPOT_DIRECTION), not zero
    double spot_cutoff = kSpotCutoffOff;  // spot lights: the cone's half angle, degrees, in (0, 90] or 180
    double spot_exponent = 0.0;  // spot lights: the falloff max(-L.D, 0)^exponent, in [0, 128]
    double intensity = 1.0;      // multiplies L_a,i, L_d and L_s, >= 0
    bool enabled = true;         // a disabled light contributes nothing

    bool operator==(const Light&) const = default;
};

struct Camera {
    Vec3 eye{0, 0, 4};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    double fov_y = 35.0;  // vertical field of view, degrees, in (0, 180)

    bool operator==(const Camera&) const = default;
};

// t_junction, corrugated and quad_pair are the artifact meshes of docs/presets.md;
// file is a glTF mesh (docs/gltf.md).
enum class MeshShape { sphere, cube, torus, plane, t_junction, corrugated, quad_pair, file };

// Which mesh the preview draws. Shapes are built by build_mesh() (core/formats/mesh_source.h).
struct MeshSpec {
    MeshShape shape = MeshShape::sphere;
    int stacks = 48;  // sphere: subdivisions of theta; torus: of the tube; plane, corrugated: rows
    int slices = 96;  // sphere: subdivisions of phi; torus: around the ring; plane: columns; corrugated: ridges
    std::string path;  // file: a .gltf or .glb, relative to the preset's folder (docs/gltf.md)

    bool operator==(const MeshSpec&) const = default;
};

enum class Shading { flat, gouraud, phong };
enum class SpecularModel { phong, blinn_phong };
enum class Viewer { local, infinite };
enum class Overflow { clamp, normalize };
// What the equation's values are (docs/model.md, "What the numbers are"): classic, display
// values written straight out as fixed-function OpenGL did; linear, linear light that 8-bit
// and 16-bit outputs sRGB-encode after the overflow step.
enum class ColorSpace { classic, linear };

struct RenderSettings {
    int width = 512;
    int height = 512;
    Color background{0, 0, 0};
    Shading shading = Shading::phong;
    SpecularModel specular_model = SpecularModel::phong;
    Viewer viewer = Viewer::local;
    Overflow overflow = Overflow::clamp;
    bool perspective_correct = true;
    bool attenuation_limit = true;  // f_att capped at 1 (docs/model.md); false: OpenGL's uncapped 1 / (...)
    bool two_sided = false;         // GL_LIGHT_MODEL_TWO_SIDE: back faces lit with the normal flipped
    ColorSpace color_space = ColorSpace::classic;  // classic: display values; linear: sRGB-encoded for display

    bool operator==(const RenderSettings&) const = default;
};

// Everything but the material: the light rig, camera, mesh and render settings.
struct Scene {
    Color ambient{0.2, 0.2, 0.2};  // the global ambient light L_a
    std::vector<Light> lights = default_lights();
    Camera camera{};
    MeshSpec mesh{};
    RenderSettings render{};

    bool operator==(const Scene&) const = default;

    static std::vector<Light> default_lights() {
        Light key;  // a white point light up and to the right of the eye
        Light fill;
        fill.type = LightType::directional;
        fill.direction = {1, -1, -1};
        fill.diffuse = {0.3, 0.3, 0.3};
        fill.specular = {0, 0, 0};
        return {key, fill};
    }
};

// The edited whole: what an edit can change, and what a render reads.
struct Model {
    Material material{};
    Scene scene{};

    bool operator==(const Model&) const = default;
};

// Limits that keep every valid input renderable (docs/model.md).
inline constexpr int kMaxImageSide = 8192;
inline constexpr int kMaxLights = 64;
inline constexpr int kMaxTessellation = 2048;

}  // namespace shadelab
