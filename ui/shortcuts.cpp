#include "ui/shortcuts.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace shadelab::ui {

Command shortcut_command() {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) return Command::help;
    if (!io.KeyCtrl || io.WantTextInput) return Command::none;
    const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, true); };
    if (pressed(GLFW_KEY_Z)) return io.KeyShift ? Command::redo : Command::undo;
    if (pressed(GLFW_KEY_Y)) return Command::redo;
    if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) return io.KeyShift ? Command::save_as : Command::save;
    if (ImGui::IsKeyPressed(GLFW_KEY_O, false)) return Command::open;
    if (ImGui::IsKeyPressed(GLFW_KEY_E, false)) return Command::export_;
    if (ImGui::IsKeyPressed(GLFW_KEY_Q, false)) return Command::quit;
    return Command::none;
}

}  // namespace shadelab::ui
