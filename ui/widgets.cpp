#include "ui/widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace shadelab::ui {

void PanelContext::place(std::string_view label) {
    if (layout) layout->push_back({std::string(label), ImGui::GetItemRectMin(), ImGui::GetItemRectMax()});
}

void tooltip(const char* text) {
    // Not while a widget is held: a dragged field's own help would cover its neighbours.
    if (text && *text && ImGui::IsItemHovered() && !ImGui::IsAnyItemActive()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

bool color_field(PanelContext& ctx, const char* label, Color& color, double max, const char* help) {
    ImGui::PushID(label);
    bool changed = false;
    float rgb[3] = {float(color.r), float(color.g), float(color.b)};
    ImGuiColorEditFlags flags = ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel | ImGuiColorEditFlags_Float;
    if (max > 1.0) flags |= ImGuiColorEditFlags_HDR;
    if (ImGui::ColorEdit3("##swatch", rgb, flags)) {
        for (int c = 0; c < 3; ++c) color[c] = std::clamp(double(rgb[c]), 0.0, max);
        changed = true;
    }
    tooltip(help);
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - ImGui::GetStyle().ItemInnerSpacing.x);
    const double min = 0.0;
    if (ImGui::DragScalarN("##channels", ImGuiDataType_Double, &color[0], 3, 0.002f, &min, &max, "%.3f",
                           ImGuiSliderFlags_AlwaysClamp))
        changed = true;
    tooltip(help);
    ctx.place(label);
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    tooltip(help);
    ImGui::PopID();
    if (changed) ctx.edited(label);
    return changed;
}

bool finish_field(PanelContext& ctx, const char* label, const char* help, bool changed) {
    tooltip(help);
    ctx.place(label);
    if (changed) ctx.edited(label);
    return changed;
}

bool number_field(PanelContext& ctx, const char* label, double& value, double min, double max, const char* format,
                  const char* help, float speed) {
    return finish_field(ctx, label, help,
                        ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &min, &max, format,
                                          ImGuiSliderFlags_AlwaysClamp));
}

bool vector_field(PanelContext& ctx, const char* label, Vec3& value, double min, double max, const char* help) {
    return finish_field(ctx, label, help,
                        ImGui::DragScalarN(label, ImGuiDataType_Double, &value[0], 3, 0.02f, &min, &max, "%.2f",
                                           ImGuiSliderFlags_AlwaysClamp));
}

bool log_slider(PanelContext& ctx, const char* label, double& value, double min, double max, const char* help) {
    ImGui::PushID(label);
    const float typed_width = ImGui::GetFontSize() * 4.5f;
    const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - typed_width - spacing);
    bool changed = ImGui::SliderScalar("##slider", ImGuiDataType_Double, &value, &min, &max, "%.1f",
                                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    tooltip(help);
    ctx.place(label);
    ImGui::SameLine(0, spacing);
    ImGui::SetNextItemWidth(typed_width);
    double typed = value;
    if (ImGui::InputScalar("##typed", ImGuiDataType_Double, &typed, nullptr, nullptr, "%.2f")) {
        if (std::isfinite(typed)) {
            value = std::clamp(typed, min, max);
            changed = true;
        }
    }
    tooltip(help);
    ImGui::SameLine(0, spacing);
    ImGui::TextUnformatted(label);
    ImGui::PopID();
    if (changed) ctx.edited(label);
    return changed;
}

bool int_field(PanelContext& ctx, const char* label, int& value, int min, int max, const char* help) {
    return finish_field(ctx, label, help, ImGui::DragInt(label, &value, 0.25f, min, max, "%d", ImGuiSliderFlags_AlwaysClamp));
}

bool checkbox(PanelContext& ctx, const char* label, bool& value, const char* help) {
    return finish_field(ctx, label, help, ImGui::Checkbox(label, &value));
}

namespace {

// The field's help as a C string: the table's views are not NUL-terminated.
std::string help_of(const Field& field) { return std::string(field.help); }

}  // namespace

bool color_field(PanelContext& ctx, const char* label, Color& color, const Field& field) {
    return color_field(ctx, label, color, widget_interval(field).max, help_of(field).c_str());
}

bool number_field(PanelContext& ctx, const char* label, double& value, const Field& field, const char* format,
                  float speed) {
    const FieldInterval range = widget_interval(field);
    return number_field(ctx, label, value, range.min, range.max, format, help_of(field).c_str(), speed);
}

bool vector_field(PanelContext& ctx, const char* label, Vec3& value, const Field& field) {
    const FieldInterval range = widget_interval(field);
    const Vec3 before = value;
    const bool changed = vector_field(ctx, label, value, range.min, range.max, help_of(field).c_str());
    // The loader refuses [0, 0, 0] for such a field (a direction): the drag stops short of it.
    if (changed && field.nonzero && value == Vec3(0.0)) value = before;
    return changed && !(value == before);
}

bool log_slider(PanelContext& ctx, const char* label, double& value, const Field& field) {
    const FieldInterval range = widget_interval(field);
    return log_slider(ctx, label, value, range.min, range.max, help_of(field).c_str());
}

bool int_field(PanelContext& ctx, const char* label, int& value, const Field& field, MeshShape shape) {
    const FieldInterval range = widget_interval(field, shape);
    return int_field(ctx, label, value, int(range.min), int(range.max), help_of(field).c_str());
}

bool checkbox(PanelContext& ctx, const char* label, bool& value, const Field& field) {
    return checkbox(ctx, label, value, help_of(field).c_str());
}

void plot_function(const char* id, const std::function<float(float)>& f, float x0, float x1, float y0, float y1,
                   float marker, const char* caption, ImVec2 size) {
    ImGui::PushID(id);
    if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##plot", size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    draw->AddRectFilled(origin, end, ImGui::GetColorU32(ImGuiCol_FrameBg), ImGui::GetStyle().FrameRounding);
    const auto to_screen = [&](float x, float y) {
        const float u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);
        return ImVec2(origin.x + u * size.x, end.y - std::clamp(v, 0.0f, 1.0f) * size.y);
    };
    constexpr int kSamples = 96;
    ImVec2 points[kSamples];
    for (int i = 0; i < kSamples; ++i) {
        const float x = x0 + (x1 - x0) * float(i) / (kSamples - 1);
        points[i] = to_screen(x, f(x));
    }
    draw->AddPolyline(points, kSamples, ImGui::GetColorU32(ImGuiCol_PlotLines), 0, 1.5f);
    if (std::isfinite(marker) && marker >= x0 && marker <= x1) {
        const ImVec2 top = to_screen(marker, y1), bottom = to_screen(marker, y0);
        draw->AddLine(top, bottom, ImGui::GetColorU32(ImGuiCol_PlotHistogram), 1.5f);
        draw->AddCircleFilled(to_screen(marker, f(marker)), 3.5f, ImGui::GetColorU32(ImGuiCol_PlotHistogram));
    }
    if (ImGui::IsItemHovered()) {
        const float x = x0 + (ImGui::GetIO().MousePos.x - origin.x) / size.x * (x1 - x0);
        ImGui::SetTooltip("x = %.3g   y = %.4g", x, f(x));
    }
    if (caption) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", caption);
        ImGui::PopStyleColor();
    }
    ImGui::PopID();
}

void section(const char* title) {
    ImGui::Spacing();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_PlotHistogram));
    ImGui::TextUnformatted(title);
    ImGui::PopStyleColor();
    ImGui::Separator();
}

}  // namespace shadelab::ui
