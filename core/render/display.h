// From radiance to what the screen shows: the overflow rule (clamp or
// normalise, docs/model.md) and 8-bit display bytes: round(255 I) in the
// classic colour space, round(255 encode_srgb(I)) in the linear one.
// The editor's preview, its thumbnails and its PNG export all go through here,
// so that they show the bytes `shadelab render` writes.
#pragma once

#include "core/model/model.h"
#include "core/render/image.h"

#include <cstdint>
#include <vector>

namespace shadelab {

struct Mesh;
class Renderer;

// Display pixels: 3 bytes per pixel, rows from the top.
struct DisplayImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    // The overflow factor the displayed value is radiance times: 1 for clamp,
    // 1 / the largest channel value for normalise.
    float scale = 1.0f;
};

// The sRGB transfer function of IEC 61966-2-1 (docs/model.md, "What the numbers are"):
// 12.92 x up to 0.0031308, 1.055 x^(1/2.4) - 0.055 above; x in [0, 1].
double encode_srgb(double linear);
// Its inverse: x / 12.92 up to 0.04045, ((x + 0.055) / 1.055)^2.4 above.
double decode_srgb(double encoded);

// The display byte of a linear value after overflow: round(255 encode_srgb(clamp(x))),
// evaluated in double precision, exactly (a search of the 255 byte boundaries, not a pow per value).
std::uint8_t to_srgb_byte(float linear);
// The same for 16 bits: round(65535 encode_srgb(clamp(x))).
std::uint16_t to_srgb_word(float linear);

// Replaces each value of an image after overflow by encode_srgb(value), for images
// whose parts are in different colour spaces (a --compare grid, a contact sheet):
// the result is display values throughout.
void encode_srgb_in_place(Image& image);

// The display byte of a value after overflow in `space`: to_display_byte or to_srgb_byte.
inline std::uint8_t display_byte(float value, ColorSpace space) {
    return space == ColorSpace::linear ? to_srgb_byte(value) : to_display_byte(value);
}

// Writes columns [x0, x1) of `radiance`'s display bytes into `rgb` (3 per
// pixel, rows of radiance.width, already sized): the bytes
// display_byte(apply_overflow(radiance, overflow), space) gives, the same
// operations in the same order, without the two whole-image copies (they took
// as long as a 512^2 render). Returns the overflow factor (DisplayImage::scale).
float write_display_bytes(const Image& radiance, Overflow overflow, int x0, int x1, std::vector<std::uint8_t>& rgb,
                          ColorSpace space = ColorSpace::classic);

// The overflow factor of `radiance` (DisplayImage::scale, what write_display_bytes
// returns): 1 / its largest channel value under normalise when that is above 0, else 1.
float overflow_scale(const Image& radiance, Overflow overflow);

// Renders the model on `mesh` at its render size and turns it into display pixels.
DisplayImage render_display(const Model& model, const Mesh& mesh, Renderer& renderer);

// Display bytes as an image of exactly those values (b / 255), for the image
// writers: an 8-bit file of it holds the same bytes again.
Image image_from_display_bytes(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace shadelab
