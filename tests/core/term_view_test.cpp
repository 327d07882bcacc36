// The preview's false colour, legends, view pixels and histogram binning
// (core/render/colour_map.h, term_view.h, histogram.h), against values worked out by
// hand from the published colour tables and the bin rule.
#include "core/render/colour_map.h"
#include "core/render/histogram.h"
#include "core/render/term_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

namespace shadelab {
namespace {

glm::vec3 hex(int r, int g, int b) { return glm::vec3(r, g, b) / 255.0f; }

void expect_colour(const glm::vec3& got, const glm::vec3& want) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6f) << "channel " << c;
}

TEST(ColourMap, ViridisEndsAndMiddleAreMatplotlibsTable) {
    expect_colour(colour_map(ColourMap::viridis, 0.0f), hex(0x44, 0x01, 0x54));  // #440154
    expect_colour(colour_map(ColourMap::viridis, 0.5f), hex(0x21, 0x91, 0x8c));  // #21918c
    expect_colour(colour_map(ColourMap::viridis, 1.0f), hex(0xfd, 0xe7, 0x25));  // #fde725
    // Half-way between the first two stops #440154 and #472d7b: (69.5, 23, 103.5) / 255.
    expect_colour(colour_map(ColourMap::viridis, 1.0f / 16.0f), hex(0, 0, 0) + glm::vec3(69.5f, 23.0f, 103.5f) / 255.0f);
}

TEST(ColourMap, CoolWarmEndsAreBlueAndRedAndItsMiddleIsGrey) {
    expect_colour(colour_map(ColourMap::cool_warm, 0.0f), hex(0x3b, 0x4c, 0xc0));
    expect_colour(colour_map(ColourMap::cool_warm, 0.5f), hex(0xdd, 0xdd, 0xdd));
    expect_colour(colour_map(ColourMap::cool_warm, 1.0f), hex(0xb4, 0x04, 0x26));
    // A quarter: the third stop, #9abbff.
    expect_colour(colour_map(ColourMap::cool_warm, 0.25f), hex(0x9a, 0xbb, 0xff));
}

TEST(ColourMap, OutsideTheRangeIsClampedAndNaNIsTheStart) {
    expect_colour(colour_map(ColourMap::viridis, -3.0f), hex(0x44, 0x01, 0x54));
    expect_colour(colour_map(ColourMap::viridis, 7.0f), hex(0xfd, 0xe7, 0x25));
    expect_colour(colour_map(ColourMap::viridis, std::numeric_limits<float>::quiet_NaN()), hex(0x44, 0x01, 0x54));
}

TEST(FalseColour, ALegendMapsItsEndsToTheMapsEnds) {
    const Legend n_dot_l{ColourMap::cool_warm, -1.0f, 1.0f, "N·L", false};
    expect_colour(false_colour(n_dot_l, -1.0f), hex(0x3b, 0x4c, 0xc0));
    expect_colour(false_colour(n_dot_l, 0.0f), hex(0xdd, 0xdd, 0xdd));  // the terminator is the grey middle
    expect_colour(false_colour(n_dot_l, 1.0f), hex(0xb4, 0x04, 0x26));
    const Legend f_att{ColourMap::viridis, 0.0f, 4.0f, "f_att", false};
    expect_colour(false_colour(f_att, 2.0f), hex(0x21, 0x91, 0x8c));
}

TEST(FalseColour, TheOverflowIsBlackWhereNothingExceedsOne) {
    const Legend overflow{ColourMap::viridis, 0.0f, 0.5f, "excess", true};
    expect_colour(false_colour(overflow, 0.0f), glm::vec3(0.0f));
    expect_colour(false_colour(overflow, -0.7f), glm::vec3(0.0f));
    expect_colour(false_colour(overflow, 0.25f), hex(0x21, 0x91, 0x8c));
    expect_colour(false_colour(overflow, 0.5f), hex(0xfd, 0xe7, 0x25));
    // An empty range: anything above lo is the map's end.
    const Legend empty{ColourMap::viridis, 0.0f, 0.0f, "excess", true};
    expect_colour(false_colour(empty, 0.0f), glm::vec3(0.0f));
    expect_colour(false_colour(empty, 0.1f), hex(0xfd, 0xe7, 0x25));
}

