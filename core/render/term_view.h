// What the editor's preview shows (docs/editor.md, "Views"): the combined image, one
// term of core/render/terms.h, or the overflow; and the display pixels of each, GUI-free
// so that tests check them without a window.
#pragma once

#include "core/model/model.h"
#include "core/render/colour_map.h"
#include "core/render/image.h"
#include "core/render/terms.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

enum class ViewKind { combined, term, overflow };

struct ViewSpec {
    ViewKind kind = ViewKind::combined;  // the default: the preview as it always is
    TermSpec term;                       // ViewKind::term only
    bool operator==(const ViewSpec&) const = default;
};

// The views the switch offers, in its order (per-light ones for light `light`).
struct ViewChoice {
    ViewKind kind;
    TermKind term;      // ViewKind::term only
    const char* label;  // as the switch shows it
};
const std::vector<ViewChoice>& view_choices();
ViewSpec make_view(const ViewChoice& choice, std::size_t light);
// The index into view_choices() of `view` (0 when none matches).
std::size_t view_choice_index(const ViewSpec& view);

// "combined", "overflow", or the term's name (term_name): --view spells views so.
std::string view_name(const ViewSpec& view);
std::optional<ViewSpec> parse_view(std::string_view name);

// Whether the view is of one light (light alone, N·L, R·V / N·H, f_att, spot).
bool per_light(const ViewSpec& view);
// The view as a scene with `light_count` lights can show it: a light past the end is the
// last light, and with no lights a per-light view is the combined image.
ViewSpec fit_view(ViewSpec view, std::size_t light_count);

// The colour terms and the combined image go through the preview's overflow rule; the
// normal shows 0.5 + 0.5 N; the scalar fields and the overflow are false colour.
bool colour_view(const ViewSpec& view);

// The legend of a false-colour view, nullopt for the others. `largest` is the largest
// value the view has (f_att may exceed 1 without the cap; the overflow's largest excess).
// N·L and the specular cosine: cool-warm over [-1, 1]; f_att: viridis over
// [0, max(1, largest)]; spot: viridis over [0, 1]; overflow: viridis over
// [0, largest excess], black where no channel exceeds 1.
std::optional<Legend> view_legend(const ViewSpec& view, SpecularModel specular_model, float largest);

// The largest value of a one-channel term image (0 for none).
float largest_value(const TermImage& term);
// The largest excess over 1 of any channel of `radiance`: max(channel) - 1, 0 if none.
float largest_excess(const Image& radiance);

// Columns [x0, x1) of a term view's display bytes into `rgb` (3 per pixel, rows of
// `width`, already sized). Colour terms: display_byte(value * scale, space), where `scale` is
// the combined image's overflow factor (1 for clamp, 1/largest for normalise), so a term
// is on the preview's scale. Normal: 0.5 + 0.5 N where a surface is. Scalar fields:
// false_colour(legend) where a surface is. The background is black.
void write_term_bytes(const TermImage& term, const std::vector<std::uint8_t>& covered, int width, float scale,
                      const std::optional<Legend>& legend, int x0, int x1, std::vector<std::uint8_t>& rgb,
                      ColorSpace space = ColorSpace::classic);
// Columns [x0, x1) of the overflow view: false_colour(legend, max(channel) - 1).
void write_overflow_bytes(const Image& radiance, const Legend& legend, int x0, int x1, std::vector<std::uint8_t>& rgb);

}  // namespace shadelab
