// The menu bar, the commands it and the shortcuts run, and the status bar.
#include "editor/editor.h"

#include "ui/theme.h"
#include "ui/widgets.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace shadelab::editor {

void Editor::draw_menu_bar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open preset…", "Ctrl+O")) run_command(Command::open);
        // The other materials of the glTF asset last opened (each opens as unsaved work).
        const std::vector<Preset>& imported = session_.gltf_materials();
        if (!imported.empty() && ImGui::BeginMenu("glTF materials")) {
            for (std::size_t i = 0; i < imported.size(); ++i)
                if (ImGui::MenuItem((imported[i].name + "##gltf" + std::to_string(i)).c_str()))
                    after_unsaved_check([this, i] {
                        session_.open_gltf_material(i);
                        autosave_.saved = session_.document().model();
                    });
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Save", "Ctrl+S")) run_command(Command::save);
        if (ImGui::MenuItem("Save as…", "Ctrl+Shift+S")) run_command(Command::save_as);
        if (ImGui::MenuItem("Export…", "Ctrl+E")) run_command(Command::export_);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) run_command(Command::quit);
        ImGui::EndMenu();
    }
    const Document& document = session_.document();
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, document.can_undo() || document.pending())) run_command(Command::undo);
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, document.can_redo())) run_command(Command::redo);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Wireframe overlay", nullptr, &panels_.preview.wireframe);
        ImGui::MenuItem("Log", nullptr, &dialogs_.show_log);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Shortcuts and equations", "F1")) dialogs_.show_help = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void Editor::draw_status_bar(float height) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x, viewport->WorkPos.y + viewport->WorkSize.y - height), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x, height), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("Status", nullptr, flags)) {
        if (const std::optional<RenderResult>& shown = view_.shown) {
            ImGui::Text("%s  ·  %.1f ms  ·  %d × %d  ·  %zu triangles  ·  %s",
                        view_.worker && view_.worker->busy() ? "rendering…" : "ready", shown->milliseconds, shown->width,
                        shown->height, shown->triangles, shown->coarse ? "coarse (1/4)" : "full resolution");
        } else {
            ImGui::TextUnformatted("rendering…");
        }
        ImGui::SameLine();
        ImGui::TextDisabled("  ·  UI %.1f ms/frame", loop_.frame_ms);
        ui::tooltip("Time the UI thread spent on the last frame (layout, texture upload, drawing); the render runs on the worker.");
        ImGui::SameLine();
        const Document& document = session_.document();
        ImGui::TextDisabled("  ·  %s%s", document.name().c_str(), document.dirty() ? " * (unsaved changes)" : "");
        if (const Log::Entry* entry = session_.log().recent(10.0)) {
            ImGui::SameLine();
            const bool error = entry->level == Log::Level::error;
            ImGui::TextColored(error ? ui::kErrorColour : ui::kOkColour, "  ·  %s", entry->text.c_str());
            if (ImGui::IsItemClicked()) dialogs_.show_log = true;
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void Editor::run_command(Command command) {
    if (command == Command::undo || command == Command::redo) panels_.panel.edit_label.clear();
    switch (command) {
        case Command::none: break;
        case Command::undo:
            session_.document().undo();
            schedule_autosave();
            break;
        case Command::redo:
            session_.document().redo();
            schedule_autosave();
            break;
        case Command::save: save(); break;
        case Command::save_as:
            dialogs_.show(Dialogs::Kind::save_as);
            dialogs_.save_as_name = sanitise_preset_name(session_.document().name());
            break;
        case Command::open: after_unsaved_check([this] { dialogs_.show(Dialogs::Kind::open); }); break;
        case Command::export_: panels_.select_tab = Tab::export_; break;
        case Command::help: dialogs_.show_help = !dialogs_.show_help; break;
        case Command::quit: request_close(); break;
    }
}

void Editor::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);  // the loop ends through loop_.exit, after asking
    if (!options_.screenshot.empty()) {
        loop_.exit = true;
        return;
    }
    after_unsaved_check([this] { loop_.exit = true; });
}

}  // namespace shadelab::editor