TEST(ViewLegend, EachFieldHasItsMapAndRange) {
    const ViewSpec n_dot_l{ViewKind::term, {TermKind::n_dot_l, 1}};
    const std::optional<Legend> a = view_legend(n_dot_l, SpecularModel::phong, 0.3f);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->map, ColourMap::cool_warm);
    EXPECT_EQ(a->lo, -1.0f);
    EXPECT_EQ(a->hi, 1.0f);
    EXPECT_EQ(a->label, "N·L, light 2");
    EXPECT_EQ(view_legend({ViewKind::term, {TermKind::spec_cos, 0}}, SpecularModel::phong, 0.0f)->label, "R·V, light 1");
    EXPECT_EQ(view_legend({ViewKind::term, {TermKind::spec_cos, 0}}, SpecularModel::blinn_phong, 0.0f)->label, "N·H, light 1");
    // f_att is capped at 1 by default, and may exceed it without the cap.
    EXPECT_EQ(view_legend({ViewKind::term, {TermKind::f_att, 0}}, SpecularModel::phong, 0.5f)->hi, 1.0f);
    EXPECT_EQ(view_legend({ViewKind::term, {TermKind::f_att, 0}}, SpecularModel::phong, 2.5f)->hi, 2.5f);
    EXPECT_EQ(view_legend({ViewKind::term, {TermKind::spot, 0}}, SpecularModel::phong, 0.2f)->hi, 1.0f);
    const std::optional<Legend> overflow = view_legend({ViewKind::overflow, {}}, SpecularModel::phong, 0.75f);
    ASSERT_TRUE(overflow);
    EXPECT_EQ(overflow->hi, 0.75f);
    EXPECT_TRUE(overflow->black_at_or_below_lo);
    EXPECT_FALSE(view_legend({}, SpecularModel::phong, 1.0f));
    EXPECT_FALSE(view_legend({ViewKind::term, {TermKind::diffuse, 0}}, SpecularModel::phong, 1.0f));
    EXPECT_FALSE(view_legend({ViewKind::term, {TermKind::normal, 0}}, SpecularModel::phong, 1.0f));
}

TEST(ViewSpec, NamesRoundTripAndPerLightViewsFitTheLights) {
    for (const char* name : {"combined", "overflow", "diffuse", "normal", "n_dot_l2", "spot0"}) {
        const std::optional<ViewSpec> view = parse_view(name);
        ASSERT_TRUE(view) << name;
        EXPECT_EQ(view_name(*view), name);
    }
    EXPECT_FALSE(parse_view("diffuse2"));
    EXPECT_FALSE(parse_view("everything"));
    const ViewSpec n_dot_l5{ViewKind::term, {TermKind::n_dot_l, 5}};
    EXPECT_EQ(fit_view(n_dot_l5, 2).term.light, 1u);
    EXPECT_EQ(fit_view(n_dot_l5, 0), ViewSpec{});  // no light to show: the combined image
    EXPECT_EQ(fit_view({ViewKind::term, {TermKind::diffuse, 3}}, 0), (ViewSpec{ViewKind::term, {TermKind::diffuse, 0}}));
    // The switch's order: view_choices()[k] is what key k+1 picks.
    EXPECT_EQ(view_choices().size(), 12u);
    EXPECT_EQ(make_view(view_choices()[2], 4), (ViewSpec{ViewKind::term, {TermKind::diffuse, 0}}));
    EXPECT_EQ(make_view(view_choices()[6], 4), (ViewSpec{ViewKind::term, {TermKind::n_dot_l, 4}}));
    EXPECT_EQ(view_choice_index({ViewKind::term, {TermKind::spot, 3}}), 9u);
}

