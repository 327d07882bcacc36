#include "editor/editor.h"

#include "core/formats/preset_io.h"
#include "ui/theme.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: the side windows' sizes lay out the preview

#include <algorithm>
#include <utility>

namespace shadelab::editor {

Editor::Editor(const AppOptions& options)
    : options_(options), config_dir_(config_directory()), session_(PresetLibrary::from_environment(), Settings{}),
      autosave_(config_dir_) {
    if (!options_.frame_log.empty()) frame_log_.emplace(options_.frame_log);  // first: it may throw
    Log& log = session_.log();
    std::vector<std::string> problems;
    Settings& settings = session_.settings();
    settings = load_settings(config_dir_ / "settings.ini", &problems);
    for (const std::string& p : problems) log.error(p);
    // A test or documentation run must not offer a restore dialog or open the last preset.
    const bool scripted = !options_.screenshot.empty();
    if (!scripted) {
        std::string autosave_problem;
        autosave_.crashed_work = autosave_.autosave.crashed_work(&autosave_problem);
        if (!autosave_problem.empty()) log.error(autosave_problem + "; nothing to restore");
        try {
            autosave_.autosave.begin_session();
            autosave_.enabled = true;
        } catch (const std::exception& e) {
            log.error(std::string("autosave disabled: ") + e.what());
        }
    }
    panels_.preview.wireframe = settings.wireframe;
    if (const std::optional<ViewSpec> view = parse_view(options_.view)) {
        panels_.view.view = *view;
        panels_.view.light = view->term.light;
    }
    panels_.view.histogram = options_.histogram;
    session_.refresh_library();
    if (!options_.preset.empty()) {
        open_preset(options_.preset);
    } else if (!scripted && !settings.last_preset.empty() && std::filesystem::exists(settings.last_preset)) {
        open_preset(std::filesystem::path(settings.last_preset));
    }
    autosave_.saved = session_.document().model();
    if (autosave_.crashed_work) dialogs_.shown = Dialogs::Kind::restore;
    dialogs_.browser.directory = settings.browse_directory.empty() ? std::filesystem::current_path()
                                                                   : std::filesystem::path(settings.browse_directory);
    panels_.export_.browser.directory = dialogs_.browser.directory;
    panels_.export_.browser.file_name = session_.document().name() + ".png";
}

Editor::~Editor() = default;

void Editor::init_imgui(float content_scale) {
    ImGuiIO& io = ImGui::GetIO();
    ini_path_ = (config_dir_ / "imgui.ini").string();
    // A scripted run (--screenshot) shows the default layout and leaves the user's alone.
    io.IniFilename = options_.screenshot.empty() ? ini_path_.c_str() : nullptr;
    io.ConfigWindowsResizeFromEdges = true;
    const float scale = content_scale > 0.5f ? content_scale : 1.0f;
    if (!ui::load_fonts(scale).dejavu)
        session_.log().error(std::string(ui::kFontPath) + ": missing; using ImGui's own font (install fonts-dejavu-core)");
    ui::apply_theme(scale);
}

void Editor::attach(GLFWwindow* window) {
    window_ = window;
    view_.texture = std::make_unique<PreviewTexture>();
    // The worker wakes the loop (glfwWaitEvents) when an image is ready.
    view_.worker = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); });
    thumbnails_.renderer = std::make_unique<ThumbnailRenderer>([] { glfwPostEmptyEvent(); });
    glfwSetWindowUserPointer(window, this);
    glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
        static_cast<Editor*>(glfwGetWindowUserPointer(w))->request_close();
    });
}

void Editor::wait_for_events() {
    if (!options_.screenshot.empty() || loop_.frames_owed > 0) {
        glfwPollEvents();
    } else if (ImGui::GetIO().WantTextInput) {
        glfwWaitEventsTimeout(0.5);  // the text cursor blinks
    } else if (autosave_.due) {
        const double seconds = std::chrono::duration<double>(*autosave_.due - std::chrono::steady_clock::now()).count();
        glfwWaitEventsTimeout(std::max(0.0, seconds));
    } else if (!session_.document().path().empty()) {
        glfwWaitEventsTimeout(1.0);  // to notice, about once a second, another writer's change to the file
    } else {
        glfwWaitEvents();
    }
    // Whatever woke us, ImGui needs a couple of frames to settle hover and layout.
    loop_.frames_owed = loop_.frames_owed > 0 ? loop_.frames_owed - 1 : 2;
}

