// From radiance to what the screen shows: the overflow rule (clamp or
// normalise, docs/model.md) and 8-bit display bytes (round(255 I), no gamma).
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

// Writes columns [x0, x1) of `radiance`'s display bytes into `rgb` (3 per
// pixel, rows of radiance.width, already sized): the bytes
// to_display_bytes(apply_overflow(radiance, overflow)) gives, the same
// operations in the same order, without the two whole-image copies (they took
// as long as a 512^2 render). Returns the overflow factor (DisplayImage::scale).
float write_display_bytes(const Image& radiance, Overflow overflow, int x0, int x1, std::vector<std::uint8_t>& rgb);

// Renders the model on `mesh` at its render size and turns it into display pixels.
DisplayImage render_display(const Model& model, const Mesh& mesh, Renderer& renderer);

// Display bytes as an image of exactly those values (b / 255), for the image
// writers: an 8-bit file of it holds the same bytes again.
Image image_from_display_bytes(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace shadelab
