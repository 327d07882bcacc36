#include "core/render/display.h"

#include "core/render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shadelab {

// docs/model.md, "What the numbers are": the sRGB transfer function, IEC 61966-2-1.
double encode_srgb(double linear) {
    const double x = std::clamp(linear, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double decode_srgb(double encoded) {
    const double x = std::clamp(encoded, 0.0, 1.0);
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}

namespace {

// boundaries[k - 1] is the least linear value whose byte is at least k:
// encode_srgb(x) >= (k - 0.5) / 255, that is x >= decode_srgb((k - 0.5) / 255), since
// encode_srgb is increasing. Comparing against these is round(255 encode_srgb(x))
// in double precision without a pow per value.
const std::array<double, 255>& byte_boundaries() {
    static const std::array<double, 255> boundaries = [] {
        std::array<double, 255> b{};
        for (int k = 1; k <= 255; ++k) b[k - 1] = decode_srgb((k - 0.5) / 255.0);
        return b;
    }();
    return boundaries;
}

}  // namespace

std::uint8_t to_srgb_byte(float linear) {
    const auto& b = byte_boundaries();
    const double x = linear;  // NaN compares false everywhere: byte 0, as to_display_byte gives
    if (!(x > 0.0)) return 0;
    return static_cast<std::uint8_t>(std::upper_bound(b.begin(), b.end(), x) - b.begin());
}

std::uint16_t to_srgb_word(float linear) {
    const double x = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;
    return static_cast<std::uint16_t>(encode_srgb(x) * 65535.0 + 0.5);
}

void encode_srgb_in_place(Image& image) {
    for (glm::vec3& p : image.pixels)
        for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(encode_srgb(p[c]));
}

float write_display_bytes(const Image& radiance, Overflow overflow, int x0, int x1, std::vector<std::uint8_t>& rgb,
                          ColorSpace space) {
    const float largest = overflow == Overflow::normalize ? largest_channel(radiance) : 0.0f;
    const bool scaled = largest > 0.0f;
    for (int y = 0; y < radiance.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = std::size_t(y) * radiance.width + x;
            const glm::vec3 p = scaled ? radiance.pixels[i] / largest : radiance.pixels[i];
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = display_byte(p[c], space);  // it clamps to [0,1] as apply_overflow does
        }
    return scaled ? 1.0f / largest : 1.0f;
}

float overflow_scale(const Image& radiance, Overflow overflow) {
    const float largest = overflow == Overflow::normalize ? largest_channel(radiance) : 0.0f;
    return largest > 0.0f ? 1.0f / largest : 1.0f;
}

DisplayImage render_display(const Model& model, const Mesh& mesh, Renderer& renderer) {
    const Image& radiance = renderer.render(model.material, model.scene, mesh);
    DisplayImage display;
    display.width = radiance.width;
    display.height = radiance.height;
    display.rgb.resize(std::size_t(radiance.width) * radiance.height * 3);
    display.scale = write_display_bytes(radiance, model.scene.render.overflow, 0, radiance.width, display.rgb,
                                        model.scene.render.color_space);
    return display;
}

Image image_from_display_bytes(const std::vector<std::uint8_t>& rgb, int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = glm::vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
    return image;
}

}  // namespace shadelab
