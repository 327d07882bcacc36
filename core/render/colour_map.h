// False colour for the scalar views of the preview (docs/editor.md, "Views"): two
// colour maps, and the legend that ties a value range to one of them.
//
// viridis (matplotlib's, perceptually uniform and readable in grey and by the common
// colour-vision deficiencies) shows fields with a natural zero: f_att, the spot factor,
// the overflow. The cosines N·L and R·V / N·H are signed, and their sign is the point:
// the terminator N·L = 0 is where diffuse light ends. A diverging map (Moreland's
// cool-warm, also matplotlib's "coolwarm") puts 0 at its light grey middle, negative
// values in blue and positive in red, so the sign reads at a glance.
#pragma once

#include <glm/vec3.hpp>

#include <string>

namespace shadelab {

enum class ColourMap { viridis, cool_warm };

// The map's colour at t in [0, 1] (t outside is clamped; NaN gives the t = 0 end), as
// display values in [0, 1]: the bytes are round(255 value), like every display pixel.
// Each map is 9 stops of its published table at t = k/8, interpolated linearly.
glm::vec3 colour_map(ColourMap map, float t);

// What a false-colour view shows: `lo` maps to the start of `map`, `hi` to its end.
struct Legend {
    ColourMap map = ColourMap::viridis;
    float lo = 0.0f, hi = 1.0f;
    std::string label;            // what the values are, e.g. "N·L, light 1"
    bool black_at_or_below_lo = false;  // the overflow view: black where nothing exceeds 1
};

// The colour `value` has under `legend`. When hi <= lo every value above lo takes the
// map's end.
glm::vec3 false_colour(const Legend& legend, float value);

}  // namespace shadelab
