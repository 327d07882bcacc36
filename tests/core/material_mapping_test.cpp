// The Phong <-> glTF mapping of docs/gltf.md, against values worked out by hand.
#include "core/formats/material_mapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
    for (const std::string& w : warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

TEST(MaterialMapping, RoughnessOfChosenBlinnPhongExponents) {
    // r = (2 / (n + 2))^(1/4): n = 30 -> (1/16)^(1/4) = 1/2; n = 510 -> (1/256)^(1/4) = 1/4;
    // n = 2 -> (1/2)^(1/4) = 0.840896...; n = 0 -> 1.
    EXPECT_DOUBLE_EQ(roughness_from_shininess(30, SpecularModel::blinn_phong), 0.5);
    EXPECT_DOUBLE_EQ(roughness_from_shininess(510, SpecularModel::blinn_phong), 0.25);
    EXPECT_NEAR(roughness_from_shininess(2, SpecularModel::blinn_phong), 0.8408964152537145, 1e-15);
    EXPECT_DOUBLE_EQ(roughness_from_shininess(0, SpecularModel::blinn_phong), 1.0);
}

TEST(MaterialMapping, APhongExponentIsAQuarterOfTheBlinnPhongOneWithTheSameHighlight) {
    // Phong n = 7.5 has the highlight of Blinn-Phong 30; Phong 127.5 that of Blinn-Phong 510.
    EXPECT_DOUBLE_EQ(roughness_from_shininess(7.5, SpecularModel::phong), 0.5);
    EXPECT_DOUBLE_EQ(roughness_from_shininess(127.5, SpecularModel::phong), 0.25);
    // Gold, n = 51.2 with the Phong model: (2 / 206.8)^(1/4).
    EXPECT_NEAR(roughness_from_shininess(51.2, SpecularModel::phong), 0.31359553122785805, 1e-15);
}

TEST(MaterialMapping, HighlightWidthsAgreeAtTheHalfMaximum) {
    // The premise of the factor 4, checked numerically: viewing in the plane of
    // incidence, the angle psi between R and V where (R.V)^n falls to one half
    // is where (N.H)^(4n) does, H being psi/2 off the normal.
    for (double n : {10.0, 50.0, 200.0}) {
        const double psi = std::acos(std::pow(0.5, 1.0 / n));
        EXPECT_NEAR(std::pow(std::cos(psi / 2), 4 * n), 0.5, 0.01) << n;
    }
}

TEST(MaterialMapping, RoughnessFallsStrictlyAsShininessRises) {
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn_phong}) {
        double previous = 2.0;
        for (double n = 0.001; n <= 1e6; n *= 1.1) {
            const double r = roughness_from_shininess(n, model);
            EXPECT_LT(r, previous) << n;
            EXPECT_GT(r, 0.0);
            EXPECT_LE(r, 1.0);
            previous = r;
        }
    }
}

TEST(MaterialMapping, ShininessFromRoughnessIsTheInverse) {
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn_phong})
        for (double n : {0.01, 1.0, 7.5, 51.2, 128.0, 1000.0, 123456.0, 1e6})
            EXPECT_NEAR(shininess_from_roughness(roughness_from_shininess(n, model), model), n, 1e-9 * std::max(1.0, n));
    EXPECT_DOUBLE_EQ(shininess_from_roughness(0.5, SpecularModel::blinn_phong), 30.0);  // 2 / (1/16) - 2
    EXPECT_DOUBLE_EQ(shininess_from_roughness(0.5, SpecularModel::phong), 7.5);
}

TEST(MaterialMapping, DielectricReflectanceOfGltfsDefaultIor) {
    EXPECT_DOUBLE_EQ(dielectric_f0(1.5), 0.04);  // (0.5 / 2.5)^2
    EXPECT_DOUBLE_EQ(dielectric_f0(1.0), 0.0);
}

TEST(MaterialMapping, SpecularLobeScaleIsFourAlphaSquared) {
    // Phong n = 51.2: n_b = 204.8, alpha^2 = 2 / 206.8, 4 alpha^2 = 8 / 206.8 = 0.038684719...
    EXPECT_NEAR(specular_lobe_scale(51.2, SpecularModel::phong), 0.0386847195357834, 1e-15);
    EXPECT_DOUBLE_EQ(specular_lobe_scale(1.5, SpecularModel::phong), 1.0);  // n_b = 6: 8 / 8
    EXPECT_DOUBLE_EQ(specular_lobe_scale(30.0, SpecularModel::blinn_phong), 0.25);  // 8 / 32
    // 4 r^4 of the roughness the width gives.
    for (double n : {1.0, 10.0, 128.0})
        EXPECT_NEAR(specular_lobe_scale(n, SpecularModel::phong), 4 * std::pow(roughness_from_shininess(n, SpecularModel::phong), 4),
                    1e-14);
}

