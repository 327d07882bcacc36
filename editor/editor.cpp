#include "editor/editor.h"

#include "core/formats/mesh_source.h"
#include "core/formats/atomic_file.h"
#include "core/formats/image_io.h"
#include "core/formats/preset_io.h"
#include "core/render/renderer.h"
#include "editor/session/export_state.h"
#include "ui/theme.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>  // FindWindowByName: the side windows' sizes lay out the preview

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace shadelab::editor {

namespace {

constexpr const char* kControlsWindow = "Controls";
constexpr const char* kInspectorWindow = "Inspector";

Image image_from_bytes(const std::vector<std::uint8_t>& rgb, int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = glm::vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
    return image;
}

// The editor keeps a file mesh's path absolute while it edits (core/model/mesh.h):
// found from the folder of the preset it was read from, written relative to
// the folder it is saved into.
Preset found_from(Preset preset, const std::filesystem::path& preset_file) {
    if (preset.scene) preset.scene->mesh = mesh_found_from(preset.scene->mesh, preset_file.parent_path());
    return preset;
}

Preset relative_to(Preset preset, const std::filesystem::path& folder) {
    if (preset.scene) preset.scene->mesh = mesh_relative_to(preset.scene->mesh, folder);
    return preset;
}

}  // namespace

Editor::Editor(const AppOptions& options)
    : options_(options), config_dir_(config_directory()), autosave_(config_dir_), library_(PresetLibrary::from_environment()) {
    if (!options_.frame_log.empty()) frame_log_.emplace(options_.frame_log);  // first: it may throw
    std::vector<std::string> problems;
    settings_ = load_settings(config_dir_ / "settings.ini", &problems);
    for (const std::string& p : problems) log_.error(p);
    // A test or documentation run must not offer a restore dialog or open the last preset.
    const bool scripted = !options_.screenshot.empty();
    if (!scripted) {
        crashed_work_ = autosave_.crashed_work();
        try {
            autosave_.begin_session();
            autosaving_ = true;
        } catch (const std::exception& e) {
            log_.error(std::string("autosave disabled: ") + e.what());
        }
    }
    preview_state_.wireframe = settings_.wireframe;
    refresh_library();
    if (!options_.preset.empty()) {
        open_preset(options_.preset);
    } else if (!scripted && !settings_.last_preset.empty() && std::filesystem::exists(settings_.last_preset)) {
        open_preset(settings_.last_preset);
    }
    autosaved_ = document_.model();
    if (crashed_work_) dialog_ = Dialog::restore;
    browser_.directory = settings_.browse_directory.empty() ? std::filesystem::current_path()
                                                            : std::filesystem::path(settings_.browse_directory);
    export_.browser.directory = browser_.directory;
    export_.browser.file_name = document_.name() + ".png";
}

Editor::~Editor() = default;

void Editor::init_imgui(float content_scale) {
    ImGuiIO& io = ImGui::GetIO();
    ini_path_ = (config_dir_ / "imgui.ini").string();
    // A scripted run (--screenshot) shows the default layout and leaves the user's alone.
    io.IniFilename = options_.screenshot.empty() ? ini_path_.c_str() : nullptr;
    io.ConfigWindowsResizeFromEdges = true;
    const float scale = content_scale > 0.5f ? content_scale : 1.0f;
    if (!ui::load_fonts(scale).dejavu) log_.error(std::string(ui::kFontPath) + ": missing; using ImGui's own font (install fonts-dejavu-core)");
    ui::apply_theme(scale);
}

void Editor::attach(GLFWwindow* window) {
    window_ = window;
    texture_ = std::make_unique<PreviewTexture>();
    // The worker wakes the loop (glfwWaitEvents) when an image is ready.
    worker_ = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); });
    thumbnails_ = std::make_unique<ThumbnailRenderer>([] { glfwPostEmptyEvent(); });
    glfwSetWindowUserPointer(window, this);
    glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
        static_cast<Editor*>(glfwGetWindowUserPointer(w))->request_close();
    });
}

void Editor::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);  // the loop ends through exit_, after asking
    if (!options_.screenshot.empty()) {
        exit_ = true;
        return;
    }
    after_unsaved_check([this] { exit_ = true; });
}

