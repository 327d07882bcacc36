#include "core/render/colour_map.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

constexpr int kStops = 9;

// matplotlib's viridis at t = 0, 1/8, ..., 1: #440154 #472d7b #3b528b #2c728e #21918c
// #28ae80 #5ec962 #addc30 #fde725.
constexpr unsigned char kViridis[kStops][3] = {
    {0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b}, {0x2c, 0x72, 0x8e}, {0x21, 0x91, 0x8c},
    {0x28, 0xae, 0x80}, {0x5e, 0xc9, 0x62}, {0xad, 0xdc, 0x30}, {0xfd, 0xe7, 0x25},
};
// Moreland's cool-warm at t = 0, 1/8, ..., 1: #3b4cc0 #6788ee #9abbff #c9d7f0 #dddddd
// #f2cbb7 #f7a889 #e26952 #b40426.
constexpr unsigned char kCoolWarm[kStops][3] = {
    {0x3b, 0x4c, 0xc0}, {0x67, 0x88, 0xee}, {0x9a, 0xbb, 0xff}, {0xc9, 0xd7, 0xf0}, {0xdd, 0xdd, 0xdd},
    {0xf2, 0xcb, 0xb7}, {0xf7, 0xa8, 0x89}, {0xe2, 0x69, 0x52}, {0xb4, 0x04, 0x26},
};

}  // namespace

glm::vec3 colour_map(ColourMap map, float t) {
    const auto& stops = map == ColourMap::viridis ? kViridis : kCoolWarm;
    const float u = std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f) * float(kStops - 1);
    const int i = std::min(int(u), kStops - 2);
    const float f = u - float(i);
    glm::vec3 colour;
    for (int c = 0; c < 3; ++c) colour[c] = (float(stops[i][c]) * (1.0f - f) + float(stops[i + 1][c]) * f) / 255.0f;
    return colour;
}

glm::vec3 false_colour(const Legend& legend, float value) {
    if (legend.black_at_or_below_lo && !(value > legend.lo)) return glm::vec3(0.0f);
    if (!(legend.hi > legend.lo)) return colour_map(legend.map, value > legend.lo ? 1.0f : 0.0f);
    return colour_map(legend.map, (value - legend.lo) / (legend.hi - legend.lo));
}

}  // namespace shadelab
