// fast_pow against std::pow in double precision, over the specular term's whole range.
#include "core/shading/fast_pow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shadelab {
namespace {

TEST(FastPow, WithinTheStatedBoundOfStdPow) {
    // The bound of core/shading/fast_pow.h: |fast - p| <= 4e-7 p (1 + |y|), y = n log2 x;
    // results below 2^-126 flush to 0; absolute error below 1e-6 for x <= 1.
    std::mt19937 random(42);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst_relative = 0.0, worst_absolute = 0.0;
    for (int k = 0; k < 2000000; ++k) {
        // Cosines near 1 (where highlights are), anywhere in (0, 1.01], and tiny ones.
        const double u = unit(random);
        const float x = static_cast<float>(k % 3 == 0 ? 1.0 - std::pow(10.0, -8.0 * u)
                                           : k % 3 == 1 ? 1.01 * u
                                                        : std::pow(10.0, -37.0 * u));
        const float n = static_cast<float>(std::pow(10.0, -2.0 + 8.0 * unit(random)));  // 0.01 .. 10^6
        if (!(x >= 1.2e-38f)) continue;  // normal floats only
        const double y = n * std::log2(double(x));
        if (y > 126.0) continue;  // beyond float range
        const double p = std::pow(double(x), double(n));
        const float fast = fast_pow(x, n);
        ASSERT_TRUE(std::isfinite(fast)) << x << "^" << n;
        if (p < 0x1p-126) {
            ASSERT_LE(fast, 0x1p-125f) << x << "^" << n;
            continue;
        }
        const double relative = std::abs(fast - p) / (p * (1.0 + std::abs(y)));
        ASSERT_LE(relative, 4e-7) << x << "^" << n << " = " << p << ", got " << fast;
        worst_relative = std::max(worst_relative, relative);
        if (x <= 1.0f) worst_absolute = std::max(worst_absolute, std::abs(fast - p));
    }
    EXPECT_LT(worst_absolute, 1e-6);
    std::printf("fast_pow: worst |error| / (p (1 + |y|)) = %.3g, worst |error| for x <= 1 = %.3g\n", worst_relative,
                worst_absolute);
}

TEST(FastPow, ExactAtOneAndMonotonicInShininess) {
    for (float n : {0.01f, 1.0f, 51.2f, 1e6f}) EXPECT_EQ(fast_pow(1.0f, n), 1.0f);
    EXPECT_NEAR(fast_pow(0.5f, 2.0f), 0.25f, 1e-7f);
    EXPECT_NEAR(fast_pow(0.9f, 10.0f), std::pow(0.9f, 10.0f), 1e-7f);
    // A higher shininess gives a smaller value for the same cosine below 1.
    float previous = 1.0f;
    for (float n = 1.0f; n < 1e5f; n *= 1.5f) {
        const float value = fast_pow(0.999f, n);
        EXPECT_LE(value, previous) << n;
        previous = value;
    }
}

TEST(FastPow, Log2AndExp2) {
    for (float x : {0.125f, 0.5f, 0.70710677f, 1.0f, 1.4142135f, 3.0f, 1e10f, 1e-30f})
        EXPECT_NEAR(fast_log2(x), std::log2(x), 1e-6 * std::max(1.0f, std::abs(std::log2(x)))) << x;
    for (float y : {-125.5f, -20.25f, -1.0f, -0.5f, 0.0f, 0.3f, 10.7f, 126.0f})
        EXPECT_NEAR(fast_exp2(y) / std::exp2(y), 1.0f, 3e-7f) << y;
    EXPECT_TRUE(std::isfinite(fast_exp2(std::nanf(""))));
}

}  // namespace
}  // namespace shadelab
