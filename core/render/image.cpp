#include "core/render/image.h"

namespace shadelab {

std::vector<std::uint8_t> to_display_bytes(const Image& image) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(image.pixels.size() * 3);
    for (const glm::vec3& p : image.pixels)
        for (int c = 0; c < 3; ++c) bytes.push_back(to_display_byte(p[c]));
    return bytes;
}

}  // namespace shadelab