void Editor::draw() {
    const auto frame_start = std::chrono::steady_clock::now();
    receive_render();  // before the preview is laid out, so this frame shows the newest image
    receive_thumbnails();
    panels_.layout.clear();
    panels_.panel.layout = options_.dump_layout.empty() ? nullptr : &panels_.layout;
    run_command(ui::shortcut_command());
    run_view_key(ui::view_shortcut());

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
    check_file_on_disk();
    draw_dialogs();

    // A finished edit (no widget is held any more) is one undo step, named
    // after the last widget that changed during it.
    Document& document = session_.document();
    if (!ImGui::IsAnyItemActive() && document.commit(panels_.panel.edit_label)) {
        panels_.panel.edit_label.clear();
        schedule_autosave();
    }
    submit_render();
    autosave_if_due();

    // Only when it changes: setting the title is an X event, which would wake the loop.
    std::string title = "Shadelab — " + document.name() + (document.dirty() ? " *" : "");
    if (title != window_title_) {
        glfwSetWindowTitle(window_, title.c_str());
        window_title_ = std::move(title);
    }
    log_frame(frame_start);
    ++loop_.frames_drawn;
}

// ---------------------------------------------------------------------------
// The frame's follow-ups to the session's file operations

void Editor::open_preset(const std::filesystem::path& path) {
    if (!session_.open(path)) return;
    panels_.export_.browser.file_name = session_.document().name() + extension(panels_.export_.format);
    autosave_.saved = session_.document().model();
}

void Editor::save() {
    // An untitled document asks for a name first; a file another writer changed asks what to do.
    const Session::SaveOutcome outcome = session_.save();
    if (outcome == Session::SaveOutcome::needs_name) run_command(Command::save_as);
    if (outcome == Session::SaveOutcome::changed_on_disk) dialogs_.show(Dialogs::Kind::changed_on_disk);
}

void Editor::check_file_on_disk() {
    const auto now = std::chrono::steady_clock::now();
    if (now < dialogs_.next_disk_check) return;
    dialogs_.next_disk_check = now + std::chrono::seconds(1);
    dialogs_.file_changed = session_.file_changed_on_disk();
    if (!dialogs_.file_changed) dialogs_.change_dismissed = false;
}

void Editor::schedule_autosave() {
    if (autosave_.enabled && !(session_.document().model() == autosave_.saved))
        autosave_.due = std::chrono::steady_clock::now() + std::chrono::milliseconds(int(Autosave::kDelaySeconds * 1000));
}

void Editor::autosave_if_due() {
    if (!autosave_.due || std::chrono::steady_clock::now() < *autosave_.due) return;
    autosave_.due.reset();
    try {
        autosave_.autosave.save(format_preset(session_.document().to_preset()));
        autosave_.saved = session_.document().model();
    } catch (const std::exception& e) {
        session_.log().error(std::string("autosave failed: ") + e.what());
    }
}

int Editor::shutdown() {
    view_.worker.reset();          // joins the render thread
    thumbnails_.renderer.reset();  // and the thumbnail thread
    view_.texture.reset();         // GL objects go while the GL context still exists
    for (auto& [path, slot] : thumbnails_.slots) delete_texture(slot.texture);
    Settings& settings = session_.settings();
    if (window_) glfwGetWindowSize(window_, &settings.window_width, &settings.window_height);
    settings.wireframe = panels_.preview.wireframe;
    settings.browse_directory = dialogs_.browser.directory.string();
    if (options_.screenshot.empty()) {
        try {
            save_settings(config_dir_ / "settings.ini", settings);
        } catch (const std::exception& e) {
            session_.log().error(e.what());
        }
    }
    if (autosave_.enabled) autosave_.autosave.end_session();
    return loop_.exit_code;
}

}  // namespace shadelab::editor
