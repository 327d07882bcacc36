// The renderer's fast path for the illumination equation: the same equation as
// illuminate() (core/shading/illumination.h), evaluated for a batch of points at once.
//
// The batch is structure-of-arrays and the loops run over points with the light
// outermost, so that every light's constants are hoisted and the compiler
// vectorises the point loop (SSE2 by default, AVX2+FMA or AVX-512 chosen at run
// time by the CPU, see illumination_batch.cpp). The specular power is fast_pow
// (core/shading/fast_pow.h), and the specular cosines come from N.V (once per point) and
// each light's N.L and L.V by the identities R.V = 2 (N.L)(N.V) - L.V and
// |L + V|^2 = 2 + 2 L.V, rather than from R and H themselves; everything else is the
// scalar code's arithmetic. A batch agrees with illuminate() within 2e-5 relative,
// 1.4e-5 at worst over random lights, points and shininess, where a high shininess
// magnifies the cosines' rounding (tests/core/illumination_batch_test.cpp).
#pragma once

#include "core/shading/illumination.h"

#include <cstdint>

namespace shadelab {

struct ShadingBatch {
    static constexpr int kCapacity = 256;
    int count = 0;  // points in use, at most kCapacity
    // Inputs: the shaded point P, and its normal N: any non-zero finite vector, renormalised here.
    alignas(64) float px[kCapacity], py[kCapacity], pz[kCapacity];
    alignas(64) float nx[kCapacity], ny[kCapacity], nz[kCapacity];
    // Output: I, linear radiance, unclamped.
    alignas(64) float r[kCapacity], g[kCapacity], b[kCapacity];

    void push(const glm::vec3& p, const glm::vec3& n) {
        px[count] = p.x, py[count] = p.y, pz[count] = p.z;
        nx[count] = n.x, ny[count] = n.y, nz[count] = n.z;
        ++count;
    }
    glm::vec3 radiance(int i) const { return {r[i], g[i], b[i]}; }
};

// I = ke + La ka + sum of f_att spot [ La,i ka + Ld kd max(N.L, 0) + Ls ks spec ] at each point of the batch.
void illuminate_batch(const ShadingContext& ctx, ShadingBatch& batch);

}  // namespace shadelab