void Editor::wait_for_events() {
    if (!options_.screenshot.empty() || frames_owed_ > 0) {
        glfwPollEvents();
    } else if (ImGui::GetIO().WantTextInput) {
        glfwWaitEventsTimeout(0.5);  // the text cursor blinks
    } else if (autosave_due_) {
        const double seconds = std::chrono::duration<double>(*autosave_due_ - std::chrono::steady_clock::now()).count();
        glfwWaitEventsTimeout(std::max(0.0, seconds));
    } else {
        glfwWaitEvents();
    }
    // Whatever woke us, ImGui needs a couple of frames to settle hover and layout.
    frames_owed_ = frames_owed_ > 0 ? frames_owed_ - 1 : 2;
}

// ---------------------------------------------------------------------------
// The frame

void Editor::draw() {
    const auto frame_start = std::chrono::steady_clock::now();
    receive_render();  // before the preview is laid out, so this frame shows the newest image
    receive_thumbnails();
    layout_.clear();
    panel_.layout = options_.dump_layout.empty() ? nullptr : &layout_;
    run_command(ui::shortcut_command());

    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    draw_menu_bar();
    const float status_height = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
    const float top = viewport->WorkPos.y, bottom = viewport->WorkPos.y + viewport->WorkSize.y - status_height;
    draw_controls(top, bottom);
    float left = viewport->WorkPos.x, right = viewport->WorkPos.x + viewport->WorkSize.x;
    if (ImGuiWindow* controls = ImGui::FindWindowByName(kControlsWindow)) left = controls->Pos.x + controls->Size.x;
    draw_side(top, bottom);
    if (ImGuiWindow* side = ImGui::FindWindowByName(kInspectorWindow)) right = side->Pos.x;
    draw_preview(left, top, right, bottom);
    draw_status_bar(status_height);
    draw_dialogs();

    // A finished edit (no widget is held any more) is one undo step, named
    // after the last widget that changed during it.
    if (!ImGui::IsAnyItemActive() && document_.commit(panel_.edit_label)) {
        panel_.edit_label.clear();
        schedule_autosave();
    }
    submit_render();
    autosave_if_due();

    // Only when it changes: setting the title is an X event, which would wake the loop.
    std::string title = "Shadelab — " + document_.name() + (document_.dirty() ? " *" : "");
    if (title != window_title_) {
        glfwSetWindowTitle(window_, title.c_str());
        window_title_ = std::move(title);
    }
    log_frame(frame_start);
    ++frames_drawn_;
}

void Editor::draw_menu_bar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open preset…", "Ctrl+O")) run_command(Command::open);
        if (ImGui::MenuItem("Save", "Ctrl+S")) run_command(Command::save);
        if (ImGui::MenuItem("Save as…", "Ctrl+Shift+S")) run_command(Command::save_as);
        if (ImGui::MenuItem("Export…", "Ctrl+E")) run_command(Command::export_);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) run_command(Command::quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, document_.can_undo() || document_.pending())) run_command(Command::undo);
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, document_.can_redo())) run_command(Command::redo);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Wireframe overlay", nullptr, &preview_state_.wireframe);
        ImGui::MenuItem("Log", nullptr, &show_log_);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Shortcuts and equations", "F1")) show_help_ = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void Editor::draw_controls(float top, float bottom) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    const float height = bottom - top;
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 27.0f, height), ImGuiCond_FirstUseEver);
    // The user resizes the width from the right edge; imgui.ini keeps it.
    ImGui::SetNextWindowSizeConstraints(ImVec2(ImGui::GetFontSize() * 18.0f, height),
                                        ImVec2(std::max(ImGui::GetFontSize() * 18.0f, viewport->WorkSize.x * 0.45f), height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin(kControlsWindow, nullptr, flags) && ImGui::BeginTabBar("panels")) {
        const auto tab = [this](const char* name, int index) {
            ImGuiTabItemFlags f = 0;
            if (select_tab_ == index) f |= ImGuiTabItemFlags_SetSelected;
            return ImGui::BeginTabItem(name, nullptr, f);
        };
        Model& model = document_.model();
        if (tab("Material", 0)) {
            ui::material_panel(panel_, model.material, model.scene.render.specular_model);
            ImGui::EndTabItem();
        }
        if (tab("Lights", 1)) {
            ui::lights_panel(panel_, model.scene, lights_state_);
            ImGui::EndTabItem();
        }
        if (tab("Render", 2)) {
            ui::render_panel(panel_, model.scene, render_state_);
            if (!mesh_error_.empty() && model.scene.mesh == mesh_spec_) {
                ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1));
                ImGui::TextWrapped("%s", mesh_error_.c_str());
                ImGui::PopStyleColor();
            }
            ImGui::EndTabItem();
        }
        if (tab("Presets", 3)) {
            const ui::PresetAction action = ui::presets_panel(
                panel_, presets_state_, entries_, [this](const LibraryEntry& e) { return thumbnail_for(e); }, library_name_,
                document_.dirty());
            run_preset_action(action);
            ImGui::EndTabItem();
        }
        if (tab("Compare", 4)) {
            ui::compare_panel(compare_, material_presets());
            if (compare_.mode == ui::CompareState::Mode::preset && !compare_.preset_name.empty() && !compare_.preset_material) {
                try {
                    compare_.preset_material = library_.load(compare_.preset_name).material.value_or(Material{});
                } catch (const std::exception& e) {
                    log_.error(e.what());
                    compare_.preset_name.clear();
                }
            }
            ImGui::EndTabItem();
        }
        if (tab("Export", 5)) {
            draw_export_panel();
            ImGui::EndTabItem();
        }
        select_tab_ = -1;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void Editor::draw_preview(float left, float top, float right, float bottom) {
    ImGui::SetNextWindowPos(ImVec2(left, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, right - left), std::max(1.0f, bottom - top)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 6));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollWithMouse |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("Preview", nullptr, flags)) {
        ImGui::Checkbox("wireframe", &preview_state_.wireframe);
        ui::tooltip("Overlay the mesh's front-facing polygons, to see Gouraud's artifacts against the mesh.");
        ImGui::SameLine();
        ImGui::TextDisabled("left-drag: orbit   wheel: zoom   right-drag: move light %d", lights_state_.selected + 1);
        ui::PreviewImage image;
        if (texture_ && texture_->id()) {
            image.texture = (ImTextureID)(intptr_t)texture_->id();
            image.texture_width = texture_->texture_width();
            image.texture_height = texture_->texture_height();
            image.image_width = texture_->image_width();
            image.image_height = texture_->image_height();
        }
        if (shown_ && shown_->request.compare) image.split = shown_->request.split;
        Model& model = document_.model();
        ui::preview_panel(panel_, model.scene, image, preview_state_, lights_state_.selected,
                          preview_state_.wireframe ? mesh_for(model.scene.mesh) : nullptr);
    }
    ImGui::End();
    ImGui::PopStyleVar();
    update_probe();
}