TEST(MaterialMapping, DielectricExportKeepsKdAndKsExactly) {
    Material gold;  // the default material is the preset example's gold
    const Mapped<PbrFactors> m = phong_to_pbr(gold, SpecularModel::phong);
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.value.metallic, 0.0);
    EXPECT_EQ(m.value.base_color, glm::dvec4(0.75164, 0.60648, 0.22648, 1.0));
    EXPECT_EQ(m.value.specular, 1.0);
    // F0 = min(0.04 specularColor, 1) specular = ks 8 / 206.8 (n = 51.2: the lobe's peak is Phong's).
    EXPECT_NEAR(m.value.specular_color.r, 0.628281 * 8 / 206.8 / 0.04, 1e-12);
    EXPECT_NEAR(m.value.specular_color.g, 0.555802 * 8 / 206.8 / 0.04, 1e-12);
    EXPECT_NEAR(m.value.specular_color.b, 0.366065 * 8 / 206.8 / 0.04, 1e-12);
    EXPECT_NEAR(m.value.roughness, 0.31359553122785805, 1e-15);
}

TEST(MaterialMapping, FullyMetallicExportUsesKsAsTheBaseColourAndSaysKdIsLost) {
    Material m;
    m.kd = {0.2, 0.3, 0.4};
    m.ks = {0.9, 0.8, 0.1};
    m.shininess = 1.5;  // n_b = 6: the lobe scale 8 / (6 + 2) is 1, F0 = ks
    const Mapped<PbrFactors> out = phong_to_pbr(m, SpecularModel::phong, 1.0);
    EXPECT_EQ(out.value.metallic, 1.0);
    EXPECT_EQ(out.value.base_color, glm::dvec4(0.9, 0.8, 0.1, 1.0));
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_NE(out.warnings[0].find("kd"), std::string::npos);
}

TEST(MaterialMapping, HalfMetallicExportSolvesAndClampsEachChannel) {
    Material m;
    m.kd = {0.4, 0.6, 0.1};
    m.ks = {0.5, 0.5, 0.5};
    m.shininess = 1.5;  // the lobe scale is 1: F0 = ks
    // metallic 0.5: base = kd / 0.5 = (0.8, 1.2 -> 1, 0.2); F0_d = (ks - 0.5 base) / 0.5 = (0.2, 0 (after the clamp of base: (0.5-0.5)/0.5), 0.8).
    const Mapped<PbrFactors> out = phong_to_pbr(m, SpecularModel::phong, 0.5);
    EXPECT_DOUBLE_EQ(out.value.base_color.r, 0.8);
    EXPECT_DOUBLE_EQ(out.value.base_color.g, 1.0);
    EXPECT_DOUBLE_EQ(out.value.base_color.b, 0.2);
    EXPECT_NEAR(out.value.specular_color.r * 0.04, 0.2, 1e-12);
    EXPECT_NEAR(out.value.specular_color.g * 0.04, 0.0, 1e-12);
    EXPECT_NEAR(out.value.specular_color.b * 0.04, 0.8, 1e-12);
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_EQ(out.warnings[0], "baseColorFactor[1]: 1.2 is outside [0, 1], clamped to 1");
}

TEST(MaterialMapping, InverseOfAnotherToolsDielectric) {
    // obj2gltf / Blender style: base colour, metallic 0, roughness 0.5, no KHR_materials_specular.
    PbrFactors f;
    f.base_color = {0.8, 0.2, 0.1, 1.0};
    f.metallic = 0.0;
    f.roughness = 0.5;
    const Mapped<Material> out = pbr_to_phong(f, SpecularModel::phong);
    EXPECT_TRUE(out.warnings.empty());
    EXPECT_EQ(out.value.kd, glm::dvec3(0.8, 0.2, 0.1));
    EXPECT_EQ(out.value.ka, out.value.kd);
    EXPECT_NEAR(out.value.ks.r, 0.16, 1e-15);  // glTF's dielectric F0 0.04 over the lobe scale 8 / (30 + 2)
    EXPECT_DOUBLE_EQ(out.value.shininess, 7.5);  // (2 / 0.5^4 - 2) / 4
}

TEST(MaterialMapping, InverseOfAMetal) {
    PbrFactors f;
    f.base_color = {1.0, 0.78, 0.34, 1.0};
    f.metallic = 1.0;
    f.roughness = 1.0 / std::sqrt(2.0);  // r^4 = 1/4: n_b = 6, the lobe scale 8 / 8 = 1
    const Mapped<Material> out = pbr_to_phong(f, SpecularModel::phong);
    EXPECT_EQ(out.value.kd, glm::dvec3(0.0));
    EXPECT_NEAR(out.value.ks.r, 1.0, 1e-14);
    EXPECT_NEAR(out.value.ks.g, 0.78, 1e-14);
    EXPECT_NEAR(out.value.ks.b, 0.34, 1e-14);
    EXPECT_NEAR(out.value.shininess, 1.5, 1e-14);
    // Smoother (roughness 0.25, n = 127.5, scale 8 / 512): F0 1 is a highlight 64 times brighter than ks = 1.
    f.roughness = 0.25;
    const Mapped<Material> smooth = pbr_to_phong(f, SpecularModel::phong);
    EXPECT_DOUBLE_EQ(smooth.value.shininess, 127.5);
    EXPECT_EQ(smooth.value.ks, glm::dvec3(1.0));
    EXPECT_EQ(smooth.warnings.size(), 3u);
}

