// glTF's BRDF (core/shading/ggx.h) against values worked out by hand from the
// specification's formulas (Appendix B).
#include "core/shading/ggx.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

TEST(Ggx, TermsAtNormalIncidence) {
    // alpha 0.5: D(1) = alpha^2 / (pi alpha^4) = 4 / pi; V = 0.5 / (1 + 1) = 0.25; F = F0.
    EXPECT_NEAR(ggx_distribution(1.0, 0.5), 4.0 / M_PI, 1e-15);
    EXPECT_NEAR(smith_ggx_visibility(1.0, 1.0, 0.5), 0.25, 1e-15);
    EXPECT_DOUBLE_EQ(fresnel_schlick(0.04, 1.0, 1.0), 0.04);
    EXPECT_DOUBLE_EQ(fresnel_schlick(0.04, 1.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(fresnel_schlick(0.04, 0.5, 0.5), 0.04 + 0.46 / 32);  // (1 - 0.5)^5 = 1/32
}

TEST(Ggx, DielectricAndMetalHeadOn) {
    const Vec3 n(0, 0, 1);
    GgxMaterial m;
    m.base = {0.5, 0.5, 0.5};
    m.metallic = 0.0;
    m.roughness = 1.0 / std::sqrt(2.0);  // alpha 0.5
    // Irradiance pi: specular 0.04 (4/pi) 0.25 pi = 0.04, diffuse (1 - 0.04) 0.5 = 0.48.
    const Color dielectric = ggx_radiance(m, n, n, n, Color(M_PI));
    EXPECT_NEAR(dielectric.r, 0.52, 1e-14);
    // specularColorFactor 0.5 and specularFactor 0.5: F0 = 0.04 * 0.5 * 0.5 = 0.01.
    m.specular_color = Color(0.5);
    m.specular = 0.5;
    EXPECT_NEAR(ggx_radiance(m, n, n, n, Color(M_PI)).g, 0.01 + 0.99 * 0.5, 1e-14);
    // A metal: F = base = 0.9, no diffuse.
    m.metallic = 1.0;
    m.base = {0.9, 0.9, 0.9};
    EXPECT_NEAR(ggx_radiance(m, n, n, n, Color(M_PI)).b, 0.9, 1e-14);
}

TEST(Ggx, LightAtSixtyDegrees) {
    // N = z, V = N, L 60 degrees off: N.L = 0.5, H 30 degrees off, N.H = V.H = cos 30.
    // alpha 0.25: D = 0.0625 / (pi (0.75 (0.0625 - 1) + 1)^2) = 0.2257266783,
    // V = 0.5 / (0.5 sqrt(0.9375 + 0.0625) + sqrt(0.25 * 0.9375 + 0.0625)) = 0.4785319247,
    // F = 0.04 + 0.96 (1 - cos 30)^5 = 0.0400414365.
    const double c30 = std::cos(M_PI / 6);
    EXPECT_NEAR(ggx_distribution(c30, 0.25), 0.2257266783, 1e-10);
    EXPECT_NEAR(smith_ggx_visibility(0.5, 1.0, 0.25), 0.4785319247, 1e-10);
    EXPECT_NEAR(fresnel_schlick(0.04, 1.0, c30), 0.0400414365, 1e-10);
    GgxMaterial m;
    m.base = {0.5, 0.5, 0.5};
    m.metallic = 0.0;
    m.roughness = 0.5;
    // ((1 - F) 0.5 / pi + F V D) pi 0.5 = 0.2467836063.
    const Color c = ggx_radiance(m, {0, 0, 1}, {std::sin(M_PI / 3), 0, 0.5}, {0, 0, 1}, Color(M_PI));
    EXPECT_NEAR(c.r, 0.2467836063, 1e-9);
    // Behind the surface, nothing.
    EXPECT_EQ(ggx_radiance(m, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}, Color(M_PI)), Color(0.0));
}

}  // namespace
}  // namespace shadelab