TEST(TermViewBytes, ColourTermsNormalsAndFieldsOnAHandMadeImage) {
    // Two pixels: a surface and the background.
    const std::vector<std::uint8_t> covered = {1, 0};
    TermImage diffuse{{TermKind::diffuse, 0}, "diffuse", 3, {0.4f, 1.6f, 0.2f, 0.9f, 0.9f, 0.9f}};
    std::vector<std::uint8_t> rgb(6, 7);
    write_term_bytes(diffuse, covered, 2, 0.5f, std::nullopt, 0, 2, rgb);
    // round(255 * v * 0.5): 0.2 -> 51, 0.8 -> 204, 0.1 -> 25.5 + 0.5 -> 26; background black.
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{51, 204, 26, 0, 0, 0}));
    write_term_bytes(diffuse, covered, 2, 1.0f, std::nullopt, 0, 2, rgb);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{102, 255, 51, 0, 0, 0}));  // 1.6 clamps to 255

    TermImage normal{{TermKind::normal, 0}, "normal", 3, {0.0f, -1.0f, 1.0f, 0.0f, 0.0f, 1.0f}};
    write_term_bytes(normal, covered, 2, 1.0f, std::nullopt, 0, 2, rgb);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{128, 0, 255, 0, 0, 0}));  // 0.5 + 0.5 n: 0.5 -> 128

    TermImage n_dot_l{{TermKind::n_dot_l, 0}, "n_dot_l0", 1, {0.0f, 1.0f}};
    const Legend legend{ColourMap::cool_warm, -1.0f, 1.0f, "N·L", false};
    write_term_bytes(n_dot_l, covered, 2, 1.0f, legend, 0, 2, rgb);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{0xdd, 0xdd, 0xdd, 0, 0, 0}));
    // Only the columns asked for are written.
    std::vector<std::uint8_t> right(6, 7);
    write_term_bytes(n_dot_l, {1, 1}, 2, 1.0f, legend, 1, 2, right);
    EXPECT_EQ(right, (std::vector<std::uint8_t>{7, 7, 7, 0xb4, 0x04, 0x26}));
}

TEST(TermViewBytes, OverflowShowsTheLargestChannelsExcess) {
    Image radiance(3, 1);
    radiance.at(0, 0) = {1.5f, 0.2f, 0.2f};  // excess 0.5: the largest
    radiance.at(1, 0) = {0.9f, 1.0f, 0.3f};  // exactly 1: nothing exceeds
    radiance.at(2, 0) = {0.1f, 1.25f, 0.1f};
    EXPECT_FLOAT_EQ(largest_excess(radiance), 0.5f);
    const Legend legend = *view_legend({ViewKind::overflow, {}}, SpecularModel::phong, largest_excess(radiance));
    std::vector<std::uint8_t> rgb(9);
    write_overflow_bytes(radiance, legend, 0, 3, rgb);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{0xfd, 0xe7, 0x25, 0, 0, 0, 0x21, 0x91, 0x8c}));
}

TEST(Histogram, BinsOfAHandMadeImage) {
    Image image(2, 2);
    image.at(0, 0) = {0.0f, 0.5f, 1.0f};
    image.at(1, 0) = {0.99f, 1.0f, 1.5f};
    image.at(0, 1) = {2.0f, 3.0f, -0.1f};
    image.at(1, 1) = {0.03125f, 0.0312f, 1.96875f};
    Histogram h;
    h.add(image, 0, 2);
    EXPECT_EQ(h.pixels, 4u);
    // Bin k holds [k/32, (k+1)/32); >= 2 goes to the last bin, below 0 to the first.
    const auto expect_bins = [&](int c, std::map<int, std::uint32_t> want) {
        for (int k = 0; k < Histogram::kBins; ++k) EXPECT_EQ(h.counts[c][k], want.count(k) ? want[k] : 0u) << c << " bin " << k;
    };
    expect_bins(0, {{0, 1}, {31, 1}, {63, 1}, {1, 1}});   // 0, 0.99 (31.68), 2.0, 0.03125 (exactly 1)
    expect_bins(1, {{16, 1}, {32, 1}, {63, 1}, {0, 1}});  // 0.5, 1.0, 3.0, 0.0312 (0.998)
    expect_bins(2, {{32, 1}, {48, 1}, {0, 1}, {63, 1}});  // 1.0, 1.5, -0.1, 1.96875 (63)
    EXPECT_EQ(h.above_one[0], 1u);  // 2.0
    EXPECT_EQ(h.above_one[1], 1u);  // 3.0; 1.0 is not changed by the clamp
    EXPECT_EQ(h.above_one[2], 2u);  // 1.5, 1.96875
    EXPECT_EQ(h.largest[1], 3.0f);
    EXPECT_EQ(h.peak(), 1u);

    Histogram right;
    right.add(image, 1, 2);  // one column: two pixels
    EXPECT_EQ(right.pixels, 2u);
    EXPECT_EQ(right.counts[2][48], 1u);
    EXPECT_EQ(right.counts[2][63], 1u);
    EXPECT_EQ(right.counts[2][32], 0u);
}

}  // namespace
}  // namespace shadelab
