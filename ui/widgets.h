// The widgets every panel is made of: colour fields with per-channel numbers,
// a logarithmic slider, function plots, tooltips. Each takes the panel
// context, which remembers the name of the last edit (the undo history's
// label) and, when asked, where each widget was drawn (tests, --dump-layout).
#pragma once

#include "core/model/fields.h"
#include "core/model/model.h"

#include <imgui.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::ui {

struct WidgetRect {
    std::string label;
    ImVec2 min, max;  // screen pixels
};

struct PanelContext {
    std::string edit_label;                  // names the edit a panel made last
    std::vector<WidgetRect>* layout = nullptr;  // when set, every labelled widget's rectangle

    void edited(std::string_view label) { edit_label = label; }
    // Records the last item's rectangle under `label` (when layout is set).
    void place(std::string_view label);
};

// Shows `text` as a tooltip while the last item is hovered and no widget is held.
void tooltip(const char* text);

// An RGB colour: a swatch with the colour picker, then the three channels as
// numbers (drag, or double-click / Ctrl+click to type) with three decimals.
// `max` is 1 for reflection coefficients; light colours may exceed 1.
bool color_field(PanelContext& ctx, const char* label, Color& color, double max, const char* help);

// A double: drag or type, clamped to [min, max].
bool number_field(PanelContext& ctx, const char* label, double& value, double min, double max, const char* format,
                  const char* help, float speed = 0.01f);
// Three doubles (a position or a direction).
bool vector_field(PanelContext& ctx, const char* label, Vec3& value, double min, double max, const char* help);
// A logarithmic slider with a typed entry beside it.
bool log_slider(PanelContext& ctx, const char* label, double& value, double min, double max, const char* help);
bool int_field(PanelContext& ctx, const char* label, int& value, int min, int max, const char* help);
bool checkbox(PanelContext& ctx, const char* label, bool& value, const char* help);

// What every single-item field does after drawing it: its tooltip, its place
// in the layout, and the edit's name for the undo history. Returns `changed`.
bool finish_field(PanelContext& ctx, const char* label, const char* help, bool changed);

// A combo over an enumeration's names (core/model/enum_names.h).
template <class E, class Table>
bool enum_combo(PanelContext& ctx, const char* label, E& value, const Table& table, const char* help) {
    bool changed = false;
    const char* current = "?";
    for (const auto& [v, name] : table)
        if (v == value) current = name.data();
    if (ImGui::BeginCombo(label, current)) {
        for (const auto& [v, name] : table) {
            const bool selected = v == value;
            if (ImGui::Selectable(name.data(), selected) && !selected) {
                value = v;
                changed = true;
            }
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    return finish_field(ctx, label, help, changed);
}

// The same widgets over a field of the table (core/model/fields.h): the range
// is the field's widget range, the tooltip its help, so that every value a
// widget can produce is one the loader accepts.
bool color_field(PanelContext& ctx, const char* label, Color& color, const Field& field);
bool number_field(PanelContext& ctx, const char* label, double& value, const Field& field, const char* format,
                  float speed = 0.01f);
bool vector_field(PanelContext& ctx, const char* label, Vec3& value, const Field& field);
bool log_slider(PanelContext& ctx, const char* label, double& value, const Field& field);
// `shape` raises the minimum where the field says so (a torus needs 3 segments).
bool int_field(PanelContext& ctx, const char* label, int& value, const Field& field,
               MeshShape shape = MeshShape::sphere);
bool checkbox(PanelContext& ctx, const char* label, bool& value, const Field& field);

template <class E>
bool enum_combo(PanelContext& ctx, const char* label, E& value, const Field& field) {
    return enum_combo(ctx, label, value, EnumNames<E>::table, std::string(field.help).c_str());
}

// A plot of y = f(x) for x in [x0, x1], y in [y0, y1], with an optional
// vertical marker at `marker` (NaN for none), a caption under it.
void plot_function(const char* id, const std::function<float(float)>& f, float x0, float x1, float y0, float y1,
                   float marker, const char* caption, ImVec2 size);

// A heading inside a panel.
void section(const char* title);

}  // namespace shadelab::ui
