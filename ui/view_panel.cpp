// The view switch, the legend and the histogram, drawn with ImDrawList (ImGui 1.86 has
// no plotting library; ImGui::PlotHistogram draws one series, and the three channels
// read best overlaid on one axis).
#include "ui/view_panel.h"

#include "ui/widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace shadelab::ui {

namespace {

ImU32 to_colour(const glm::vec3& c, int alpha = 255) {
    const auto byte = [](float v) { return int(to_display_byte(v)); };
    return IM_COL32(byte(c.r), byte(c.g), byte(c.b), alpha);
}

std::string number(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", double(v));
    return text;
}

const char* choice_label(const ViewChoice& choice, SpecularModel model) {
    if (choice.kind == ViewKind::term && choice.term == TermKind::spec_cos)
        return model == SpecularModel::phong ? "R·V (Phong specular)" : "N·H (Blinn-Phong specular)";
    return choice.label;
}

}  // namespace

void choose_view(ViewState& state, std::size_t choice) {
    const std::vector<ViewChoice>& choices = view_choices();
    if (choice < choices.size()) state.view = make_view(choices[choice], state.light);
}

void step_view_light(ViewState& state, int step, std::size_t light_count) {
    if (light_count == 0) return;
    const long next = std::clamp(long(state.light) + step, 0L, long(light_count) - 1);
    state.light = std::size_t(next);
    if (per_light(state.view)) state.view.term.light = state.light;
}

