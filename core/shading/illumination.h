// The illumination model of docs/model.md, per RGB channel:
//
//   I = ke + La ka + sum over lights of f_att spot [ La,i ka + Ld kd max(N.L, 0) + Ls ks spec ]
//
// with spec = max(R.V, 0)^n (Phong) or max(N.H, 0)^n (Blinn-Phong), and
// spec = 0 wherever N.L <= 0. ke (emission), La,i (a light's own ambient) and spot
// (a spot light's cone) are OpenGL's terms; with their defaults (0, 0, and no spot
// light) the equation is the seed's. Each term is computed on its own (LightTerms),
// so that it can be shown alone. Pure functions over prepared, single-precision
// data; the renderer, the pixel inspector and the tests all call these.
#pragma once

#include "core/model/model.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cfloat>
#include <cmath>
#include <vector>

namespace shadelab {

// Below, glm::vec3 (single precision, for the renderer's inner loops) is distinct from
// the model's Vec3 (glm::dvec3, core/model/model.h): the model is edited in double
// precision, and prepare_shading converts it once per frame.

// Whether a vector whose squared length is len2 has a direction: len2 positive, finite and
// clear of the denormals, where the squares have lost their precision and 1/sqrt(len2)
// would give a vector far from unit length. The scalar code (normalize_or) and the batch
// (illumination_batch.cpp) share this one test.
inline constexpr float kMinLength2 = 1e-30f;
inline bool has_direction(float len2) { return (len2 > kMinLength2) & (len2 <= FLT_MAX); }

// v / |v|, or `fallback` where v has no direction (has_direction).
inline glm::vec3 normalize_or(glm::vec3 v, glm::vec3 fallback) {
    const float len2 = glm::dot(v, v);
    if (!has_direction(len2)) return fallback;
    return v / std::sqrt(len2);
}

// One light, with everything that does not depend on the shaded point hoisted.
struct ShadingLight {
    LightType type = LightType::point;
    glm::vec3 position{0.0f};  // point lights
    glm::vec3 to_light{0.0f};  // directional lights: L = -normalize(direction)
    glm::vec3 ambient{0.0f};   // intensity * La,i * ka: the light's ambient term's constant factor
    glm::vec3 diffuse{0.0f};   // intensity * Ld * kd: the diffuse term's constant factor
    glm::vec3 specular{0.0f};  // intensity * Ls * ks: the specular term's constant factor
    float c1 = 1.0f, c2 = 0.0f, c3 = 0.0f;
    // Spot lights with a cone (cutoff != 180): the unit axis D, cos(cutoff) (at least 0)
    // and the exponent. Other lights have spotted = false and spot = 1.
    bool spotted = false;
    glm::vec3 spot_axis{0.0f, 0.0f, -1.0f};
    float spot_cos_cutoff = -1.0f;
    float spot_exponent = 0.0f;
    // True when a point or spot light needs more than the seed's terms at each point (a
    // cone, or an ambient of its own): the batch's slower loop, chosen once per light.
    bool extended = false;
};

// Everything the illumination equation needs that is constant over a frame.
struct ShadingContext {
    glm::vec3 ambient{0.0f};    // La * ka: the ambient term
    glm::vec3 emission{0.0f};   // ke: the emission term
    // ke + La ka + every directional light's La,i ka (f_att = spot = 1 for them): what
    // the batch starts each point with.
    glm::vec3 constant{0.0f};
    // f_att = 1 / denominator where denominator > this, else 1: 1 caps f_att at 1
    // (scene.render.attenuation_limit), 0 leaves OpenGL's uncapped 1 / (...).
    float attenuation_threshold = 1.0f;
    bool two_sided = false;     // back faces lit with the normal flipped (the shading policies flip it)
    float shininess = 1.0f;
    SpecularModel specular_model = SpecularModel::phong;
    Viewer viewer = Viewer::local;
    glm::vec3 eye{0.0f};        // local viewer: V = normalize(eye - P)
    glm::vec3 to_viewer{0.0f};  // infinite viewer: the constant V
    std::vector<ShadingLight> lights;  // enabled lights only
};

ShadingContext prepare_shading(const Material& material, const Scene& scene);
// The same into an existing context, reusing its storage (no allocation once it has held as many lights).
void prepare_shading(const Material& material, const Scene& scene, ShadingContext& ctx);

// f_att = min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1.
float attenuation(float c1, float c2, float c3, float d);
// The same, or without the cap (limit false): 1 / (c1 + c2 d + c3 d^2), a zero denominator giving 1.
float attenuation(float c1, float c2, float c3, float d, bool limit);

// OpenGL's spot factor for unit L (to the light) and unit axis D: max(-L.D, 0)^exponent
// inside the cone (-L.D >= cos_cutoff), 0 outside.
float spot_factor(glm::vec3 l, glm::vec3 axis, float cos_cutoff, float exponent);

// The law of reflection: R = 2 (N.L) N - L, for unit N and L pointing to the light.
inline glm::vec3 reflect(glm::vec3 n, glm::vec3 l) { return 2.0f * glm::dot(n, l) * n - l; }

// The halfway vector H = (L + V) / |L + V|; zero when L = -V (no halfway exists).
glm::vec3 halfway(glm::vec3 l, glm::vec3 v);

// max(R.V, 0)^n and max(N.H, 0)^n; both 0 when N.L <= 0 (the light is behind the surface).
float specular_phong(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess);
float specular_blinn_phong(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess);

// What one light does at one point: the bracket of docs/model.md's equation, and every quantity in it.
struct LightTerms {
    glm::vec3 l{0.0f};         // unit vector to the light
    glm::vec3 r_or_h{0.0f};    // the reflection vector R (Phong) or the halfway vector H (Blinn-Phong)
    float n_dot_l = 0.0f;      // cos(theta), unclamped
    float spec_cos = 0.0f;     // R.V or N.H, unclamped
    float distance = 0.0f;     // point and spot lights: d_L; directional lights: 0
    float f_att = 1.0f;
    float spot = 1.0f;         // the spot factor; 1 for lights without a cone
    glm::vec3 ambient{0.0f};   // f_att spot La,i ka
    glm::vec3 diffuse{0.0f};   // f_att spot Ld kd max(N.L, 0)
    glm::vec3 specular{0.0f};  // f_att spot Ls ks spec
};

// The unit direction from P to the viewer.
glm::vec3 view_direction(const ShadingContext& ctx, glm::vec3 p);

LightTerms light_terms(const ShadingContext& ctx, const ShadingLight& light, glm::vec3 p, glm::vec3 n, glm::vec3 v);

// The whole equation at point P with unit normal N: linear radiance, unclamped.
glm::vec3 illuminate(const ShadingContext& ctx, glm::vec3 p, glm::vec3 n);

}  // namespace shadelab
