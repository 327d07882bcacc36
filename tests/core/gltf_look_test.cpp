// The Export panel's two looks (core/formats/gltf_look.h), against values worked out by
// hand for the pixel that faces the viewer (N = V = +z), where the light (3, 3, 4)/sqrt(34)
// is at N.L = 4/sqrt(34) = 0.68599 and its mirror direction misses V (R.V = -1/17).
#include "core/formats/gltf_look.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

TEST(GltfLook, SrgbEncoding) {
    EXPECT_NEAR(srgb_encode(0.5), 0.7353569831, 1e-9);  // 1.055 0.5^(1/2.4) - 0.055
    EXPECT_NEAR(srgb_encode(0.002), 0.02584, 1e-12);    // 12.92 x
    EXPECT_NEAR(srgb_encode(2.0), 1.0, 1e-15);  // clamped to 1 first
    EXPECT_EQ(srgb_encode(-1.0), 0.0);
}

TEST(GltfLook, TheFacingPixelOfGold) {
    const Material gold;  // kd.r 0.75164, ks.r 0.628281, n 51.2
    const LookPreview look = gltf_look_preview(gold, SpecularModel::phong, 1);
    ASSERT_EQ(look.size, 1);
    ASSERT_TRUE(look.covered[0]);
    // Phong: kd N.L = 0.75164 * 0.68599 = 0.515621, no specular: sRGB 0.745553.
    EXPECT_NEAR(look.phong[0].r, 0.7455530809, 1e-6);
    // glTF: H halfway between L and V, N.H = V.H = 0.918150; roughness (2/206.8)^(1/4), alpha^2 = 2/206.8;
    // F0 = 0.628281 * 8/206.8; ((1 - F) kd / pi + F V D) pi N.L = 0.505236: sRGB 0.738795.
    EXPECT_NEAR(look.gltf[0].r, 0.7387949202, 1e-6);
}

TEST(GltfLook, OutsideTheSphereIsBlack) {
    const LookPreview look = gltf_look_preview(Material{}, SpecularModel::phong, 8);
    ASSERT_EQ(look.phong.size(), 64u);
    EXPECT_FALSE(look.covered[0]);  // the top-left corner
    EXPECT_EQ(look.gltf[0], Color(0.0));
    EXPECT_TRUE(look.covered[3 * 8 + 3]);
}

}  // namespace
}  // namespace shadelab