void Editor::draw_side(float top, float bottom) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    const float height = bottom - top;
    float width = ImGui::GetFontSize() * 22.0f;
    if (ImGuiWindow* side = ImGui::FindWindowByName(kInspectorWindow)) width = side->Size.x;
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - width, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(ImGui::GetFontSize() * 15.0f, height),
                                        ImVec2(std::max(ImGui::GetFontSize() * 15.0f, viewport->WorkSize.x * 0.4f), height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin(kInspectorWindow, nullptr, flags)) {
        const float history_height = std::max(ImGui::GetFontSize() * 6.0f, height * 0.3f);
        ui::section("Pixel inspector");
        if (ImGui::BeginChild("inspector", ImVec2(0, -history_height), false)) {
            const Model& probed = probed_model_ ? *probed_model_ : document_.model();
            ui::inspector_panel(probe_, probed.scene, shown_ ? shown_->display_scale[probe_side_] : 1.0f);
        }
        ImGui::EndChild();
        ui::section("History");
        if (ImGui::BeginChild("history", ImVec2(0, 0), true)) {
            std::vector<std::string> labels;
            for (const Document::Step& step : document_.history()) labels.push_back(step.label);
            if (auto step = ui::history_panel(labels, document_.current_step())) {
                document_.jump_to(*step);
                schedule_autosave();
            }
        }
        ImGui::EndChild();
    }
    ImGui::End();
}

