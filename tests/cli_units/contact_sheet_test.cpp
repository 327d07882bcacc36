#include "editor/cli/contact_sheet.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

TEST(ContactSheet, LayoutArithmetic) {
    GridStyle style;  // padding 8, label band 14 + 10
    style.columns = 3;
    const GridLayout g = layout_grid(std::vector<ImageSize>(7, {40, 30}), style);
    EXPECT_EQ(g.columns, 3);
    EXPECT_EQ(g.rows, 3);
    EXPECT_EQ(g.width, 8 + 3 * (40 + 8));
    EXPECT_EQ(g.height, 8 + 3 * (24 + 30 + 8));
    ASSERT_EQ(g.cells.size(), 7u);
    EXPECT_EQ(g.cells[4].x, 8 + 48);
    EXPECT_EQ(g.cells[4].y, 8 + 62);
    EXPECT_EQ(g.cells[4].image_x, 8 + 48);
    EXPECT_EQ(g.cells[4].image_y, 8 + 62 + 24);
}

TEST(ContactSheet, DefaultColumnsAreAboutSquareAndSmallImagesAreCentred) {
    GridStyle style;
    const GridLayout g = layout_grid({{40, 30}, {20, 10}, {40, 30}, {40, 30}, {40, 30}}, style);
    EXPECT_EQ(g.columns, 3);  // ceil(sqrt(5))
    EXPECT_EQ(g.rows, 2);
    EXPECT_EQ(g.cells[1].image_x, g.cells[1].x + 10);
    EXPECT_EQ(g.cells[1].image_y, g.cells[1].y + 24 + 10);
    style.columns = 10;  // more columns than cells: one row
    EXPECT_EQ(layout_grid({{4, 4}, {4, 4}}, style).columns, 2);
}

TEST(ContactSheet, CellsHoldTheirImagesExactly) {
    Image a(40, 9, {0.25f, 0.5f, 0.75f}), b(40, 9, {2.0f, 0.0f, 1.0f});
    a.at(3, 4) = {1, 0, 0};
    GridStyle style;
    style.columns = 2;
    const Image sheet = compose_grid({{&a, "A", ""}, {&b, "B", ""}}, style);
    const GridLayout g = layout_grid({{40, 9}, {40, 9}}, style);
    ASSERT_EQ(sheet.width, g.width);
    ASSERT_EQ(sheet.height, g.height);
    for (int k = 0; k < 2; ++k) {
        const Image& image = k ? b : a;
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 40; ++x)
                ASSERT_EQ(sheet.at(g.cells[k].image_x + x, g.cells[k].image_y + y), image.at(x, y));
    }
    EXPECT_EQ(sheet.at(0, 0), style.background);
    // The label band holds drawn text: some pixel there differs from the background.
    bool drawn = false;
    for (int y = g.cells[0].y; y < g.cells[0].image_y; ++y)
        for (int x = g.cells[0].x; x < g.cells[0].x + 40; ++x) drawn |= sheet.at(x, y) != style.background;
    EXPECT_TRUE(drawn);
}

TEST(ContactSheet, LongLabelsAreShortenedToFit) {
    TextStyle text;
    const std::string label = "A very long preset name that cannot fit";
    const std::string fitted = fit_label(label, 60, text);
    EXPECT_LE(text_width(fitted, text), 60);
    EXPECT_EQ(fitted.substr(fitted.size() - 3), "...");
    EXPECT_EQ(fit_label("Gold", 200, text), "Gold");
}

}  // namespace
}  // namespace shadelab
