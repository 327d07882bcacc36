// Our image type: linear RGB in 32-bit floats, rows from the top.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace shadelab {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels;  // width * height, row-major, row 0 at the top

    Image() = default;
    Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f)) : width(w), height(h), pixels(std::size_t(w) * h, fill) {}

    glm::vec3& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    const glm::vec3& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

// The display value of a channel intensity already in [0,1]: round(255 I), no gamma.
inline std::uint8_t to_display_byte(float intensity) {
    const float clamped = intensity > 0.0f ? (intensity < 1.0f ? intensity : 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);
}

// RGB bytes, 3 per pixel, from an image whose values are in [0,1].
std::vector<std::uint8_t> to_display_bytes(const Image& image);

}  // namespace shadelab
