// The histogram of an image's R, G and B channels that the editor draws under the
// preview (docs/editor.md, "Histogram"), with the clamp point 1.0 in the middle of
// its range.
#pragma once

#include "core/render/image.h"

#include <array>
#include <cstdint>

namespace shadelab {

struct Histogram {
    // A fixed range, [0, 2), so the axis stays put while the user edits and the clamp
    // point 1.0 sits at the middle: bin k counts values in [k/32, (k+1)/32); the last
    // bin also counts every value >= 2, and the first every value below 0.
    static constexpr int kBins = 64;
    static constexpr float kTop = 2.0f;

    std::array<std::array<std::uint32_t, kBins>, 3> counts{};  // [channel][bin]
    std::array<std::uint64_t, 3> above_one{};  // values > 1: what the clamp changes
    std::array<float, 3> largest{};            // per channel (0 for no pixels)
    std::uint64_t pixels = 0;

    // The bin `value` falls in.
    static int bin(float value);
    // Counts columns [x0, x1) of `image`, every row.
    void add(const Image& image, int x0, int x1);
    // The largest count of any bin of any channel.
    std::uint32_t peak() const;
};

}  // namespace shadelab
