// Lights: the global ambient La and the list of point and directional lights.
#include "core/model/fields.h"
#include "core/shading/illumination.h"
#include "ui/panels.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

namespace shadelab::ui {

namespace {

void light_list(PanelContext& ctx, Scene& scene, LightsPanelState& state) {
    std::vector<Light>& lights = scene.lights;
    const float list_height = ImGui::GetFrameHeightWithSpacing() * float(std::clamp<std::size_t>(lights.size(), 3, 8));
    if (ImGui::BeginChild("light list", ImVec2(0, list_height), true)) {
        for (std::size_t i = 0; i < lights.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            Light& light = lights[i];
            if (ImGui::Checkbox("##enabled", &light.enabled)) ctx.edited(light.enabled ? "enable light" : "disable light");
            tooltip(std::string(preset_field("scene.lights[].enabled").help).c_str());
            ImGui::SameLine();
            char name[64];
            std::snprintf(name, sizeof name, "Light %zu  ·  %s", i + 1, enum_name(light.type).data());
            if (ImGui::Selectable(name, state.selected == int(i))) state.selected = int(i);
            ImGui::PopID();
        }
    }
    ImGui::EndChild();

    const bool has_selection = state.selected >= 0 && state.selected < int(lights.size());
    ImGui::BeginDisabled(double(lights.size()) >= preset_field("scene.lights").max);
    if (ImGui::Button("Add")) {
        lights.push_back(Light{});
        state.selected = int(lights.size()) - 1;
        ctx.edited("add light");
    }
    ctx.place("add light");
    tooltip("Add a white point light.");
    ImGui::SameLine();
    if (ImGui::Button("Duplicate") && has_selection) {
        lights.insert(lights.begin() + state.selected + 1, lights[state.selected]);
        ++state.selected;
        ctx.edited("duplicate light");
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has_selection);
    if (ImGui::Button("Remove") && has_selection) {
        lights.erase(lights.begin() + state.selected);
        state.selected = std::min(state.selected, int(lights.size()) - 1);
        ctx.edited("remove light");
    }
    ctx.place("remove light");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has_selection || state.selected == 0);
    if (ImGui::ArrowButton("up", ImGuiDir_Up)) {
        std::swap(lights[state.selected], lights[state.selected - 1]);
        --state.selected;
        ctx.edited("move light up");
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has_selection || state.selected + 1 >= int(lights.size()));
    if (ImGui::ArrowButton("down", ImGuiDir_Down)) {
        std::swap(lights[state.selected], lights[state.selected + 1]);
        ++state.selected;
        ctx.edited("move light down");
    }
    ImGui::EndDisabled();
}

void light_editor(PanelContext& ctx, Light& light) {
    enum_combo(ctx, "type", light.type, preset_field("scene.lights[].type"));
    const bool positional = light.type != LightType::directional;
    if (positional) {
        vector_field(ctx, "position", light.position, preset_field("scene.lights[].position"));
    } else {
        vector_field(ctx, "direction", light.direction, preset_field("scene.lights[].direction"));
    }
    color_field(ctx, "La,i", light.ambient, preset_field("scene.lights[].ambient"));
    color_field(ctx, "Ld", light.diffuse, preset_field("scene.lights[].diffuse"));
    color_field(ctx, "Ls", light.specular, preset_field("scene.lights[].specular"));
    number_field(ctx, "intensity", light.intensity, preset_field("scene.lights[].intensity"), "%.3f", 0.01f);

    if (light.type == LightType::spot) {
        section("Spot  spot = max(−L·D, 0)^e inside the cone");
        vector_field(ctx, "D", light.spot_direction, preset_field("scene.lights[].spot_direction"));
        bool cone = light.spot_cutoff != kSpotCutoffOff;
        if (ImGui::Checkbox("cone", &cone)) {
            light.spot_cutoff = cone ? 45.0 : kSpotCutoffOff;  // 180: no cone, as OpenGL's GL_SPOT_CUTOFF
            ctx.edited("spot cone");
        }
        // The widget offers (0, 90]; 180 is the checkbox's.
        if (cone) number_field(ctx, "cutoff", light.spot_cutoff, preset_field("scene.lights[].spot_cutoff"), "%.1f", 0.5f);
        number_field(ctx, "e", light.spot_exponent, preset_field("scene.lights[].spot_exponent"), "%.1f", 0.5f);
    }

    if (!positional) return;
    section("Attenuation  f_att = min(1 / (c1 + c2·d + c3·d²), 1)");
    Attenuation& a = light.attenuation;
    number_field(ctx, "c1", a.c1, preset_field("scene.lights[].attenuation.c1"), "%.3f", 0.01f);
    number_field(ctx, "c2", a.c2, preset_field("scene.lights[].attenuation.c2"), "%.4f", 0.002f);
    number_field(ctx, "c3", a.c3, preset_field("scene.lights[].attenuation.c3"), "%.4f", 0.001f);
    // The light's distance to the object, which sits at the origin.
    const float d = static_cast<float>(glm::length(light.position));
    const float range = std::max(10.0f, 2.0f * d);
    const float c1 = float(a.c1), c2 = float(a.c2), c3 = float(a.c3);
    char caption[96];
    std::snprintf(caption, sizeof caption, "f_att(d), d from 0 to %.0f; marker: this light at d = %.2f, f_att = %.3f", range, d,
                  attenuation(c1, c2, c3, d));
    plot_function("f_att", [=](float x) { return attenuation(c1, c2, c3, x); }, 0.0f, range, 0.0f, 1.05f, d, caption,
                  ImVec2(0, ImGui::GetFontSize() * 5.0f));
}

}  // namespace

void lights_panel(PanelContext& ctx, Scene& scene, LightsPanelState& state) {
    section("Ambient");
    color_field(ctx, "La", scene.ambient, preset_field("scene.ambient"));
    section("Lights");
    light_list(ctx, scene, state);
    if (state.selected >= 0 && state.selected < int(scene.lights.size())) {
        ImGui::PushID(state.selected);
        char title[32];
        std::snprintf(title, sizeof title, "Light %d", state.selected + 1);
        section(title);
        // Name the undo step after the light: "Light 2 c1".
        std::string before = std::move(ctx.edit_label);
        ctx.edit_label.clear();
        light_editor(ctx, scene.lights[state.selected]);
        ctx.edit_label = ctx.edit_label.empty() ? std::move(before) : std::string(title) + " " + ctx.edit_label;
        ImGui::PopID();
    } else {
        ImGui::TextDisabled("No light selected.");
    }
}

}  // namespace shadelab::ui