void Editor::draw_status_bar(float height) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x, viewport->WorkPos.y + viewport->WorkSize.y - height), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x, height), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("Status", nullptr, flags)) {
        if (shown_) {
            ImGui::Text("%s  ·  %.1f ms  ·  %d × %d  ·  %zu triangles  ·  %s", worker_ && worker_->busy() ? "rendering…" : "ready",
                        shown_->milliseconds, shown_->width, shown_->height, shown_->triangles,
                        shown_->coarse ? "coarse (1/4)" : "full resolution");
        } else {
            ImGui::TextUnformatted("rendering…");
        }
        ImGui::SameLine();
        ImGui::TextDisabled("  ·  UI %.1f ms/frame", frame_ms_);
        ui::tooltip("Time the UI thread spent on the last frame (layout, texture upload, drawing); the render runs on the worker.");
        ImGui::SameLine();
        ImGui::TextDisabled("  ·  %s%s", document_.name().c_str(), document_.dirty() ? " * (unsaved changes)" : "");
        if (const Log::Entry* entry = log_.recent(10.0)) {
            ImGui::SameLine();
            const bool error = entry->level == Log::Level::error;
            ImGui::TextColored(error ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(0.55f, 0.85f, 0.55f, 1), "  ·  %s", entry->text.c_str());
            if (ImGui::IsItemClicked()) show_log_ = true;
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void Editor::draw_export_panel() {
    using ui::ExportFormat;
    if (auto path = ui::export_panel(export_, {ExportFormat::gltf, ExportFormat::glb, ExportFormat::mtl, ExportFormat::png}))
        export_to(*path);
}

void Editor::export_to(const std::filesystem::path& path) {
    const Preset preset = relative_to(document_.to_preset(), path.parent_path());
    const ExportChoice choice{export_.format, export_.include_mesh, export_.include_lights};
    try {
        const std::vector<std::string> warnings = export_state(path, preset, mesh_for(document_.model().scene.mesh), choice);
        export_.ok = true;
        export_.message = "Exported " + path.string();
        log_.info(export_.message);
        for (const std::string& w : warnings) {
            export_.message += "\nwarning: " + w;
            log_.error("warning: " + w);
        }
    } catch (const std::exception& e) {
        export_.ok = false;
        export_.message = std::string("Export failed: ") + e.what();
        log_.error(export_.message);
    }
}

void Editor::draw_dialogs() {
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    // The current dialog as a modal in the middle of the window, opened once.
    const auto begin_modal = [this, centre](const char* name, ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize) {
        if (!dialog_opened_) {
            ImGui::OpenPopup(name);
            dialog_opened_ = true;
        }
        ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
        if (!(flags & ImGuiWindowFlags_AlwaysAutoResize))
            ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36.0f, 0), ImGuiCond_Appearing);
        return ImGui::BeginPopupModal(name, nullptr, flags);
    };
    const auto close = [this] {
        dialog_ = Dialog::none;
        dialog_opened_ = false;
        ImGui::CloseCurrentPopup();
    };
    const float button = ImGui::GetFontSize() * 7.0f;
    const auto cancel_pressed = [button] {
        return ImGui::Button("Cancel", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE);
    };
    // Cancel in a question an action waits on (quit, open): the action is dropped too.
    const auto cancel_question = [&] {
        if (!cancel_pressed()) return;
        after_unsaved_ = nullptr;
        close();
    };
    switch (dialog_) {
        case Dialog::none: break;
        case Dialog::save_as: {
            if (begin_modal("Save preset as")) {
                ImGui::Text("Save into your library (%s) as:", library_.user_dir().string().c_str());
                if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
                ImGui::SetNextItemWidth(ImGui::GetFontSize() * 24.0f);
                const bool enter = ImGui::InputText("##name", &save_as_name_, ImGuiInputTextFlags_EnterReturnsTrue);
                const std::optional<std::string> problem = preset_name_problem(save_as_name_);
                if (problem) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", problem->c_str());
                ImGui::BeginDisabled(problem.has_value());
                if ((ImGui::Button("Save", ImVec2(button, 0)) || enter) && !problem) {
                    ui::PresetAction save_as;
                    save_as.kind = ui::PresetAction::Kind::save_as;
                    save_as.new_name = save_as_name_;
                    run_preset_action(save_as);
                    if (!document_.dirty()) close();
                }
                ImGui::EndDisabled();
                ImGui::SameLine();
                if (ImGui::Button("To a file…", ImVec2(button, 0))) {
                    close();
                    dialog_ = Dialog::save_file;
                    browser_.file_name = save_as_name_ + ".json";
                }
                ImGui::SameLine();
                cancel_question();
                ImGui::EndPopup();
            }
            break;
        }
        case Dialog::open:
        case Dialog::save_file: {
            const char* name = dialog_ == Dialog::open ? "Open preset" : "Save preset to a file";
            if (begin_modal(name, ImGuiWindowFlags_None)) {
                browser_.extensions = {".json"};
                browser_.must_exist = dialog_ == Dialog::open;
                std::optional<std::filesystem::path> chosen = ui::file_browser(browser_, ImGui::GetFontSize() * 16.0f);
                if (!browser_.error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", browser_.error.c_str());
                if (ImGui::Button(dialog_ == Dialog::open ? "Open" : "Save", ImVec2(button, 0)) && !browser_.file_name.empty())
                    chosen = browser_.chosen();
                ImGui::SameLine();
                const bool cancel = cancel_pressed();
                if (chosen) {
                    if (dialog_ == Dialog::open) {
                        if (!std::filesystem::is_regular_file(*chosen)) {
                            browser_.error = chosen->string() + ": no such file";
                        } else {
                            open_preset(*chosen);
                            close();
                        }
                    } else {
                        std::filesystem::path target = *chosen;
                        if (target.extension() != ".json") target += ".json";
                        save_to(target);
                        close();
                    }
                } else if (cancel) {
                    close();
                }
                ImGui::EndPopup();
            }
            break;
        }
        case Dialog::unsaved: {
            if (begin_modal("Unsaved changes")) {
                ImGui::Text("%s has unsaved changes. Save them first?", document_.name().c_str());
                if (ImGui::Button("Save", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ENTER, false)) {
                    close();
                    save();  // an untitled document asks for a name; the action then follows the save
                    if (!document_.dirty() && after_unsaved_) std::exchange(after_unsaved_, nullptr)();
                }
                ImGui::SameLine();
                if (ImGui::Button("Discard", ImVec2(button, 0))) {
                    close();
                    if (after_unsaved_) std::exchange(after_unsaved_, nullptr)();
                }
                ImGui::SameLine();
                cancel_question();
                ImGui::EndPopup();
            }
            break;
        }
        case Dialog::restore: {
            if (begin_modal("Restore unsaved work?")) {
                ImGui::TextUnformatted("Shadelab did not exit cleanly last time. Its autosaved work can be restored.");
                ImGui::TextDisabled("%s", autosave_.file().string().c_str());
                if (ImGui::Button("Restore", ImVec2(button, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ENTER, false)) {
                    try {
                        Preset preset = parse_preset(*crashed_work_, autosave_.file().string());
                        document_.restore(preset);
                        log_.info("Restored the autosaved work of the last session");
                    } catch (const PresetError& e) {
                        log_.error(std::string("cannot restore: ") + e.what());
                    }
                    crashed_work_.reset();
                    close();
                }
                ImGui::SameLine();
                if (ImGui::Button("Discard", ImVec2(button, 0))) {
                    crashed_work_.reset();
                    close();
                }
                ImGui::EndPopup();
            }
            break;
        }
    }

    if (show_help_) {
        ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
        ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 38.0f, ImGui::GetFontSize() * 30.0f), ImGuiCond_Appearing);
        if (ImGui::Begin("Help", &show_help_, ImGuiWindowFlags_NoCollapse)) ui::help_contents();
        ImGui::End();
    }
    if (show_log_) {
        ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 40.0f, ImGui::GetFontSize() * 16.0f), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Log", &show_log_)) {
            for (const Log::Entry& e : log_.entries()) {
                if (e.level == Log::Level::error) {
                    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "error: %s", e.text.c_str());
                } else {
                    ImGui::TextUnformatted(e.text.c_str());
                }
            }
        }
        ImGui::End();
    }
}

