#include "editor/cli/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadelab {

GridLayout layout_grid(const std::vector<ImageSize>& sizes, const GridStyle& style) {
    GridLayout layout;
    const int count = static_cast<int>(sizes.size());
    if (count == 0) return layout;
    layout.columns = style.columns > 0 ? std::min(style.columns, count)
                                       : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
    layout.rows = (count + layout.columns - 1) / layout.columns;
    for (const ImageSize& s : sizes) {
        layout.cell_width = std::max(layout.cell_width, s.width);
        layout.cell_height = std::max(layout.cell_height, s.height);
    }
    layout.label_band = style.label_band();
    const int p = style.padding;
    const long long width = p + static_cast<long long>(layout.columns) * (layout.cell_width + p);
    const long long height = p + static_cast<long long>(layout.rows) * (layout.label_band + layout.cell_height + p);
    if (width > 65536 || height > 65536 || width * height > (1LL << 30))
        throw std::length_error("the sheet would be " + std::to_string(width) + " x " + std::to_string(height) +
                                " pixels; use fewer cells, more or fewer columns, or a smaller --size");
    layout.width = static_cast<int>(width);
    layout.height = static_cast<int>(height);
    for (int k = 0; k < count; ++k) {
        CellPlacement cell;
        cell.x = p + (k % layout.columns) * (layout.cell_width + p);
        cell.y = p + (k / layout.columns) * (layout.label_band + layout.cell_height + p);
        cell.image_x = cell.x + (layout.cell_width - sizes[k].width) / 2;
        cell.image_y = cell.y + layout.label_band + (layout.cell_height - sizes[k].height) / 2;
        layout.cells.push_back(cell);
    }
    return layout;
}

std::string fit_label(const std::string& label, int width, const TextStyle& style) {
    if (text_width(label, style) <= width) return label;
    static const std::string ellipsis = "...";  // OpenImageIO 2.4 draws only 8-bit characters
    std::string text = label;
    while (!text.empty()) {
        // Drop the last whole UTF-8 character.
        std::size_t cut = text.size() - 1;
        while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
        text.resize(cut);
        if (text_width(text + ellipsis, style) <= width) return text + ellipsis;
    }
    return "";
}

Image compose_grid(const std::vector<LabelledImage>& cells, const GridStyle& style) {
    std::vector<ImageSize> sizes;
    for (const LabelledImage& c : cells) sizes.push_back({c.image->width, c.image->height});
    const GridLayout layout = layout_grid(sizes, style);
    Image sheet(layout.width, layout.height, style.background);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const CellPlacement& at = layout.cells[k];
        const int room = layout.cell_width - 4;
        const bool use_short = !cells[k].short_label.empty() && text_width(cells[k].label, style.text) > room;
        const std::string label = fit_label(use_short ? cells[k].short_label : cells[k].label, room, style.text);
        draw_text(sheet, at.x + layout.cell_width / 2, at.y + layout.label_band / 2, label, style.text);
    }
    // Images last, so that each cell holds its image exactly.
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const Image& image = *cells[k].image;
        const CellPlacement& at = layout.cells[k];
        for (int y = 0; y < image.height; ++y)
            std::copy_n(&image.at(0, y), image.width, &sheet.at(at.image_x, at.image_y + y));
    }
    return sheet;
}

}  // namespace shadelab
