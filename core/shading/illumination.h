// The seed's illumination model (illumination-and-shading.md), per RGB channel:
//
//   I = La ka + sum over lights of f_att [ Ld kd max(N.L, 0) + Ls ks spec ]
//
// with spec = max(R.V, 0)^n (Phong) or max(N.H, 0)^n (Blinn-Phong), and
// spec = 0 wherever N.L <= 0. Pure functions over prepared, single-precision
// data; the renderer, the pixel inspector and the tests all call these.
#pragma once

#include "core/model/model.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace shadelab {

using vec3 = glm::vec3;  // single precision, for the renderer's inner loops

// One light, with everything that does not depend on the shaded point hoisted.
struct ShadingLight {
    LightType type = LightType::point;
    vec3 position{0.0f};  // point lights
    vec3 to_light{0.0f};  // directional lights: L = -normalize(direction)
    vec3 diffuse{0.0f};   // intensity * Ld * kd: the diffuse term's constant factor
    vec3 specular{0.0f};  // intensity * Ls * ks: the specular term's constant factor
    float c1 = 1.0f, c2 = 0.0f, c3 = 0.0f;
};

// Everything the illumination equation needs that is constant over a frame.
struct ShadingContext {
    vec3 ambient{0.0f};  // La * ka: the ambient term
    float shininess = 1.0f;
    SpecularModel specular_model = SpecularModel::phong;
    Viewer viewer = Viewer::local;
    vec3 eye{0.0f};       // local viewer: V = normalize(eye - P)
    vec3 to_viewer{0.0f}; // infinite viewer: the constant V
    std::vector<ShadingLight> lights;  // enabled lights only
};

ShadingContext prepare_shading(const Material& material, const Scene& scene);
// The same into an existing context, reusing its storage (no allocation once it has held as many lights).
void prepare_shading(const Material& material, const Scene& scene, ShadingContext& ctx);

// f_att = min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1.
float attenuation(float c1, float c2, float c3, float d);

// The law of reflection: R = 2 (N.L) N - L, for unit N and L pointing to the light.
inline vec3 reflect(vec3 n, vec3 l) { return 2.0f * glm::dot(n, l) * n - l; }

// The halfway vector H = (L + V) / |L + V|; zero when L = -V (no halfway exists).
vec3 halfway(vec3 l, vec3 v);

// max(R.V, 0)^n and max(N.H, 0)^n; both 0 when N.L <= 0 (the light is behind the surface).
float specular_phong(vec3 n, vec3 l, vec3 v, float shininess);
float specular_blinn_phong(vec3 n, vec3 l, vec3 v, float shininess);

// What one light does at one point: the seed's bracket, and every quantity in it.
struct LightTerms {
    vec3 l{0.0f};          // unit vector to the light
    vec3 r_or_h{0.0f};     // the reflection vector R (Phong) or the halfway vector H (Blinn-Phong)
    float n_dot_l = 0.0f;  // cos(theta), unclamped
    float spec_cos = 0.0f; // R.V or N.H, unclamped
    float distance = 0.0f; // point lights: d_L; directional lights: 0
    float f_att = 1.0f;
    vec3 diffuse{0.0f};    // f_att Ld kd max(N.L, 0)
    vec3 specular{0.0f};   // f_att Ls ks spec
};

// The unit direction from P to the viewer.
vec3 view_direction(const ShadingContext& ctx, vec3 p);

LightTerms light_terms(const ShadingContext& ctx, const ShadingLight& light, vec3 p, vec3 n, vec3 v);

// The whole equation at point P with unit normal N: linear radiance, unclamped.
vec3 illuminate(const ShadingContext& ctx, vec3 p, vec3 n);

}  // namespace shadelab
