#include "core/render/display.h"

#include "core/render/renderer.h"

namespace shadelab {

float write_display_bytes(const Image& radiance, Overflow overflow, int x0, int x1, std::vector<std::uint8_t>& rgb) {
    const float largest = overflow == Overflow::normalize ? largest_channel(radiance) : 0.0f;
    const bool scaled = largest > 0.0f;
    for (int y = 0; y < radiance.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = std::size_t(y) * radiance.width + x;
            const glm::vec3 p = scaled ? radiance.pixels[i] / largest : radiance.pixels[i];
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = to_display_byte(p[c]);  // it clamps to [0,1] as apply_overflow does
        }
    return scaled ? 1.0f / largest : 1.0f;
}

DisplayImage render_display(const Model& model, const Mesh& mesh, Renderer& renderer) {
    const Image& radiance = renderer.render(model.material, model.scene, mesh);
    DisplayImage display;
    display.width = radiance.width;
    display.height = radiance.height;
    display.rgb.resize(std::size_t(radiance.width) * radiance.height * 3);
    display.scale = write_display_bytes(radiance, model.scene.render.overflow, 0, radiance.width, display.rgb);
    return display;
}

Image image_from_display_bytes(const std::vector<std::uint8_t>& rgb, int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = glm::vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
    return image;
}

}  // namespace shadelab