// ---------------------------------------------------------------------------
// Commands and files

void Editor::run_command(Command command) {
    if (command == Command::undo || command == Command::redo) panel_.edit_label.clear();
    switch (command) {
        case Command::none: break;
        case Command::undo:
            document_.undo();
            schedule_autosave();
            break;
        case Command::redo:
            document_.redo();
            schedule_autosave();
            break;
        case Command::save: save(); break;
        case Command::save_as:
            dialog_ = Dialog::save_as;
            dialog_opened_ = false;
            save_as_name_ = sanitise_preset_name(document_.name());
            break;
        case Command::open:
            after_unsaved_check([this] {
                dialog_ = Dialog::open;
                dialog_opened_ = false;
            });
            break;
        case Command::export_: select_tab_ = 5; break;
        case Command::help: show_help_ = !show_help_; break;
        case Command::quit: request_close(); break;
    }
}

void Editor::open_preset(const std::filesystem::path& path) {
    std::vector<std::string> warnings;
    try {
        const Preset preset = found_from(load_preset(path, &warnings), path);
        document_.open(preset, path);
        library_name_.clear();
        std::error_code ec;
        for (const LibraryEntry& e : entries_)
            if (std::filesystem::equivalent(e.path, path, ec)) library_name_ = e.name;
        for (const std::string& w : warnings) log_.error("warning: " + w);
        log_.info("Opened " + path.string());
        settings_.last_preset = std::filesystem::absolute(path).string();
        export_.browser.file_name = document_.name() + ui::extension(export_.format);
        autosaved_ = document_.model();
    } catch (const PresetError& e) {
        log_.error(e.what());
    }
}

