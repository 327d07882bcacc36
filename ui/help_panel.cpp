// Help (F1): the shortcuts and the equations the renderer evaluates.
#include "ui/panels.h"
#include "ui/shortcuts.h"

namespace shadelab::ui {

void help_contents() {
    section("Shortcuts");
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        const char* keys[][2] = {
            {"Ctrl+Z", "undo"},
            {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
            {"Ctrl+S", "save the preset (Save as when it has no file yet)"},
            {"Ctrl+Shift+S", "save as"},
            {"Ctrl+O", "open a preset"},
            {"Ctrl+E", "export (glTF, glb, MTL, PNG)"},
            {"Ctrl+Q", "quit (asks first when there are unsaved changes)"},
            {"Enter / Escape in a question", "its first answer / cancel"},
            {"F1", "this help"},
            {"left-drag on the preview", "orbit the camera"},
            {"wheel on the preview", "zoom"},
            {"right-drag on the preview", "move the selected light"},
            {"double-click or Ctrl+click a number", "type a value"},
        };
        for (const auto& k : keys) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(k[0]);
            ImGui::TableSetColumnIndex(1);
            ImGui::TextUnformatted(k[1]);
        }
        for (const ShortcutRow& row : view_shortcut_rows()) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(row.keys);
            ImGui::TableSetColumnIndex(1);
            ImGui::TextUnformatted(row.what);
        }
        ImGui::EndTable();
    }
    section("The illumination equation (per RGB channel)");
    ImGui::TextUnformatted("I = La·ka + Σ_lights f_att·[ Ld·kd·max(N·L, 0) + Ls·ks·spec ]");
    ImGui::BulletText("Phong:        spec = max(R·V, 0)^n,  R = 2(N·L)N − L");
    ImGui::BulletText("Blinn-Phong:  spec = max(N·H, 0)^n,  H = (L + V) / |L + V|");
    ImGui::BulletText("spec = 0 wherever N·L <= 0");
    ImGui::BulletText("f_att = min(1 / (c1 + c2·d + c3·d²), 1) for point lights, 1 for directional");
    ImGui::BulletText("V: to the eye from each point (local viewer) or one direction (infinite)");
    ImGui::BulletText("overflow: clamp each channel to [0,1], or divide the image by its largest value");
    section("Shading models");
    ImGui::BulletText("flat: one evaluation per polygon at its centroid, face normal");
    ImGui::BulletText("Gouraud: evaluation at the vertices, colours interpolated");
    ImGui::BulletText("Phong: normals interpolated and renormalised, evaluation per pixel");
    ImGui::TextDisabled("Hover any parameter for its symbol and the term it enters; hover the preview for the inspector.");
}

}  // namespace shadelab::ui
