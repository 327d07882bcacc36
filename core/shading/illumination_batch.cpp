#include "core/shading/illumination_batch.h"

#include "core/shading/fast_pow.h"
#include "core/shading/multiversion.h"

#include <cmath>

namespace shadelab {

namespace {

// Adds one light's f_att spot [ La,i ka + Ld kd max(N.L, 0) + Ls ks spec ] to every point.
// Normals are unit, V is the unit direction to the viewer at each point. kExtended (point
// and spot lights only) adds the spot factor and the light's own ambient; without it
// they are spot = 1 and La,i = 0, and the loop is the seed's equation alone.
template <bool kPoint, bool kPhong, bool kExtended>
[[gnu::always_inline]] inline void add_light(const ShadingLight& light, float shininess, float threshold, ShadingBatch& b,
                                             const float* vx, const float* vy, const float* vz, const float* n_dot_v) {
    // Per-light constants, hoisted out of the point loop.
    const float lpx = light.position.x, lpy = light.position.y, lpz = light.position.z;
    const float dlx = light.to_light.x, dly = light.to_light.y, dlz = light.to_light.z;
    const float c1 = light.c1, c2 = light.c2, c3 = light.c3;
    const float dr = light.diffuse.r, dg = light.diffuse.g, db = light.diffuse.b;
    const float sr = light.specular.r, sg = light.specular.g, sb = light.specular.b;
    const float ar = light.ambient.r, ag = light.ambient.g, ab = light.ambient.b;
    const float axis_x = light.spot_axis.x, axis_y = light.spot_axis.y, axis_z = light.spot_axis.z;
    const float cos_cutoff = light.spotted ? light.spot_cos_cutoff : -2.0f, exponent = light.spot_exponent;
    const bool spotted = light.spotted;
    const int count = b.count;
#pragma omp simd
    for (int i = 0; i < count; ++i) {
        const float nx = b.nx[i], ny = b.ny[i], nz = b.nz[i];
        float lx = dlx, ly = dly, lz = dlz, f_att = 1.0f;
        if constexpr (kPoint) {
            const float tx = lpx - b.px[i], ty = lpy - b.py[i], tz = lpz - b.pz[i];
            const float d2 = tx * tx + ty * ty + tz * tz;
            const float d = std::sqrt(d2), inv_d = 1.0f / d;
            // A light exactly at the point has no direction: it lights the surface head-on (L = N).
            const bool directed = has_direction(d2);
            lx = directed ? tx * inv_d : nx;
            ly = directed ? ty * inv_d : ny;
            lz = directed ? tz * inv_d : nz;
            // f_att = min(1 / (c1 + c2 d + c3 d^2), 1), or uncapped with threshold 0; a zero
            // denominator gives 1.
            const float denominator = c1 + (c2 + c3 * d) * d;
            f_att = denominator > threshold ? 1.0f / denominator : 1.0f;
        }
        if constexpr (kExtended) {
            // spot = max(-L.D, 0)^exponent inside the cone (-L.D >= cos(cutoff)), 0 outside;
            // fast_pow wants x > 0, and 0^exponent is 1 for exponent 0, else 0.
            const float cos_angle = -(lx * axis_x + ly * axis_y + lz * axis_z);
            const float positive = cos_angle > 0.0f ? cos_angle : 1.0f;
            const float cone = cos_angle > 0.0f ? fast_pow(positive, exponent) : (exponent == 0.0f ? 1.0f : 0.0f);
            const float spot = spotted ? (cos_angle >= cos_cutoff ? cone : 0.0f) : 1.0f;
            f_att *= spot;
            // The light's own ambient f_att spot La,i ka, whichever way the surface faces.
            b.r[i] += f_att * ar;
            b.g[i] += f_att * ag;
            b.b[i] += f_att * ab;
        }
        const float n_dot_l = nx * lx + ny * ly + nz * lz;
        float spec_cos;
        // L.V: with N.V (the same for every light) it gives both specular cosines.
        const float l_dot_v = lx * vx[i] + ly * vy[i] + lz * vz[i];
        if constexpr (kPhong) {
            // R.V with R = 2 (N.L) N - L: R.V = 2 (N.L) (N.V) - L.V
            spec_cos = 2.0f * n_dot_l * n_dot_v[i] - l_dot_v;
        } else {
            // N.H with H = (L + V) / |L + V|, the zero vector when L = -V:
            // N.H = (N.L + N.V) / |L + V|, and |L + V|^2 = 2 + 2 L.V for unit L and V.
            const float h2 = 2.0f + 2.0f * l_dot_v;
            spec_cos = has_direction(h2) ? (n_dot_l + n_dot_v[i]) / std::sqrt(h2) : 0.0f;
        }
        // No diffuse and no specular where N.L <= 0; spec = max(cos, 0)^n.
        const bool lit = n_dot_l > 0.0f;
        const float diffuse = lit ? f_att * n_dot_l : 0.0f;
        const float power = fast_pow(spec_cos, shininess);
        const float specular = (lit & (spec_cos > 0.0f)) ? f_att * power : 0.0f;
        b.r[i] += diffuse * dr + specular * sr;
        b.g[i] += diffuse * dg + specular * sg;
        b.b[i] += diffuse * db + specular * sb;
    }
}

template <bool kPhong>
[[gnu::always_inline]] inline void add_lights(const ShadingContext& ctx, ShadingBatch& b, const float* vx,
                                              const float* vy, const float* vz, const float* n_dot_v) {
    const float threshold = ctx.attenuation_threshold;
    // One branch per light and batch: the seed's lights never pay for the OpenGL terms.
    for (const ShadingLight& light : ctx.lights) {
        if (light.type == LightType::directional)
            add_light<false, kPhong, false>(light, ctx.shininess, threshold, b, vx, vy, vz, n_dot_v);
        else if (light.extended)
            add_light<true, kPhong, true>(light, ctx.shininess, threshold, b, vx, vy, vz, n_dot_v);
        else
            add_light<true, kPhong, false>(light, ctx.shininess, threshold, b, vx, vy, vz, n_dot_v);
    }
}

}  // namespace

// Compiled for three instruction sets, chosen at run time (core/shading/multiversion.h).
SHADELAB_MULTIVERSIONED
void illuminate_batch(const ShadingContext& ctx, ShadingBatch& b) {
    constexpr int kCapacity = ShadingBatch::kCapacity;
    alignas(64) float vx[kCapacity], vy[kCapacity], vz[kCapacity], n_dot_v[kCapacity];
    const int count = b.count;
    const float ex = ctx.eye.x, ey = ctx.eye.y, ez = ctx.eye.z;
    const float ix = ctx.to_viewer.x, iy = ctx.to_viewer.y, iz = ctx.to_viewer.z;
    const bool local = ctx.viewer == Viewer::local;
    const float ar = ctx.constant.r, ag = ctx.constant.g, ab = ctx.constant.b;
#pragma omp simd
    for (int i = 0; i < count; ++i) {
        // Renormalise N.
        const float nx = b.nx[i], ny = b.ny[i], nz = b.nz[i];
        const float inv_n = 1.0f / std::sqrt(nx * nx + ny * ny + nz * nz);
        b.nx[i] = nx * inv_n, b.ny[i] = ny * inv_n, b.nz[i] = nz * inv_n;
        // V = normalize(eye - P) for a local viewer, else the constant direction to the camera.
        const float tx = ex - b.px[i], ty = ey - b.py[i], tz = ez - b.pz[i];
        const float t2 = tx * tx + ty * ty + tz * tz;
        const float inv_t = 1.0f / std::sqrt(t2);
        const bool toward_eye = local & has_direction(t2);
        vx[i] = toward_eye ? tx * inv_t : ix;
        vy[i] = toward_eye ? ty * inv_t : iy;
        vz[i] = toward_eye ? tz * inv_t : iz;
        n_dot_v[i] = b.nx[i] * vx[i] + b.ny[i] * vy[i] + b.nz[i] * vz[i];
        // The terms that do not depend on the point: ke + La ka (+ directional lights' La,i ka).
        b.r[i] = ar, b.g[i] = ag, b.b[i] = ab;
    }
    if (ctx.specular_model == SpecularModel::phong)
        add_lights<true>(ctx, b, vx, vy, vz, n_dot_v);
    else
        add_lights<false>(ctx, b, vx, vy, vz, n_dot_v);
}

}  // namespace shadelab
