#include "editor/cli/render_aov.h"

#include "core/render/renderer.h"
#include "editor/cli/render_plan.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace shadelab::cli {

namespace {

// The names --aov knows, without a light's index (docs/cli.md).
constexpr std::string_view kWholeImage[] = {"emission", "ambient", "diffuse", "specular", "global_ambient", "normal", "combined"};
constexpr std::string_view kPerLight[] = {"light", "n_dot_l", "spec_cos", "f_att", "spot"};

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string known_names() {
    std::string list;
    for (std::string_view n : kWholeImage) list += (list.empty() ? "" : ", ") + std::string(n);
    for (std::string_view n : kPerLight) list += ", " + std::string(n) + "<i>";
    return list + "; <i> counts scene.lights from 0";
}

// The good name nearest `name`: its light index kept (or 0) for a per-light term.
std::string nearest(std::string_view name) {
    std::size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    const std::string_view stem = name.substr(0, digits);
    const std::string index = digits < name.size() ? std::string(name.substr(digits)) : "0";
    std::string best;
    std::size_t best_distance = std::string_view::npos;
    for (std::string_view n : kWholeImage)
        if (const std::size_t d = edit_distance(name, n); d < best_distance) best_distance = d, best = n;
    for (std::string_view n : kPerLight)
        if (const std::size_t d = edit_distance(stem, n); d < best_distance) best_distance = d, best = std::string(n) + index;
    return best;
}

float to_unit(float v) { return std::clamp(v, 0.0f, 1.0f); }

}  // namespace

TermRequest parse_aov_list(const std::string& list) {
    TermRequest request;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t comma = std::min(list.find(',', begin), list.size());
        const std::string name = list.substr(begin, comma - begin);
        begin = comma + 1;
        if (name == kCombinedAov) continue;
        const std::optional<TermSpec> spec = parse_term(name);
        if (!spec) {
            if (name.empty()) throw UsageError("--aov " + list + ": an empty name (the list is comma-separated: ambient,diffuse)");
            throw UsageError("--aov " + list + ": no term named '" + name + "'; did you mean " + nearest(name) +
                             "? (terms: " + known_names() + ")");
        }
        if (std::find(request.terms.begin(), request.terms.end(), *spec) != request.terms.end())
            throw UsageError("--aov " + list + ": " + name + " is named twice");
        request.terms.push_back(*spec);
    }
    return request;
}

std::string check_aov_lights(const TermRequest& request, const Scene& scene) {
    for (const TermSpec& spec : request.terms) {
        const bool per_light = spec.kind == TermKind::light || spec.kind == TermKind::n_dot_l || spec.kind == TermKind::spec_cos ||
                               spec.kind == TermKind::f_att || spec.kind == TermKind::spot;
        if (!per_light || spec.light < scene.lights.size()) continue;
        const std::size_t count = scene.lights.size();
        return "--aov " + term_name(spec) + ": the scene has " + std::to_string(count) + (count == 1 ? " light" : " lights") +
               (count == 0 ? std::string() : " (counted from 0: the last is " + std::to_string(count - 1) + ")") +
               ", field scene.lights";
    }
    return {};
}

Image term_radiance_image(const TermRender& render, const TermImage& term) {
    Image image(render.width, render.height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) image.pixels[i][c] = term.pixels[i * term.channels + std::min(c, term.channels - 1)];
    return image;
}

Image term_display_image(const TermRender& render, const TermImage& term, Overflow overflow) {
    Image image = term_radiance_image(render, term);
    switch (term.spec.kind) {
        case TermKind::n_dot_l:
        case TermKind::spec_cos:
        case TermKind::normal:
            // Signed values in [-1, 1] to [0, 1]: 0.5 is a zero.
            for (std::size_t i = 0; i < image.pixels.size(); ++i)
                for (int c = 0; c < 3; ++c)
                    image.pixels[i][c] = render.covered[i] ? to_unit(0.5f + 0.5f * image.pixels[i][c]) : 0.0f;
            return image;
        case TermKind::f_att:
        case TermKind::spot:
            for (glm::vec3& p : image.pixels)
                for (int c = 0; c < 3; ++c) p[c] = to_unit(p[c]);
            return image;
        default:
            apply_overflow_in_place(image, overflow);  // a colour term is shown as the combined image is
            return image;
    }
}

std::vector<NamedChannel> exr_channels(const TermRender& render) {
    std::vector<NamedChannel> channels;
    const float* combined = &render.combined.pixels.data()->x;
    for (int c = 0; c < 3; ++c) channels.push_back({std::string(1, "RGB"[c]), combined + c, 3});
    for (const TermImage& term : render.terms) {
        const char* suffixes = term.channels == 1 ? "Y" : term.spec.kind == TermKind::normal ? "XYZ" : "RGB";
        for (int c = 0; c < term.channels; ++c)
            channels.push_back({term.name + "." + suffixes[c], term.pixels.data() + c, term.channels});
    }
    return channels;
}

}  // namespace shadelab::cli
