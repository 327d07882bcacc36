// A bare ImGui context with no window and no GPU (as imgui's example_null):
// the test sets io.MousePos / io.MouseDown itself (Debian's 1.86 input API).
#pragma once

#include "ui/widgets.h"

#include <imgui.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace shadelab::test {

class HeadlessImGui {
public:
    HeadlessImGui() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(1280, 800);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);  // the atlas must be built before NewFrame
    }
    ~HeadlessImGui() { ImGui::DestroyContext(); }

    // One frame: `body` draws inside a 560 x 780 window at the origin.
    // `after` runs once the frame has ended (where the editor commits undo steps).
    void frame(const std::function<void()>& body, const std::function<void()>& after = {}) {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(560, 780));
        ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
        body();
        ImGui::End();
        ImGui::Render();
        if (after) after();
    }

    void mouse(float x, float y, bool left_down) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(x, y);
        io.MouseDown[0] = left_down;
    }

    // The rectangle the panel recorded for `label` in the last frame.
    static ui::WidgetRect find(const std::vector<ui::WidgetRect>& layout, const std::string& label) {
        for (const ui::WidgetRect& r : layout)
            if (r.label == label) return r;
        throw std::runtime_error("no widget labelled " + label);
    }
};

}  // namespace shadelab::test