void Editor::save_to(const std::filesystem::path& path) {
    try {
        const std::string name = path.stem().string();
        Preset preset = relative_to(document_.to_preset(), path.parent_path());
        if (document_.path().empty() || path != document_.path()) preset.name = name;
        write_file_atomically(path, format_preset(preset));
        std::error_code ec;
        document_.mark_saved(path, preset.name);
        library_name_.clear();
        for (const LibraryEntry& e : entries_)
            if (std::filesystem::equivalent(e.path, path, ec)) library_name_ = e.name;
        settings_.last_preset = std::filesystem::absolute(path).string();
        log_.info("Saved " + path.string());
        refresh_library();
    } catch (const std::exception& e) {
        log_.error(std::string("save failed: ") + e.what());
    }
}

void Editor::save() {
    if (!library_name_.empty()) {
        try {
            // A shipped preset is read-only: saving it makes the user's own copy, which shadows it.
            const Preset preset = relative_to(document_.to_preset(), library_.user_dir());
            const std::filesystem::path path = library_.save(library_name_, preset);
            document_.mark_saved(path, document_.name());
            settings_.last_preset = path.string();
            log_.info("Saved " + library_name_ + " to " + path.string());
            refresh_library();
        } catch (const std::exception& e) {
            log_.error(std::string("save failed: ") + e.what());
        }
        return;
    }
    if (document_.path().empty()) {
        run_command(Command::save_as);
        return;
    }
    save_to(document_.path());
}

void Editor::after_unsaved_check(std::function<void()> then) {
    if (!document_.dirty()) {
        then();
        return;
    }
    after_unsaved_ = std::move(then);
    dialog_ = Dialog::unsaved;
    dialog_opened_ = false;
}

void Editor::refresh_library() {
    try {
        entries_ = library_.list();
    } catch (const std::exception& e) {
        log_.error(std::string("preset library: ") + e.what());
    }
}

std::vector<std::string> Editor::material_presets() const {
    std::vector<std::string> names;
    for (const LibraryEntry& e : entries_)
        if (e.has_material && e.problem.empty()) names.push_back(e.name);
    return names;
}

void Editor::run_preset_action(const ui::PresetAction& action) {
    using Kind = ui::PresetAction::Kind;
    try {
        switch (action.kind) {
            case Kind::none: return;
            case Kind::refresh: break;
            case Kind::apply: {
                std::vector<std::string> warnings;
                const std::filesystem::path file = library_.resolve(action.name);
                const Preset preset = found_from(load_preset(file, &warnings), file);
                for (const std::string& w : warnings) log_.error("warning: " + w);
                Model& model = document_.model();
                Model applied = model;
                apply_preset(preset, applied);
                if (action.part != ui::ApplyPart::scene) model.material = applied.material;
                if (action.part != ui::ApplyPart::material) model.scene = applied.scene;
                const char* part = action.part == ui::ApplyPart::both ? "" : action.part == ui::ApplyPart::material ? " (material)" : " (scene)";
                panel_.edited("apply " + action.name + part);
                lights_state_.selected = std::min(lights_state_.selected, int(model.scene.lights.size()) - 1);
                return;
            }
            case Kind::open: {
                const std::string name = action.name;
                after_unsaved_check([this, name] {
                    if (const std::optional<LibraryEntry> entry = library_.find(name)) open_preset(entry->path);
                });
                return;
            }
            case Kind::save: save(); return;
            case Kind::save_as: {
                Preset preset = relative_to(document_.to_preset(), library_.user_dir());
                preset.name = action.new_name;
                const std::filesystem::path path = library_.save_as(action.new_name, preset);
                document_.mark_saved(path, action.new_name);
                library_name_ = action.new_name;
                settings_.last_preset = path.string();
                log_.info("Saved as " + action.new_name + " (" + path.string() + ")");
                if (after_unsaved_) std::exchange(after_unsaved_, nullptr)();
                break;
            }
            case Kind::rename: {
                const std::filesystem::path path = library_.rename(action.name, action.new_name);
                if (library_name_ == action.name) {
                    library_name_ = action.new_name;
                    document_.set_file(path, action.new_name);
                }
                presets_state_.selected = action.new_name;
                log_.info("Renamed " + action.name + " to " + action.new_name);
                break;
            }
            case Kind::duplicate:
                library_.duplicate(action.name, action.new_name);
                presets_state_.selected = action.new_name;
                log_.info("Duplicated " + action.name + " as " + action.new_name);
                break;
            case Kind::remove:
                library_.remove(action.name);
                if (library_name_ == action.name) {
                    // The shipped preset it shadowed (if any) is not this work: it has no file now.
                    library_name_.clear();
                    document_.set_file({}, document_.name());
                }
                log_.info("Deleted " + action.name + " (kept as a .bak file)");
                break;
        }
    } catch (const std::exception& e) {
        log_.error(e.what());
    }
    refresh_library();
}

