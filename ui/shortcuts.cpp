#include "ui/shortcuts.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <iterator>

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

namespace {

// The keys of view_choices() in its order: combined, ambient, diffuse, specular,
// emission, light alone, N·L, R·V / N·H, f_att, spot factor, normals, overflow.
constexpr int kViewKeys[] = {GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4, GLFW_KEY_5, GLFW_KEY_6,
                             GLFW_KEY_7, GLFW_KEY_8, GLFW_KEY_9, GLFW_KEY_0, GLFW_KEY_N, GLFW_KEY_O};

}  // namespace

ViewKey view_shortcut() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl || io.KeyAlt || io.KeySuper || io.WantTextInput) return {};
    for (std::size_t i = 0; i < std::size(kViewKeys); ++i)
        if (ImGui::IsKeyPressed(kViewKeys[i], false)) return {ViewKey::Action::view, i};
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET, true)) return {ViewKey::Action::previous_light, 0};
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, true)) return {ViewKey::Action::next_light, 0};
    if (ImGui::IsKeyPressed(GLFW_KEY_H, false)) return {ViewKey::Action::histogram, 0};
    return {};
}

const std::vector<ShortcutRow>& view_shortcut_rows() {
    static const std::vector<ShortcutRow> rows = {
        {"1", "view: combined (the image)"},
        {"2 3 4 5", "view: ambient, diffuse, specular, emission"},
        {"6", "view: the light alone"},
        {"7 8", "view: N·L, R·V or N·H (false colour)"},
        {"9 0", "view: f_att, spot factor (false colour)"},
        {"N", "view: normals"},
        {"O", "view: overflow (by how much a channel exceeds 1)"},
        {"[ ]", "the per-light views' light: previous, next"},
        {"H", "the histogram of R, G, B"},
    };
    return rows;
}

}  // namespace shadelab::ui
