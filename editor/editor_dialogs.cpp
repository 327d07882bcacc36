// The modal dialogs (open, save as, save to a file, unsaved changes, restore
// after a crash, a file changed on disk by another writer), the notice of such
// a change, and the Help and Log windows.
#include "editor/editor.h"

#include "core/formats/preset_io.h"
#include "ui/theme.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <utility>

namespace shadelab::editor {

void Editor::after_unsaved_check(std::function<void()> then) {
    if (!session_.document().dirty()) {
        then();
        return;
    }
    dialogs_.after_unsaved = std::move(then);
    dialogs_.show(Dialogs::Kind::unsaved);
}

void Editor::reload_from_disk() {
    if (session_.reload()) autosave_.saved = session_.document().model();
    dialogs_.file_changed = session_.file_changed_on_disk();
}

void Editor::draw_dialogs() {
    using Kind = Dialogs::Kind;
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    // The current dialog as a modal in the middle of the window, opened once.
    const auto begin_modal = [this, centre](const char* name, ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize) {
        if (!dialogs_.opened) {
            ImGui::OpenPopup(name);
            dialogs_.opened = true;
        }
        ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
        if (!(flags & ImGuiWindowFlags_AlwaysAutoResize))
            ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36.0f, 0), ImGuiCond_Appearing);
        return ImGui::BeginPopupModal(name, nullptr, flags);
    };
    const auto close = [this] {
        dialogs_.show(Kind::none);
        ImGui::CloseCurrentPopup();
    };
    const float button = ImGui::GetFontSize() * 7.0f;
    const auto cancel_pressed = [button] {
        return ImGui::Button("Cancel", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE);
    };
    // Cancel in a question an action waits on (quit, open): the action is dropped too.
    const auto cancel_question = [&] {
        if (!cancel_pressed()) return;
        dialogs_.after_unsaved = nullptr;
        close();
    };
    ui::FileBrowser& browser = dialogs_.browser;
    Document& document = session_.document();
    Log& log = session_.log();
    switch (dialogs_.shown) {
        case Kind::none: break;
        case Kind::save_as: {
            if (begin_modal("Save preset as")) {
                ImGui::Text("Save into your library (%s) as:", session_.library().user_dir().string().c_str());
                if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
                ImGui::SetNextItemWidth(ImGui::GetFontSize() * 24.0f);
                const bool enter = ImGui::InputText("##name", &dialogs_.save_as_name, ImGuiInputTextFlags_EnterReturnsTrue);
                const std::optional<std::string> problem = preset_name_problem(dialogs_.save_as_name);
                if (problem) ImGui::TextColored(ui::kErrorColour, "%s", problem->c_str());
                ImGui::BeginDisabled(problem.has_value());
                if ((ImGui::Button("Save", ImVec2(button, 0)) || enter) && !problem) {
                    ui::PresetAction save_as;
                    save_as.kind = ui::PresetAction::Kind::save_as;
                    save_as.new_name = dialogs_.save_as_name;
                    run_preset_action(save_as);
                    if (!document.dirty()) close();
                }
                ImGui::EndDisabled();
                ImGui::SameLine();
                if (ImGui::Button("To a file…", ImVec2(button, 0))) {
                    close();
                    dialogs_.shown = Kind::save_file;
                    browser.file_name = dialogs_.save_as_name + ".json";
                }
                ImGui::SameLine();
                cancel_question();
                ImGui::EndPopup();
            }
            break;
        }
        case Kind::open:
        case Kind::save_file: {
            const bool opening = dialogs_.shown == Kind::open;
            if (begin_modal(opening ? "Open preset" : "Save preset to a file", ImGuiWindowFlags_None)) {
                // A glTF asset opens too: its materials become presets (Session::open_gltf).
                browser.extensions = opening ? std::vector<std::string>{".json", ".gltf", ".glb"} : std::vector<std::string>{".json"};
                browser.must_exist = opening;
                std::optional<std::filesystem::path> chosen = ui::file_browser(browser, ImGui::GetFontSize() * 16.0f);
                if (!browser.error.empty()) ImGui::TextColored(ui::kErrorColour, "%s", browser.error.c_str());
                if (ImGui::Button(opening ? "Open" : "Save", ImVec2(button, 0)) && !browser.file_name.empty())
                    chosen = browser.chosen();
                ImGui::SameLine();
                const bool cancel = cancel_pressed();
                if (chosen) {
                    if (opening) {
                        if (!std::filesystem::is_regular_file(*chosen)) {
                            browser.error = chosen->string() + ": no such file";
                        } else {
                            open_preset(*chosen);
                            close();
                        }
                    } else {
                        std::filesystem::path target = *chosen;
                        if (target.extension() != ".json") target += ".json";
                        session_.save_to(target);
                        close();
                    }
                } else if (cancel) {
                    close();
                }
                ImGui::EndPopup();
            }
            break;
        }
        case Kind::unsaved: {
            if (begin_modal("Unsaved changes")) {
                ImGui::Text("%s has unsaved changes. Save them first?", document.name().c_str());
                if (ImGui::Button("Save", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ENTER, false)) {
                    close();
                    save();  // an untitled document asks for a name; the action then follows the save
                    if (!document.dirty() && dialogs_.after_unsaved) std::exchange(dialogs_.after_unsaved, nullptr)();
                }
                ImGui::SameLine();
                if (ImGui::Button("Discard", ImVec2(button, 0))) {
                    close();
                    if (dialogs_.after_unsaved) std::exchange(dialogs_.after_unsaved, nullptr)();
                }
                ImGui::SameLine();
                cancel_question();
                ImGui::EndPopup();
            }
            break;
        }
        case Kind::changed_on_disk: {
            if (begin_modal("File changed on disk")) {
                ImGui::Text("%s was changed by another program since you opened or saved it.",
                            document.path().string().c_str());
                ImGui::TextUnformatted("Reload it (your unsaved edits are lost), or overwrite it with your version?");
                if (ImGui::Button("Reload", ImVec2(button, 0))) {
                    close();
                    reload_from_disk();
                }
                ImGui::SameLine();
                if (ImGui::Button("Overwrite", ImVec2(button, 0))) {
                    close();
                    session_.save(true);
                    dialogs_.file_changed = false;
                }
                ImGui::SameLine();
                cancel_question();
                ImGui::EndPopup();
            }
            break;
        }
        case Kind::restore: {
            if (begin_modal("Restore unsaved work?")) {
                const Autosave& autosave = autosave_.autosave;
                ImGui::TextUnformatted("Shadelab did not exit cleanly last time. Its autosaved work can be restored.");
                ImGui::TextDisabled("%s", autosave.file().string().c_str());
                if (ImGui::Button("Restore", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ENTER, false)) {
                    try {
                        document.restore(parse_preset(*autosave_.crashed_work, autosave.file().string()));
                        log.info("Restored the autosaved work of the last session");
                    } catch (const PresetError& e) {
                        log.error(std::string("cannot restore: ") + e.what());
                    }
                    autosave_.crashed_work.reset();
                    close();
                }
                ImGui::SameLine();
                if (ImGui::Button("Discard", ImVec2(button, 0))) {
                    autosave_.crashed_work.reset();
                    close();
                }
                ImGui::EndPopup();
            }
            break;
        }
    }

    // Not a modal: the notice waits beside the work until it is answered.
    if (dialogs_.file_changed && !dialogs_.change_dismissed && dialogs_.shown == Kind::none) {
        ImGui::SetNextWindowPos(ImVec2(centre.x, ImGui::GetMainViewport()->WorkPos.y + ImGui::GetFrameHeight() * 2),
                                ImGuiCond_Appearing, ImVec2(0.5f, 0.0f));
        if (ImGui::Begin("Changed on disk", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
            ImGui::TextColored(ui::kErrorColour, "%s was changed by another program.", document.path().filename().string().c_str());
            if (ImGui::Button("Reload", ImVec2(button, 0))) reload_from_disk();
            ImGui::SameLine();
            if (ImGui::Button("Keep mine", ImVec2(button, 0))) dialogs_.change_dismissed = true;
        }
        ImGui::End();
    }

    if (dialogs_.show_help) {
        ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
        ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 38.0f, ImGui::GetFontSize() * 30.0f), ImGuiCond_Appearing);
        if (ImGui::Begin("Help", &dialogs_.show_help, ImGuiWindowFlags_NoCollapse)) ui::help_contents();
        ImGui::End();
    }
    if (dialogs_.show_log) {
        ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 40.0f, ImGui::GetFontSize() * 16.0f), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Log", &dialogs_.show_log)) {
            for (const Log::Entry& e : log.entries()) {
                if (e.level == Log::Level::error) {
                    ImGui::TextColored(ui::kErrorColour, "error: %s", e.text.c_str());
                } else {
                    ImGui::TextUnformatted(e.text.c_str());
                }
            }
        }
        ImGui::End();
    }
}

}  // namespace shadelab::editor
