// Labelled grids of images: contact sheets of a batch, and side-by-side
// comparisons of variants. The layout is plain arithmetic (docs/cli.md):
//
//   cell width  W = widest image, cell height H = tallest image, label band B
//   sheet = (P + C (W + P))  x  (P + R (B + H + P))     P = padding, C columns, R rows
//   cell k: column k mod C, row k div C; its label is centred in the band at
//   the top of the cell, its image centred below the band.
#pragma once

#include "core/render/image.h"
#include "core/formats/image_io.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace shadelab {

struct GridStyle {
    int columns = 0;                   // 0: ceil(sqrt(number of cells))
    int padding = 8;                   // pixels around and between cells
    TextStyle text{};                  // the labels' font, size and colour
    glm::vec3 background{0.15f, 0.15f, 0.15f};

    int label_band() const { return text.size + 10; }  // B, the height of a label's band
};

struct CellPlacement {
    int x = 0, y = 0;             // the cell's top-left corner (its label band starts here)
    int image_x = 0, image_y = 0; // the image's top-left corner
};

struct GridLayout {
    int columns = 0, rows = 0;
    int cell_width = 0, cell_height = 0, label_band = 0;
    int width = 0, height = 0;  // the whole sheet
    std::vector<CellPlacement> cells;
};

struct ImageSize {
    int width = 0, height = 0;
};

// Where every cell goes, for images of the given sizes.
GridLayout layout_grid(const std::vector<ImageSize>& sizes, const GridStyle& style);

struct LabelledImage {
    const Image* image = nullptr;
    std::string label;
    std::string short_label;  // drawn instead when `label` does not fit and this does
};

// The sheet: the background, each label (shortened with an ellipsis to fit
// its cell), and each image copied exactly, pixel for pixel.
Image compose_grid(const std::vector<LabelledImage>& cells, const GridStyle& style);

// `label` shortened, whole UTF-8 characters at a time, with a trailing
// "..." until it is at most `width` pixels wide in `style`.
std::string fit_label(const std::string& label, int width, const TextStyle& style);

}  // namespace shadelab
