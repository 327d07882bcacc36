// The preview's view switch, the false-colour legend and the histogram of the shown
// image's channels (docs/editor.md, "Views"). The pixels come from the render worker;
// these only draw them.
#pragma once

#include "core/model/model.h"
#include "core/render/colour_map.h"
#include "core/render/histogram.h"
#include "core/render/term_view.h"

#include <imgui.h>

#include <cstddef>
#include <optional>

namespace shadelab::ui {

struct ViewState {
    ViewSpec view;           // what the preview shows; combined by default
    std::size_t light = 0;   // the per-light views' light (index into scene.lights)
    bool histogram = false;  // the histogram strip under the preview
};

// Sets the view to view_choices()[choice] for the state's light.
void choose_view(ViewState& state, std::size_t choice);
// Steps the per-light views' light by `step`, within the scene's lights.
void step_view_light(ViewState& state, int step, std::size_t light_count);

// The switch: a combo of the views (R·V or N·H by the scene's specular model), the light
// for the per-light views, and the histogram toggle. Returns true when anything changed.
bool view_switch(ViewState& state, const Scene& scene);

// Height the strip under the preview needs for a legend and/or a histogram.
float view_strip_height(bool legend, bool histogram);
// The strip: the colour bar with its numeric ends, then the histogram.
void view_strip(const std::optional<Legend>& legend, const std::optional<Histogram>& histogram);

// A colour bar `size` big at `at` with `legend`'s ends written under it.
void draw_legend(ImDrawList* draw, ImVec2 at, ImVec2 size, const Legend& legend);
// The three channels' bins as overlaid steps, on a log count axis, with the clamp point
// 1.0 marked; `size` is the plot's area.
void draw_histogram(ImDrawList* draw, ImVec2 at, ImVec2 size, const Histogram& histogram);

}  // namespace shadelab::ui
