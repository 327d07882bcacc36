// The table of preset fields (core/model/fields.h). Ranges are those of
// docs/model.md and docs/presets.md; defaults come from core/model/model.h.
#include "core/model/fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace shadelab {

namespace {

FieldValue three(const glm::dvec3& v) { return {{v.x, v.y, v.z}, {}}; }
FieldValue one(double x) { return {{x, 0, 0}, {}}; }
FieldValue named(std::string_view name) { return {{}, name}; }

constexpr FieldInterval kUnitInterval{0.0, 1.0};
constexpr FieldInterval kLightInterval{0.0, 10.0};     // light colours may exceed 1; the widget stops at 10
constexpr FieldInterval kWorldInterval{-1000.0, 1000.0};

constexpr std::array<ShapeMinimum, 2> kStacksMinimum{{{MeshShape::sphere, 2}, {MeshShape::torus, 3}}};
constexpr std::array<ShapeMinimum, 2> kSlicesMinimum{{{MeshShape::sphere, 3}, {MeshShape::torus, 3}}};

// Defaults of one light are those of a default-constructed Light (the key
// light of the default rig); a rig's lights replace them. Built on first use,
// so that a default read during another file's static initialisation is safe.
const Light& light_defaults() {
    static const Light light{};
    return light;
}
const Model& model_defaults() {
    static const Model model{};
    return model;
}

const std::array kFields{
    Field{.path = "name", .type = FieldType::text, .help = "The preset's display name.",
          .default_value = [] { return named(""); }},
    Field{.path = "description", .type = FieldType::text,
          .help = "What the preset is, where it comes from and what to look for.",
          .default_value = [] { return named(""); }},

    Field{.path = "material.ka", .type = FieldType::rgb, .min = 0, .max = 1, .widget = kUnitInterval, .symbol = "k_a",
          .aliases = {"ka"},
          .help = "ka: coefficient of ambient reflection, per RGB channel in [0,1]; enters the ambient term La·ka.",
          .default_value = [] { return three(model_defaults().material.ka); }},
    Field{.path = "material.kd", .type = FieldType::rgb, .min = 0, .max = 1, .widget = kUnitInterval, .symbol = "k_d",
          .aliases = {"kd"},
          .help = "kd: coefficient of diffuse reflection, per RGB channel in [0,1]; enters the diffuse (Lambert) "
                  "term f_att·Ld·kd·max(N·L, 0).",
          .default_value = [] { return three(model_defaults().material.kd); }},
    Field{.path = "material.ks", .type = FieldType::rgb, .min = 0, .max = 1, .widget = kUnitInterval, .symbol = "k_s",
          .aliases = {"ks"},
          .help = "ks: coefficient of specular reflection, per RGB channel in [0,1]; enters the specular term "
                  "f_att·Ls·ks·max(R·V, 0)^n (or (N·H)^n).",
          .default_value = [] { return three(model_defaults().material.ks); }},
    Field{.path = "material.shininess", .type = FieldType::number, .min = 0, .max = 1e6, .min_exclusive = true,
          .widget = FieldInterval{1.0, 1000.0}, .symbol = "n",
          .aliases = {"shininess"},
          .help = "n: the specular (shininess) exponent of (R·V)^n or (N·H)^n; larger n, a smaller and sharper "
                  "highlight. The widget offers 1 to 1000 on a logarithmic scale.",
          .default_value = [] { return one(model_defaults().material.shininess); }},
    Field{.path = "material.emission", .type = FieldType::rgb, .min = 0, .widget = kLightInterval, .symbol = "k_e",
          .aliases = {"emission"},
          .help = "ke: the material's emission (OpenGL's GL_EMISSION), per RGB channel >= 0; added to I as it is, "
                  "unattenuated and unlit.",
          .default_value = [] { return three(model_defaults().material.emission); }},

    Field{.path = "scene.ambient", .type = FieldType::rgb, .min = 0, .widget = kLightInterval, .symbol = "L_a",
          .aliases = {"ambient"},
          .help = "La: the one global ambient light, per RGB channel >= 0; enters the ambient term La·ka.",
          .default_value = [] { return three(model_defaults().scene.ambient); }},
    Field{.path = "scene.lights", .type = FieldType::list, .min = 0, .max = kMaxLights,
          .help = "The light sources; their contributions are summed.",
          .default_value = [] { return one(double(model_defaults().scene.lights.size())); }},
    Field{.path = "scene.lights[].type", .type = FieldType::enumeration, .choices = enum_choices<LightType>,
          .help = "point: a light at a position, attenuated by f_att; directional: a light at infinity, "
                  "L = −normalize(direction), f_att = 1; spot: a point light with OpenGL's cone (spot_direction, "
                  "spot_cutoff, spot_exponent)."},
    Field{.path = "scene.lights[].position", .type = FieldType::vec3, .widget = kWorldInterval,
          .help = "The point or spot light's position; L = normalize(position − P). Right-drag in the preview moves it.",
          .default_value = [] { return three(light_defaults().position); }},
    Field{.path = "scene.lights[].direction", .type = FieldType::vec3, .nonzero = true,
          .widget = FieldInterval{-1.0, 1.0},
          .help = "The direction the light travels (not zero); L = −normalize(direction). Right-drag in the "
                  "preview turns it.",
          .default_value = [] { return three(light_defaults().direction); }},
    Field{.path = "scene.lights[].ambient", .type = FieldType::rgb, .min = 0, .widget = kLightInterval,
          .symbol = "L_a,i",
          .help = "La,i: the light's own ambient colour (OpenGL's GL_AMBIENT), >= 0; enters f_att·spot·La,i·ka "
                  "whichever way the surface faces.",
          .default_value = [] { return three(light_defaults().ambient); }},
    Field{.path = "scene.lights[].diffuse", .type = FieldType::rgb, .min = 0, .widget = kLightInterval,
          .symbol = "L_d",
          .help = "Ld: the light's diffuse colour (>= 0, may exceed 1); enters f_att·Ld·kd·max(N·L, 0).",
          .default_value = [] { return three(light_defaults().diffuse); }},
    Field{.path = "scene.lights[].specular", .type = FieldType::rgb, .min = 0, .widget = kLightInterval,
          .symbol = "L_s", .help = "Ls: the light's specular colour (>= 0, may exceed 1); enters f_att·Ls·ks·spec.",
          .default_value = [] { return three(light_defaults().specular); }},
    Field{.path = "scene.lights[].attenuation.c1", .type = FieldType::number, .min = 0,
          .widget = FieldInterval{0.0, 100.0}, .symbol = "c1",
          .help = "c1: the constant term of f_att = min(1 / (c1 + c2·d + c3·d²), 1).",
          .default_value = [] { return one(light_defaults().attenuation.c1); }},
    Field{.path = "scene.lights[].attenuation.c2", .type = FieldType::number, .min = 0,
          .widget = FieldInterval{0.0, 100.0}, .symbol = "c2", .help = "c2: the linear term of f_att, c2·d.",
          .default_value = [] { return one(light_defaults().attenuation.c2); }},
    Field{.path = "scene.lights[].attenuation.c3", .type = FieldType::number, .min = 0,
          .widget = FieldInterval{0.0, 100.0}, .symbol = "c3", .help = "c3: the quadratic term of f_att, c3·d².",
          .default_value = [] { return one(light_defaults().attenuation.c3); }},
    Field{.path = "scene.lights[].spot_direction", .type = FieldType::vec3, .nonzero = true,
          .widget = FieldInterval{-1.0, 1.0}, .symbol = "D",
          .help = "Spot lights: the cone's axis D (not zero), the direction the light points (GL_SPOT_DIRECTION).",
          .default_value = [] { return three(light_defaults().spot_direction); }},
    Field{.path = "scene.lights[].spot_cutoff", .type = FieldType::number, .min = 0, .max = 90, .min_exclusive = true,
          .also = kSpotCutoffOff, .widget = FieldInterval{1.0, 90.0}, .unit = "degrees",
          .help = "Spot lights: the cone's half angle in degrees, in (0, 90]; 180 turns the cone off (GL_SPOT_CUTOFF). "
                  "Outside the cone spot = 0.",
          .default_value = [] { return one(light_defaults().spot_cutoff); }},
    Field{.path = "scene.lights[].spot_exponent", .type = FieldType::number, .min = 0, .max = 128,
          .widget = FieldInterval{0.0, 128.0},
          .help = "Spot lights: the falloff inside the cone, spot = max(−L·D, 0)^exponent, in [0, 128] (GL_SPOT_EXPONENT).",
          .default_value = [] { return one(light_defaults().spot_exponent); }},
    Field{.path = "scene.lights[].intensity", .type = FieldType::number, .min = 0,
          .widget = FieldInterval{0.0, 100.0}, .help = "Multiplies La,i, Ld and Ls of this light, >= 0.",
          .default_value = [] { return one(light_defaults().intensity); }},
    Field{.path = "scene.lights[].enabled", .type = FieldType::boolean,
          .help = "Enabled: a disabled light contributes nothing to the sum over lights.",
          .default_value = [] { return one(light_defaults().enabled ? 1 : 0); }},

    Field{.path = "scene.camera.eye", .type = FieldType::vec3, .widget = kWorldInterval,
          .help = "The eye position (left-drag in the preview orbits it).",
          .default_value = [] { return three(model_defaults().scene.camera.eye); }},
    Field{.path = "scene.camera.target", .type = FieldType::vec3, .widget = kWorldInterval,
          .help = "The point the camera looks at; it must differ from the eye.",
          .default_value = [] { return three(model_defaults().scene.camera.target); }},
    Field{.path = "scene.camera.up", .type = FieldType::vec3, .nonzero = true,
          .help = "Which way is up on screen (not zero).",
          .default_value = [] { return three(model_defaults().scene.camera.up); }},
    Field{.path = "scene.camera.fov_y", .type = FieldType::number, .min = 0, .max = 179.9, .min_exclusive = true,
          .widget = FieldInterval{1.0, 179.0}, .unit = "degrees", .aliases = {"fov_y"},
          .help = "Vertical field of view in degrees.",
          .default_value = [] { return one(model_defaults().scene.camera.fov_y); }},

    Field{.path = "scene.mesh.shape", .type = FieldType::enumeration, .choices = enum_choices<MeshShape>,
          .aliases = {"mesh", "shape"}, .help = "The object the preview draws.",
          .default_value = [] { return named(enum_name(model_defaults().scene.mesh.shape)); }},
    Field{.path = "scene.mesh.path", .type = FieldType::text,
          .help = "Shape file: a .gltf or .glb file, relative to the preset's folder (docs/gltf.md)."},
    Field{.path = "scene.mesh.stacks", .type = FieldType::integer, .min = 1, .max = kMaxTessellation,
          .shape_minimums = kStacksMinimum, .widget = FieldInterval{1, kMaxTessellation},
          .help = "Tessellation: fewer polygons show Gouraud's artifacts.",
          .default_value = [] { return one(model_defaults().scene.mesh.stacks); }},
    Field{.path = "scene.mesh.slices", .type = FieldType::integer, .min = 1, .max = kMaxTessellation,
          .shape_minimums = kSlicesMinimum, .widget = FieldInterval{1, kMaxTessellation},
          .help = "Tessellation: fewer polygons show Gouraud's artifacts.",
          .default_value = [] { return one(model_defaults().scene.mesh.slices); }},

    Field{.path = "scene.render.width", .type = FieldType::integer, .min = 1, .max = kMaxImageSide,
          .widget = FieldInterval{16, 2048}, .unit = "pixels", .aliases = {"width"},
          .help = "Width of the rendered image in pixels.",
          .default_value = [] { return one(model_defaults().scene.render.width); }},
    Field{.path = "scene.render.height", .type = FieldType::integer, .min = 1, .max = kMaxImageSide,
          .widget = FieldInterval{16, 2048}, .unit = "pixels", .aliases = {"height"},
          .help = "Height of the rendered image in pixels.",
          .default_value = [] { return one(model_defaults().scene.render.height); }},
    Field{.path = "scene.render.background", .type = FieldType::rgb, .min = 0, .max = 1, .widget = kUnitInterval,
          .aliases = {"background"}, .help = "The colour of pixels no surface covers.",
          .default_value = [] { return three(model_defaults().scene.render.background); }},
    Field{.path = "scene.render.shading", .type = FieldType::enumeration, .choices = enum_choices<Shading>,
          .aliases = {"shading"},
          .help = "flat: one evaluation per polygon with the face normal; gouraud: the equation per vertex, "
                  "colours interpolated; phong: normals interpolated, the equation per pixel.",
          .default_value = [] { return named(enum_name(model_defaults().scene.render.shading)); }},
    Field{.path = "scene.render.specular_model", .type = FieldType::enumeration,
          .choices = enum_choices<SpecularModel>,
          .aliases = {"specular_model"},
          .help = "phong: spec = max(R·V, 0)^n with R = 2(N·L)N − L; blinn-phong: spec = max(N·H, 0)^n with "
                  "the halfway vector H = (L+V)/|L+V|.",
          .default_value = [] { return named(enum_name(model_defaults().scene.render.specular_model)); }},
    Field{.path = "scene.render.viewer", .type = FieldType::enumeration, .choices = enum_choices<Viewer>,
          .aliases = {"viewer"},
          .help = "V in the specular term: local = the unit vector from each point to the eye; infinite = one "
                  "constant direction to the camera.",
          .default_value = [] { return named(enum_name(model_defaults().scene.render.viewer)); }},
    Field{.path = "scene.render.overflow", .type = FieldType::enumeration, .choices = enum_choices<Overflow>,
          .aliases = {"overflow"},
          .help = "I may exceed 1. clamp: each channel to [0,1]; normalize: divide the whole image by its "
                  "largest channel value.",
          .default_value = [] { return named(enum_name(model_defaults().scene.render.overflow)); }},
    Field{.path = "scene.render.perspective_correct", .type = FieldType::boolean,
          .aliases = {"perspective_correct"},
          .help = "Interpolate with 1/w weights; off: in screen space, showing perspective distortion.",
          .default_value = [] { return one(model_defaults().scene.render.perspective_correct ? 1 : 0); }},
    Field{.path = "scene.render.attenuation_limit", .type = FieldType::boolean, .aliases = {"attenuation_limit"},
          .help = "true: f_att = min(1 / (c1 + c2·d + c3·d²), 1); false: OpenGL's uncapped 1 / (c1 + c2·d + c3·d²).",
          .default_value = [] { return one(model_defaults().scene.render.attenuation_limit ? 1 : 0); }},
    Field{.path = "scene.render.two_sided", .type = FieldType::boolean, .aliases = {"two_sided"},
          .help = "Two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE): back faces are drawn and lit with the normal "
                  "flipped; off, they are culled.",
          .default_value = [] { return one(model_defaults().scene.render.two_sided ? 1 : 0); }},
    Field{.path = "scene.render.color_space", .type = FieldType::enumeration, .choices = enum_choices<ColorSpace>,
          .aliases = {"color_space"},
          .help = "What I is. classic: display values, written straight out as fixed-function OpenGL did; "
                  "linear: linear light, sRGB-encoded for 8-bit and 16-bit images and the preview after the "
                  "overflow step (EXR and HDR keep it linear).",
          .default_value = [] { return named(enum_name(model_defaults().scene.render.color_space)); }},
};

// Integral bounds without a fraction ("1000000", not "1e+06").
std::string bound_text(double x) {
    if (std::floor(x) == x && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, end);
}

// "scene.lights[3].position" -> "scene.lights[].position".
std::string without_indices(std::string_view path) {
    std::string out;
    for (std::size_t i = 0; i < path.size(); ++i) {
        out += path[i];
        if (path[i] == '[') {
            while (i + 1 < path.size() && path[i + 1] != ']') ++i;
        }
    }
    return out;
}

}  // namespace

