#include "core/render/term_view.h"

#include "core/render/display.h"

#include <algorithm>

namespace shadelab {

const std::vector<ViewChoice>& view_choices() {
    static const std::vector<ViewChoice> choices = {
        {ViewKind::combined, TermKind::diffuse, "combined"},
        {ViewKind::term, TermKind::ambient, "ambient"},
        {ViewKind::term, TermKind::diffuse, "diffuse"},
        {ViewKind::term, TermKind::specular, "specular"},
        {ViewKind::term, TermKind::emission, "emission"},
        {ViewKind::term, TermKind::light, "light alone"},
        {ViewKind::term, TermKind::n_dot_l, "N·L"},
        {ViewKind::term, TermKind::spec_cos, "R·V / N·H"},
        {ViewKind::term, TermKind::f_att, "f_att"},
        {ViewKind::term, TermKind::spot, "spot factor"},
        {ViewKind::term, TermKind::normal, "normals"},
        {ViewKind::overflow, TermKind::diffuse, "overflow"},
    };
    return choices;
}

ViewSpec make_view(const ViewChoice& choice, std::size_t light) {
    ViewSpec view;
    view.kind = choice.kind;
    if (choice.kind == ViewKind::term) view.term = {choice.term, light};
    view = fit_view(view, std::size_t(-1));  // normalises the light of non-per-light views
    return view;
}

std::size_t view_choice_index(const ViewSpec& view) {
    const std::vector<ViewChoice>& choices = view_choices();
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i].kind == view.kind && (view.kind != ViewKind::term || choices[i].term == view.term.kind)) return i;
    return 0;
}

std::string view_name(const ViewSpec& view) {
    switch (view.kind) {
        case ViewKind::combined: return "combined";
        case ViewKind::overflow: return "overflow";
        case ViewKind::term: break;
    }
    return term_name(view.term);
}

std::optional<ViewSpec> parse_view(std::string_view name) {
    if (name == "combined") return ViewSpec{};
    if (name == "overflow") return ViewSpec{ViewKind::overflow, {}};
    if (const std::optional<TermSpec> term = parse_term(name)) return ViewSpec{ViewKind::term, *term};
    return std::nullopt;
}

namespace {

bool per_light_kind(TermKind kind) {
    return kind == TermKind::light || kind == TermKind::n_dot_l || kind == TermKind::spec_cos || kind == TermKind::f_att ||
           kind == TermKind::spot;
}

}  // namespace

bool per_light(const ViewSpec& view) { return view.kind == ViewKind::term && per_light_kind(view.term.kind); }

ViewSpec fit_view(ViewSpec view, std::size_t light_count) {
    if (view.kind != ViewKind::term) return {view.kind, {}};
    if (!per_light_kind(view.term.kind)) {
        view.term.light = 0;
        return view;
    }
    if (light_count == 0) return {};
    view.term.light = std::min(view.term.light, light_count - 1);
    return view;
}

bool colour_view(const ViewSpec& view) {
    if (view.kind != ViewKind::term) return view.kind == ViewKind::combined;
    return term_channels(view.term.kind) == 3 && view.term.kind != TermKind::normal;
}

std::optional<Legend> view_legend(const ViewSpec& view, SpecularModel specular_model, float largest) {
    if (view.kind == ViewKind::overflow) return Legend{ColourMap::viridis, 0.0f, largest, "max(R,G,B) - 1", true};
    if (view.kind != ViewKind::term || term_channels(view.term.kind) != 1) return std::nullopt;
    const std::string light = ", light " + std::to_string(view.term.light + 1);
    switch (view.term.kind) {
        case TermKind::n_dot_l: return Legend{ColourMap::cool_warm, -1.0f, 1.0f, "N·L" + light, false};
        case TermKind::spec_cos:
            return Legend{ColourMap::cool_warm, -1.0f, 1.0f, (specular_model == SpecularModel::phong ? "R·V" : "N·H") + light,
                          false};
        case TermKind::f_att: return Legend{ColourMap::viridis, 0.0f, std::max(1.0f, largest), "f_att" + light, false};
        case TermKind::spot: return Legend{ColourMap::viridis, 0.0f, 1.0f, "spot factor" + light, false};
        default: return std::nullopt;
    }
}

float largest_value(const TermImage& term) {
    float largest = 0.0f;
    for (float v : term.pixels) largest = std::max(largest, v);
    return largest;
}

float largest_excess(const Image& radiance) {
    float largest = 0.0f;
    for (const glm::vec3& p : radiance.pixels) largest = std::max({largest, p.x - 1.0f, p.y - 1.0f, p.z - 1.0f});
    return largest;
}

void write_term_bytes(const TermImage& term, const std::vector<std::uint8_t>& covered, int width, float scale,
                      const std::optional<Legend>& legend, int x0, int x1, std::vector<std::uint8_t>& rgb,
                      ColorSpace space) {
    const std::size_t height = width > 0 ? term.pixels.size() / (std::size_t(width) * term.channels) : 0;
    const bool normal = term.spec.kind == TermKind::normal;
    for (std::size_t y = 0; y < height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = y * width + x;
            glm::vec3 display(0.0f);
            if (covered[i]) {
                const float* p = &term.pixels[i * term.channels];
                if (term.channels == 1 && legend) {
                    display = false_colour(*legend, p[0]);
                } else if (normal) {
                    display = 0.5f + 0.5f * glm::vec3(p[0], p[1], p[2]);  // docs/editor.md: normals as colours
                } else {
                    // A colour term is radiance, shown as the preview shows it: the overflow
                    // factor, then the colour space's bytes (docs/model.md, "What the numbers are").
                    display = glm::vec3(p[0], p[1], p[2]) * scale;
                    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = display_byte(display[c], space);
                    continue;
                }
            }
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = to_display_byte(display[c]);
        }
}

void write_overflow_bytes(const Image& radiance, const Legend& legend, int x0, int x1, std::vector<std::uint8_t>& rgb) {
    for (int y = 0; y < radiance.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = std::size_t(y) * radiance.width + x;
            const glm::vec3& p = radiance.pixels[i];
            const glm::vec3 display = false_colour(legend, std::max({p.x, p.y, p.z}) - 1.0f);
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = to_display_byte(display[c]);
        }
}

}  // namespace shadelab