ImTextureID Editor::thumbnail_for(const LibraryEntry& entry) {
    if (!thumbnails_) return nullptr;
    ThumbnailSlot& slot = thumbnail_slots_[entry.path.string()];
    std::error_code ec;
    const std::filesystem::file_time_type modified = std::filesystem::last_write_time(entry.path, ec);
    if (!ec && (!slot.queued || slot.requested != modified)) {
        thumbnails_->request(entry.path, modified);
        slot.requested = modified;
        slot.queued = true;
    }
    return slot.texture ? (ImTextureID)(intptr_t)slot.texture : nullptr;
}

void Editor::receive_thumbnails() {
    if (!thumbnails_) return;
    for (const Thumbnail& t : thumbnails_->take()) {
        ThumbnailSlot& slot = thumbnail_slots_[t.path.string()];
        if (t.rgb.empty()) continue;  // the list shows why the preset is broken
        slot.texture = make_texture(t.rgb.data(), t.size, t.size, slot.texture);
        slot.modified = t.modified;
        frames_owed_ = std::max(frames_owed_, 1);
    }
}

// ---------------------------------------------------------------------------
// Rendering

RenderRequest Editor::make_request() const {
    RenderRequest request;
    request.model = document_.model();
    request.interactive = ImGui::IsAnyItemActive();
    if (compare_.mode != ui::CompareState::Mode::off) {
        Model right = request.model;
        switch (compare_.mode) {
            case ui::CompareState::Mode::off: break;
            case ui::CompareState::Mode::shading:
                request.model.scene.render.shading = compare_.left_shading;
                right.scene.render.shading = compare_.right_shading;
                break;
            case ui::CompareState::Mode::specular_model:
                request.model.scene.render.specular_model = compare_.left_specular;
                right.scene.render.specular_model = compare_.right_specular;
                break;
            case ui::CompareState::Mode::preset:
                if (compare_.preset_material) right.material = *compare_.preset_material;
                break;
        }
        request.compare = right;
        request.split = compare_.split;
    }
    return request;
}

void Editor::submit_render() {
    if (!worker_) return;
    RenderRequest request = make_request();
    const bool same = last_request_ && last_request_->model == request.model && last_request_->compare == request.compare &&
                      last_request_->split == request.split;
    // Nothing changed: nothing is rendered. A drag that ends asks for the full image.
    if (same && !(last_request_->interactive && !request.interactive)) return;
    worker_->submit(request);
    last_request_ = std::move(request);
}

void Editor::receive_render() {
    if (!worker_) return;
    std::optional<RenderResult> result = worker_->take();
    if (!result) return;
    if (!result->error.empty()) {
        log_.error("render failed: " + result->error);
        return;
    }
    const RenderSettings& settings = result->request.model.scene.render;
    texture_->upload(result->rgb.data(), result->width, result->height, settings.width, settings.height);
    shown_serial_ = result->serial;
    result->rgb.clear();
    result->rgb.shrink_to_fit();
    shown_ = std::move(result);
    probed_pixel_.reset();  // the inspector follows the new image
    frames_owed_ = std::max(frames_owed_, 1);
}

void Editor::log_frame(std::chrono::steady_clock::time_point frame_start) {
    if (!frame_log_) return;
    FrameRecord r;
    r.frame = frames_drawn_;
    r.time_ms = std::chrono::duration<double, std::milli>(frame_start - start_).count();
    r.submitted = worker_ ? worker_->submit_count() : 0;
    r.interactive = last_request_ && last_request_->interactive;
    r.shown = shown_serial_;
    if (shown_) {
        r.coarse = shown_->coarse;
        r.width = shown_->width;
        r.height = shown_->height;
        r.render_ms = shown_->milliseconds;
    }
    try {
        frame_log_->write(r);
    } catch (const std::exception& e) {
        log_.error(e.what());
        frame_log_.reset();  // the session goes on without it
    }
}