bool view_switch(ViewState& state, const Scene& scene) {
    bool changed = false;
    const std::vector<ViewChoice>& choices = view_choices();
    const std::size_t current = view_choice_index(state.view);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11.0f);
    if (ImGui::BeginCombo("view", choice_label(choices[current], scene.render.specular_model))) {
        for (std::size_t i = 0; i < choices.size(); ++i) {
            if (ImGui::Selectable(choice_label(choices[i], scene.render.specular_model), i == current)) {
                choose_view(state, i);
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    tooltip("What the preview shows: the image, one term of the equation, a field as false colour, or the overflow "
            "(keys 1-9, 0, N, O; [ and ] change the light).");
    if (per_light(state.view) && !scene.lights.empty()) {
        ImGui::SameLine();
        int light = int(std::min(state.light, scene.lights.size() - 1)) + 1;
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
        if (ImGui::SliderInt("light", &light, 1, int(scene.lights.size()))) {
            state.light = std::size_t(light - 1);
            state.view.term.light = state.light;
            changed = true;
        }
    }
    ImGui::SameLine();
    changed |= ImGui::Checkbox("histogram", &state.histogram);
    tooltip("The R, G and B values of the image before the clamp, with the clamp point 1.0 marked (key H).");
    return changed;
}

float view_strip_height(bool legend, bool histogram) {
    const float line = ImGui::GetTextLineHeightWithSpacing();
    float h = 0.0f;
    if (legend) h += 16.0f + 2.0f * line;
    if (histogram) h += 90.0f + 2.0f * line;
    return h;
}

void draw_legend(ImDrawList* draw, ImVec2 at, ImVec2 size, const Legend& legend) {
    constexpr int kSteps = 64;
    const float step = size.x / kSteps;
    for (int i = 0; i < kSteps; ++i) {
        // Each step shows the map at its centre, so the bar is the map the image uses.
        const float t = (float(i) + 0.5f) / kSteps;
        const ImVec2 a(at.x + i * step, at.y), b(at.x + (i + 1) * step + 0.5f, at.y + size.y);
        draw->AddRectFilled(a, b, to_colour(colour_map(legend.map, t)));
    }
    draw->AddRect(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(200, 200, 200, 160));
    const ImU32 ink = ImGui::GetColorU32(ImGuiCol_Text);
    const float y = at.y + size.y + 2.0f;
    const std::string lo = number(legend.lo), hi = number(legend.hi);
    draw->AddText(ImVec2(at.x, y), ink, lo.c_str());
    draw->AddText(ImVec2(at.x + size.x - ImGui::CalcTextSize(hi.c_str()).x, y), ink, hi.c_str());
    if (legend.lo < 0.0f && legend.hi > 0.0f) {
        const float x0 = at.x + size.x * (-legend.lo / (legend.hi - legend.lo));
        draw->AddLine(ImVec2(x0, at.y + size.y), ImVec2(x0, at.y + size.y + 4.0f), ink);
        draw->AddText(ImVec2(x0 - ImGui::CalcTextSize("0").x * 0.5f, y), ink, "0");
    }
}

void draw_histogram(ImDrawList* draw, ImVec2 at, ImVec2 size, const Histogram& histogram) {
    draw->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(16, 16, 20, 255));
    const std::uint32_t peak = histogram.peak();
    const float bin_w = size.x / Histogram::kBins;
    // A log count axis: the background's one tall bin would flatten every other bin.
    const float top = std::log1p(float(std::max<std::uint32_t>(peak, 1)));
    const ImU32 channel_colour[3] = {IM_COL32(255, 80, 80, 255), IM_COL32(80, 230, 80, 255), IM_COL32(90, 140, 255, 255)};
    for (int c = 0; c < 3; ++c) {
        ImVec2 points[2 * Histogram::kBins];
        for (int k = 0; k < Histogram::kBins; ++k) {
            const float h = std::log1p(float(histogram.counts[c][k])) / top * (size.y - 2.0f);
            const float y = at.y + size.y - h;
            points[2 * k] = ImVec2(at.x + k * bin_w, y);
            points[2 * k + 1] = ImVec2(at.x + (k + 1) * bin_w, y);
        }
        draw->AddPolyline(points, 2 * Histogram::kBins, channel_colour[c], ImDrawFlags_None, 1.5f);
    }
    // The clamp point: everything right of it is changed by the clamp (or the normalisation).
    const float clamp_x = at.x + size.x * (1.0f / Histogram::kTop);
    draw->AddLine(ImVec2(clamp_x, at.y), ImVec2(clamp_x, at.y + size.y), IM_COL32(255, 210, 90, 230), 1.5f);
    draw->AddRect(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(200, 200, 200, 120));
    const ImU32 ink = ImGui::GetColorU32(ImGuiCol_Text);
    const float y = at.y + size.y + 2.0f;
    draw->AddText(ImVec2(at.x, y), ink, "0");
    draw->AddText(ImVec2(clamp_x - ImGui::CalcTextSize("1.0 clamp").x * 0.5f, y), IM_COL32(255, 210, 90, 255), "1.0 clamp");
    draw->AddText(ImVec2(at.x + size.x - ImGui::CalcTextSize(">=2").x, y), ink, ">=2");
}

void view_strip(const std::optional<Legend>& legend, const std::optional<Histogram>& histogram) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float width = std::min(ImGui::GetContentRegionAvail().x, 420.0f);
    if (legend) {
        ImGui::TextUnformatted(legend->label.c_str());
        ImGui::SameLine();
        ImGui::TextDisabled(legend->map == ColourMap::viridis ? "(viridis)" : "(cool-warm: blue < 0 < red)");
        if (legend->black_at_or_below_lo) {
            ImGui::SameLine();
            ImGui::TextDisabled(legend->hi > 0.0f ? "black: no channel exceeds 1" : "no channel exceeds 1");
        }
        const ImVec2 at = ImGui::GetCursorScreenPos();
        draw_legend(draw, at, ImVec2(width, 16.0f), *legend);
        ImGui::Dummy(ImVec2(width, 16.0f + ImGui::GetTextLineHeightWithSpacing()));
    }
    if (histogram) {
        const double pixels = double(std::max<std::uint64_t>(histogram->pixels, 1));
        ImGui::Text("histogram (log count)  above 1:  R %.1f%%  G %.1f%%  B %.1f%%   largest %s %s %s",
                    100.0 * histogram->above_one[0] / pixels, 100.0 * histogram->above_one[1] / pixels,
                    100.0 * histogram->above_one[2] / pixels, number(histogram->largest[0]).c_str(),
                    number(histogram->largest[1]).c_str(), number(histogram->largest[2]).c_str());
        const ImVec2 at = ImGui::GetCursorScreenPos();
        draw_histogram(draw, at, ImVec2(width, 90.0f), *histogram);
        ImGui::Dummy(ImVec2(width, 90.0f + ImGui::GetTextLineHeightWithSpacing()));
    }
}

}  // namespace shadelab::ui