std::span<const Field> preset_fields() { return kFields; }

const Field* find_preset_field(std::string_view path) {
    const std::string key = without_indices(path);
    for (const Field& f : kFields)
        if (f.path == key) return &f;
    return nullptr;
}

const Field* find_field_alias(std::string_view alias) {
    for (const Field& f : kFields)
        for (std::string_view a : f.aliases)
            if (!a.empty() && a == alias) return &f;
    return nullptr;
}

const Field& preset_field(std::string_view path) {
    if (const Field* f = find_preset_field(path)) return *f;
    throw std::out_of_range("no preset field " + std::string(path));
}

std::string field_range_text(const Field& field) {
    if (field.also) {
        Field plain = field;
        plain.also.reset();
        return field_range_text(plain) + " or " + bound_text(*field.also);
    }
    const std::string lo = bound_text(field.min), hi = bound_text(field.max);
    if (field.type == FieldType::integer) return "in [" + lo + ", " + hi + "]";
    if (field.min == -kUnbounded && field.max == kUnbounded) return "(finite)";
    if (field.max == kUnbounded) return (field.min_exclusive ? "> " : ">= ") + lo;
    // A colour's channels are written without a space, as docs/model.md writes them.
    if (field.type == FieldType::rgb) return "in [" + lo + "," + hi + "]";
    return std::string("in ") + (field.min_exclusive ? "(" : "[") + lo + ", " + hi + "]";
}

bool field_accepts(const Field& field, double x) {
    if (field.also && x == *field.also) return true;
    if (!std::isfinite(x) || x < field.min || x > field.max) return false;
    return !(field.min_exclusive && x == field.min);
}

int field_min_for(const Field& field, MeshShape shape) {
    for (const ShapeMinimum& m : field.shape_minimums)
        if (m.shape == shape) return m.min;
    return static_cast<int>(field.min);
}

FieldInterval widget_interval(const Field& field, MeshShape shape) {
    FieldInterval range = field.widget.value_or(FieldInterval{field.min, field.max});
    if (field.type == FieldType::integer) range.min = std::max(range.min, double(field_min_for(field, shape)));
    return range;
}

}  // namespace shadelab