const Mesh* Editor::mesh_for(const MeshSpec& spec) {
    if (mesh_spec_ == spec && (mesh_ || !mesh_error_.empty())) return mesh_ ? &*mesh_ : nullptr;
    mesh_spec_ = spec;
    mesh_.reset();
    mesh_error_.clear();
    try {
        mesh_ = build_mesh(spec);
    } catch (const std::exception& e) {
        mesh_error_ = e.what();
        log_.error("mesh: " + mesh_error_);
    }
    return mesh_ ? &*mesh_ : nullptr;
}

void Editor::update_probe() {
    if (preview_state_.hovered != probed_pixel_ || !probed_model_ || !(*probed_model_ == document_.model())) {
        probed_pixel_ = preview_state_.hovered;
        if (!probed_pixel_) {
            probe_.reset();
            probed_model_.reset();
            return;
        }
        // The side of a split preview the pixel is on decides which variant it shows.
        RenderRequest request = make_request();
        const int split_x = int(request.split * request.model.scene.render.width + 0.5f);
        probe_side_ = request.compare && probed_pixel_->x >= split_x ? 1 : 0;
        probed_model_ = probe_side_ ? *request.compare : request.model;
        const Mesh* mesh = mesh_for(probed_model_->scene.mesh);
        if (mesh) probe_ = probe_pixel(probed_model_->material, probed_model_->scene, *mesh, probed_pixel_->x, probed_pixel_->y);
        else probe_.reset();
    }
}

// ---------------------------------------------------------------------------
// Autosave, screenshot, exit

void Editor::schedule_autosave() {
    if (autosaving_ && !(document_.model() == autosaved_))
        autosave_due_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(int(Autosave::kDelaySeconds * 1000));
}

void Editor::autosave_if_due() {
    if (!autosave_due_ || std::chrono::steady_clock::now() < *autosave_due_) return;
    autosave_due_.reset();
    try {
        autosave_.save(format_preset(document_.to_preset()));
        autosaved_ = document_.model();
    } catch (const std::exception& e) {
        log_.error(std::string("autosave failed: ") + e.what());
    }
}

void Editor::after_render(int framebuffer_width, int framebuffer_height) {
    if (options_.screenshot.empty() || screenshot_done_) return;
    // The screenshot waits for the frames asked for and for the final image.
    const bool timed_out = std::chrono::steady_clock::now() - start_ > std::chrono::seconds(60);
    const bool final = shown_ && !shown_->coarse && !worker_->busy() && shown_serial_ == worker_->submit_count();
    if (!timed_out && (frames_drawn_ < std::max(1, options_.frames) || !final)) return;
    screenshot_done_ = true;
    exit_ = true;
    try {
        ImageWriteOptions screen;
        write_image(options_.screenshot,
                    image_from_bytes(read_framebuffer(framebuffer_width, framebuffer_height), framebuffer_width, framebuffer_height),
                    screen);
        if (!options_.dump_preview.empty() && texture_) {
            write_image(options_.dump_preview,
                        image_from_bytes(texture_->read_back(), texture_->image_width(), texture_->image_height()));
        }
        if (!options_.dump_layout.empty()) {
            std::ofstream out(options_.dump_layout);
            if (shown_) {
                out << "preview_image " << preview_state_.image_min.x << " " << preview_state_.image_min.y << " "
                    << preview_state_.image_max.x << " " << preview_state_.image_max.y << "\n";
            }
            for (const ui::WidgetRect& r : layout_)
                out << r.label << "\t" << r.min.x << " " << r.min.y << " " << r.max.x << " " << r.max.y << "\n";
        }
    } catch (const std::exception& e) {
        log_.error(std::string("screenshot failed: ") + e.what());
        exit_code_ = 1;
    }
    if (timed_out) {
        log_.error("screenshot: the preview did not finish within 60 s");
        exit_code_ = 1;
    }
}

int Editor::shutdown() {
    worker_.reset();      // joins the render thread
    thumbnails_.reset();  // and the thumbnail thread
    texture_.reset();     // GL objects go while the GL context still exists
    for (auto& [path, slot] : thumbnail_slots_) delete_texture(slot.texture);
    if (window_) glfwGetWindowSize(window_, &settings_.window_width, &settings_.window_height);
    settings_.wireframe = preview_state_.wireframe;
    settings_.browse_directory = browser_.directory.string();
    if (options_.screenshot.empty()) {
        try {
            save_settings(config_dir_ / "settings.ini", settings_);
        } catch (const std::exception& e) {
            log_.error(e.what());
        }
    }
    if (autosaving_) autosave_.end_session();
    return exit_code_;
}

}  // namespace shadelab::editor
