#include "core/render/histogram.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

int Histogram::bin(float value) {
    if (!(value > 0.0f)) return 0;  // NaN too
    if (value >= kTop) return kBins - 1;
    return std::min(kBins - 1, int(value * (float(kBins) / kTop)));
}

void Histogram::add(const Image& image, int x0, int x1) {
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const glm::vec3& p = image.at(x, y);
            for (int c = 0; c < 3; ++c) {
                ++counts[c][bin(p[c])];
                if (p[c] > 1.0f) ++above_one[c];
                largest[c] = std::max(largest[c], p[c]);
            }
            ++pixels;
        }
}

std::uint32_t Histogram::peak() const {
    std::uint32_t peak = 0;
    for (const auto& channel : counts)
        for (std::uint32_t n : channel) peak = std::max(peak, n);
    return peak;
}

}  // namespace shadelab
