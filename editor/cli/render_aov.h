// shadelab render --aov: the term names of the command line, checked, and the
// files a term render becomes (docs/cli.md, "The terms as images").
#pragma once

#include "core/formats/image_io.h"
#include "core/model/model.h"
#include "core/render/terms.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::cli {

// The name of the combined image among the --aov outputs ({aov} = combined).
inline constexpr const char* kCombinedAov = "combined";

// The comma-separated --aov list as a request, in its order; "combined" is
// accepted and adds nothing (the combined image is always written). Throws
// UsageError naming the bad name, with the nearest good one.
TermRequest parse_aov_list(const std::string& list);

// Empty when every light the request names is in `scene`; otherwise the message.
std::string check_aov_lights(const TermRequest& request, const Scene& scene);

// The display values (in [0,1]) a term's 8-bit file holds: colour terms by the scene's
// overflow rule, N.L and the specular cosine as (v + 1) / 2, f_att and spot as they are,
// the normal as 0.5 + 0.5 n; the background 0.
Image term_display_image(const TermRender& render, const TermImage& term, Overflow overflow);
// The linear values a float file (.exr, .hdr) of one term holds: a scalar as grey.
Image term_radiance_image(const TermRender& render, const TermImage& term);

// The channels of the multi-channel EXR: R, G, B (the combined radiance), then each
// term's: "ambient.R", "normal.X", a scalar as "n_dot_l0.Y". They point into `render`.
std::vector<NamedChannel> exr_channels(const TermRender& render);

}  // namespace shadelab::cli
