#include "core/shading/illumination.h"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

namespace shadelab {

namespace {
glm::vec3 to_float(const glm::dvec3& v) { return glm::vec3(v); }
}  // namespace

ShadingContext prepare_shading(const Material& material, const Scene& scene) {
    ShadingContext ctx;
    prepare_shading(material, scene, ctx);
    return ctx;
}

void prepare_shading(const Material& material, const Scene& scene, ShadingContext& ctx) {
    // Ambient reflection: I = La ka.
    ctx.ambient = to_float(scene.ambient * material.ka);
    // Emission: I = ke, unattenuated.
    ctx.emission = to_float(material.emission);
    ctx.constant = ctx.ambient + ctx.emission;
    ctx.attenuation_threshold = scene.render.attenuation_limit ? 1.0f : 0.0f;
    ctx.two_sided = scene.render.two_sided;
    ctx.shininess = static_cast<float>(material.shininess);
    ctx.specular_model = scene.render.specular_model;
    ctx.viewer = scene.render.viewer;
    ctx.eye = to_float(scene.camera.eye);
    ctx.to_viewer = normalize_or(to_float(scene.camera.eye - scene.camera.target), glm::vec3(0, 0, 1));
    ctx.lights.clear();
    for (const Light& light : scene.lights) {
        if (!light.enabled) continue;
        ShadingLight s;
        s.type = light.type;
        s.position = to_float(light.position);
        // A directional light travels along `direction`; L points the other way.
        s.to_light = normalize_or(-to_float(light.direction), glm::vec3(0, 1, 0));
        s.ambient = to_float(light.intensity * light.ambient * material.ka);
        s.diffuse = to_float(light.intensity * light.diffuse * material.kd);
        s.specular = to_float(light.intensity * light.specular * material.ks);
        s.c1 = static_cast<float>(light.attenuation.c1);
        s.c2 = static_cast<float>(light.attenuation.c2);
        s.c3 = static_cast<float>(light.attenuation.c3);
        if (light.type == LightType::spot && light.spot_cutoff != kSpotCutoffOff) {
            s.spotted = true;
            s.spot_axis = normalize_or(to_float(light.spot_direction), glm::vec3(0, 0, -1));
            // As OpenGL: a cutoff of 90 degrees is the half space -L.D >= 0 exactly.
            s.spot_cos_cutoff = std::max(0.0f, static_cast<float>(std::cos(glm::radians(light.spot_cutoff))));
            s.spot_exponent = static_cast<float>(light.spot_exponent);
        }
        const bool has_ambient = s.ambient != glm::vec3(0.0f);
        // A directional light's ambient La,i ka is the same at every point (f_att = spot = 1).
        if (light.type == LightType::directional) ctx.constant += s.ambient;
        s.extended = light.type != LightType::directional && (s.spotted || has_ambient);
        ctx.lights.push_back(s);
    }
}

float attenuation(float c1, float c2, float c3, float d) {
    // f_att = min(1 / (c1 + c2 d + c3 d^2), 1)
    const float denominator = c1 + c2 * d + c3 * d * d;
    if (!(denominator > 1.0f)) return 1.0f;  // also covers c1 = c2 = c3 = 0 (1/0 = inf, min(inf, 1) = 1)
    return 1.0f / denominator;
}

float attenuation(float c1, float c2, float c3, float d, bool limit) {
    if (limit) return attenuation(c1, c2, c3, d);
    // f_att = 1 / (c1 + c2 d + c3 d^2), uncapped as in OpenGL
    const float denominator = c1 + c2 * d + c3 * d * d;
    return denominator > 0.0f ? 1.0f / denominator : 1.0f;
}

float spot_factor(glm::vec3 l, glm::vec3 axis, float cos_cutoff, float exponent) {
    // spot = max(-L.D, 0)^exponent inside the cone, 0 outside
    const float cos_angle = -glm::dot(l, axis);
    if (cos_angle < cos_cutoff) return 0.0f;
    return std::pow(std::max(cos_angle, 0.0f), exponent);
}

glm::vec3 halfway(glm::vec3 l, glm::vec3 v) {
    // H = (L + V) / |L + V|
    return normalize_or(l + v, glm::vec3(0.0f));
}

float specular_phong(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess) {
    if (glm::dot(n, l) <= 0.0f) return 0.0f;
    // (R.V)^n with R = 2 (N.L) N - L
    const float r_dot_v = glm::dot(reflect(n, l), v);
    return r_dot_v > 0.0f ? std::pow(r_dot_v, shininess) : 0.0f;
}

float specular_blinn_phong(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess) {
    if (glm::dot(n, l) <= 0.0f) return 0.0f;
    // (N.H)^n with H = (L + V) / |L + V|
    const float n_dot_h = glm::dot(n, halfway(l, v));
    return n_dot_h > 0.0f ? std::pow(n_dot_h, shininess) : 0.0f;
}

glm::vec3 view_direction(const ShadingContext& ctx, glm::vec3 p) {
    if (ctx.viewer == Viewer::infinite) return ctx.to_viewer;
    return normalize_or(ctx.eye - p, ctx.to_viewer);
}

LightTerms light_terms(const ShadingContext& ctx, const ShadingLight& light, glm::vec3 p, glm::vec3 n, glm::vec3 v) {
    LightTerms t;
    if (light.type == LightType::directional) {
        t.l = light.to_light;
    } else {
        const glm::vec3 to_light = light.position - p;
        t.distance = glm::length(to_light);
        // A light exactly at the shaded point has no direction: it lights the surface head-on.
        t.l = normalize_or(to_light, n);
        t.f_att = attenuation(light.c1, light.c2, light.c3, t.distance, ctx.attenuation_threshold > 0.0f);
        if (light.spotted) t.spot = spot_factor(t.l, light.spot_axis, light.spot_cos_cutoff, light.spot_exponent);
    }
    // A light's own ambient: f_att spot La,i ka, whichever way the surface faces.
    const float scale = t.f_att * t.spot;
    t.ambient = scale * light.ambient;
    t.n_dot_l = glm::dot(n, t.l);
    if (ctx.specular_model == SpecularModel::phong) {
        t.r_or_h = reflect(n, t.l);
        t.spec_cos = glm::dot(t.r_or_h, v);
    } else {
        t.r_or_h = halfway(t.l, v);
        t.spec_cos = glm::dot(n, t.r_or_h);
    }
    if (t.n_dot_l <= 0.0f) return t;  // the light is behind the surface: no diffuse, no specular
    // Lambert: Ld kd (N.L)
    t.diffuse = scale * t.n_dot_l * light.diffuse;
    // Ls ks (R.V)^n or Ls ks (N.H)^n
    if (t.spec_cos > 0.0f) t.specular = scale * std::pow(t.spec_cos, ctx.shininess) * light.specular;
    return t;
}

glm::vec3 illuminate(const ShadingContext& ctx, glm::vec3 p, glm::vec3 n) {
    const glm::vec3 v = view_direction(ctx, p);
    // I = ke + La ka + sum of f_att spot [ La,i ka + Ld kd (N.L) + Ls ks spec ]
    glm::vec3 radiance = ctx.ambient + ctx.emission;
    for (const ShadingLight& light : ctx.lights) {
        const LightTerms t = light_terms(ctx, light, p, n, v);
        radiance += t.ambient + t.diffuse + t.specular;
    }
    return radiance;
}

}  // namespace shadelab