TEST(MaterialMapping, InverseWithSpecularExtension) {
    PbrFactors f;
    f.base_color = {0.5, 0.5, 0.5, 1.0};
    f.metallic = 0.25;
    f.roughness = 1.0 / std::sqrt(2.0);  // r^4 = 1/4: n_b = 6
    f.specular = 0.5;
    f.specular_color = {10.0, 20.0, 40.0};  // F0_d = min(0.04 c, 1) 0.5 = (0.2, 0.4, 0.5)
    const Mapped<Material> out = pbr_to_phong(f, SpecularModel::blinn_phong);
    EXPECT_NEAR(out.value.kd.r, 0.375, 1e-15);                   // 0.5 * 0.75
    EXPECT_NEAR(out.value.ks.r, 0.75 * 0.2 + 0.25 * 0.5, 1e-15);  // 0.275
    EXPECT_NEAR(out.value.ks.g, 0.75 * 0.4 + 0.25 * 0.5, 1e-15);  // 0.425
    EXPECT_NEAR(out.value.ks.b, 0.75 * 0.5 + 0.25 * 0.5, 1e-15);  // 0.5
    EXPECT_NEAR(out.value.shininess, 6.0, 1e-12);
}

TEST(MaterialMapping, InverseClampsForeignValuesAndNamesThem) {
    PbrFactors f;
    f.base_color = {-0.2, 0.5, 1.5, 0.5};
    f.metallic = 0.0;
    f.roughness = 0.0;  // a perfect mirror: n = infinity
    const Mapped<Material> out = pbr_to_phong(f, SpecularModel::phong);
    EXPECT_EQ(out.value.kd, glm::dvec3(0.0, 0.5, 1.0));
    EXPECT_EQ(out.value.shininess, kMaxShininess);
    EXPECT_TRUE(mentions(out.warnings, "baseColorFactor[0]: -0.2 is outside [0, 1], clamped to 0"));
    EXPECT_TRUE(mentions(out.warnings, "baseColorFactor[2]: 1.5 is outside [0, 1], clamped to 1"));
    EXPECT_TRUE(mentions(out.warnings, "baseColorFactor[3]: alpha 0.5"));
    EXPECT_TRUE(mentions(out.warnings, "shininess: roughness 0 gives n = inf, clamped to 1e+06"));

    f.roughness = 1.0;  // n = 0, which the model does not allow
    const Mapped<Material> rough = pbr_to_phong(f, SpecularModel::phong);
    EXPECT_EQ(rough.value.shininess, kMinImportedShininess);
    EXPECT_TRUE(mentions(rough.warnings, "shininess: roughness 1 gives n = 0"));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// The angle (degrees) between R and V at which the Phong lobe (R.V)^n falls to one half.
double phong_half_width(double n) { return std::acos(std::pow(0.5, 1.0 / n)) * 180.0 / M_PI; }

// The same for a Beckmann microfacet lobe of roughness r (alpha = r^2): the
// half angle theta_h where D(theta_h) / D(0) = exp(-tan^2 / alpha^2) / cos^4 = 1/2,
// doubled (the reflected direction turns twice as far as the halfway vector).
double beckmann_half_width(double r) {
    const double alpha = r * r;
    double lo = 0, hi = M_PI / 2 - 1e-9;
    for (int i = 0; i < 100; ++i) {
        const double t = 0.5 * (lo + hi);
        const double ratio = std::exp(-std::tan(t) * std::tan(t) / (alpha * alpha)) / std::pow(std::cos(t), 4);
        (ratio > 0.5 ? lo : hi) = t;
    }
    return 2 * lo * 180.0 / M_PI;
}

TEST(MaterialMapping, TheMicrofacetHighlightHasThePhongHighlightsWidth) {
    // What the mapping is for: the exported roughness draws a highlight as wide
    // as the one Shadelab draws (docs/gltf.md, the table of n against roughness).
    for (double n : {5.0, 10.0, 32.0, 51.2, 128.0, 500.0, 2000.0}) {
        const double ours = phong_half_width(n);
        const double theirs = beckmann_half_width(roughness_from_shininess(n, SpecularModel::phong));
        EXPECT_NEAR(theirs / ours, 1.0, 0.05) << "n = " << n << ": " << ours << " vs " << theirs << " degrees";
    }
}

}  // namespace
}  // namespace shadelab
