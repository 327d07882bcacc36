// A fast, accurate x^n for the specular term, written so that a loop over it
// vectorises: no calls, no branches (only selects), no float-to-int conversions.
//
//   x^n = 2^(n log2 x),  log2 x = e + log2 m  with x = 2^e m, m in [sqrt(1/2), sqrt(2))
//
// log2 m = (2 / ln 2) atanh t with t = (m - 1) / (m + 1), |t| <= 0.1716, summed to
// t^9: the truncation is below 2e-9 relative, so log2 is relatively accurate right
// where highlights live (x near 1, where e = 0 and log2 x = log2 m is small).
// 2^y = 2^i 2^f with i = round(y), |f| <= 1/2, and 2^f by its Taylor series to
// degree 7 (truncation below 4e-9).
//
// Error bound, checked against std::pow in double by tests/core/fast_pow_test.cpp:
// for normal x in (0, 1.01] and n in (0, 10^6], with y = n log2 x and the true value
// p = x^n, |fast_pow - p| <= 4e-7 p (1 + |y|) (float rounding of the ~20 operations,
// scaled by |y| through the exponent). Since p |y| = |y| 2^y <= 0.531 for y <= 0, the
// absolute error is below 1e-6 for x <= 1: four orders of magnitude under 1/255.
// Results below 2^-126 are flushed to 0; subnormal x are not supported (treated as
// about 2^-127, which matters only for n < 0.01).
#pragma once

#include <bit>
#include <cstdint>

namespace shadelab {

// log2 x for a positive normal float x.
inline float fast_log2(float x) {
    const auto bits = std::bit_cast<std::uint32_t>(x);
    // e = the exponent that puts m = x / 2^e in [sqrt(1/2), sqrt(2)); 0x3F3504F3 is sqrt(1/2).
    const std::int32_t e = static_cast<std::int32_t>(bits - 0x3F3504F3u) >> 23;
    const float m = std::bit_cast<float>(bits - (static_cast<std::uint32_t>(e) << 23));
    const float t = (m - 1.0f) / (m + 1.0f);
    const float t2 = t * t;
    // ln m = 2 atanh t = 2 (t + t^3/3 + t^5/5 + t^7/7 + t^9/9)
    const float ln_m = t * (2.0f + t2 * (2.0f / 3.0f + t2 * (2.0f / 5.0f + t2 * (2.0f / 7.0f + t2 * (2.0f / 9.0f)))));
    return static_cast<float>(e) + ln_m * 1.44269504088896341f;  // 1 / ln 2
}

// 2^y for any y (NaN gives a finite value); y <= -126 gives 2^-126, the caller flushes.
inline float fast_exp2(float y) {
    y = y > -126.0f ? y : -126.0f;  // also maps NaN into range
    y = y < 127.0f ? y : 127.0f;
    // Adding 1.5 * 2^23 rounds y to the integer i in the low mantissa bits.
    constexpr float kRound = 12582912.0f;
    const float shifted = y + kRound;
    const std::uint32_t i = std::bit_cast<std::uint32_t>(shifted) - 0x4B400000u;  // i as two's complement
    const float f = y - (shifted - kRound);                                       // |f| <= 1/2
    const float x = f * 0.693147180559945309f;                                    // 2^f = e^(f ln 2)
    const float p = 1.0f + x * (1.0f + x * (1.0f / 2 + x * (1.0f / 6 + x * (1.0f / 24 + x * (1.0f / 120 +
                    x * (1.0f / 720 + x * (1.0f / 5040)))))));
    return p * std::bit_cast<float>((i + 127u) << 23);  // times 2^i
}

// x^n for normal x > 0 and n > 0 (the specular term's max(cos, 0)^n, cos > 0).
inline float fast_pow(float x, float n) {
    const float y = n * fast_log2(x);
    return y > -126.0f ? fast_exp2(y) : 0.0f;
}

}  // namespace shadelab
