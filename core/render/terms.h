// The terms of the illumination equation as images (docs/model.md, "The terms as images"):
// what `shadelab render --aov` writes and the editor's term views show.
//
// A term render draws the same frame as Renderer::render, through the same projection,
// clipping, binning and z-buffer (a fourth policy, core/render/term_shading.h), and
// evaluates each term on its own with the shading model's own rule: flat once per face,
// Gouraud at each vertex with every term interpolated separately, Phong at each pixel.
#pragma once

#include "core/model/mesh.h"
#include "core/model/model.h"
#include "core/render/image.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class Renderer;

// One term image. Colour terms are RGB; scalar fields are one channel.
enum class TermKind {
    emission,        // RGB: ke
    ambient,         // RGB: La ka + sum over lights of f_att spot La,i ka
    diffuse,         // RGB: sum over lights of f_att spot Ld kd max(N.L, 0)
    specular,        // RGB: sum over lights of f_att spot Ls ks spec
    global_ambient,  // RGB: La ka alone
    light,           // RGB: one light alone, f_att spot [La,i ka + Ld kd max(N.L, 0) + Ls ks spec]
    n_dot_l,         // 1 channel, one light: N.L, unclamped, in [-1, 1]
    spec_cos,        // 1 channel, one light: R.V (Phong specular) or N.H (Blinn-Phong), unclamped
    f_att,           // 1 channel, one light: the attenuation (1 for directional lights)
    spot,            // 1 channel, one light: the spot factor (1 for lights without a cone)
    normal,          // 3 channels: the unit normal N the equation used, x y z in [-1, 1]
};

struct TermSpec {
    TermKind kind = TermKind::diffuse;
    std::size_t light = 0;  // light, n_dot_l, spec_cos, f_att, spot: an index into scene.lights
    bool operator==(const TermSpec&) const = default;
};

// The terms to render, in the order the result lists them.
struct TermRequest {
    std::vector<TermSpec> terms;
};

// 3 for the colour terms and the normal, 1 for the scalar fields.
int term_channels(TermKind kind);
// The term's name, as --aov and EXR channel prefixes spell it: "emission", "ambient",
// "diffuse", "specular", "global_ambient", "normal", and with the light's index into
// scene.lights (0-based) "light0", "n_dot_l0", "spec_cos0", "f_att0", "spot0".
std::string term_name(const TermSpec& spec);
// The inverse of term_name; nullopt for any other text.
std::optional<TermSpec> parse_term(std::string_view name);

struct TermImage {
    TermSpec spec;
    std::string name;   // term_name(spec)
    int channels = 3;   // term_channels(spec.kind)
    std::vector<float> pixels;  // width * height * channels, interleaved, row 0 at the top
    float at(int x, int y, int c, int width) const { return pixels[(std::size_t(y) * width + x) * channels + c]; }
};

struct TermRender {
    int width = 0, height = 0;
    // ((emission + ambient) + diffuse) + specular per channel in float, where a surface is;
    // the background elsewhere: Renderer::render's image, up to the rounding of a scalar
    // rather than a batched evaluation (docs/model.md).
    Image combined;
    // 1 where a surface is, 0 where the background is (every term is 0 there).
    std::vector<std::uint8_t> covered;
    std::vector<TermImage> terms;  // as requested, in the request's order
};

// The request asks for a light that scene.lights does not have.
struct TermRequestError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// Renders the requested terms of `mesh` made of `material` in `scene`, with `renderer`'s
// buffers and threads (its depth() is this frame's afterwards; its image is untouched).
// A disabled light's images are 0. Throws TermRequestError for a light index out of range.
TermRender render_terms(Renderer& renderer, const Material& material, const Scene& scene, const Mesh& mesh,
                        const TermRequest& request);

}  // namespace shadelab
