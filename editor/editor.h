// The editor's frame: a thin layer over the session (editor/session/session.h)
// that lays out the panels, turns their answers into session calls, and shows
// the outcome. The frame is split by concern:
//   editor.cpp           construction, the loop's hooks, autosave, shutdown
//   editor_menu.cpp      the menu bar, the commands (shortcuts), the status bar
//   editor_controls.cpp  the Controls window's tabs and the preset actions
//   editor_preview.cpp   the preview window, the render worker, the pixel probe
//   editor_side.cpp      the inspector and the history
//   editor_dialogs.cpp   the modal dialogs, the help and log windows
//   editor_capture.cpp   --screenshot and the --dump-* test hooks
// app.cpp owns the window and the loop and calls into this once per frame.
#pragma once

#include "editor/app.h"
#include "editor/editor_state.h"
#include "editor/frame_log.h"
#include "editor/session/session.h"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

struct GLFWwindow;

namespace shadelab::editor {

using ui::Command;

class Editor {
public:
    // Throws std::runtime_error when --frame-log's file cannot be written.
    explicit Editor(const AppOptions& options);
    ~Editor();

    const Settings& settings() const { return session_.settings(); }
    // Fonts (scaled by the monitor's content scale), theme, imgui.ini.
    void init_imgui(float content_scale);
    // The window exists: the preview texture can be made, and closing it asks first.
    void attach(GLFWwindow* window);

    // Blocks until there is something to draw (glfwWaitEvents), except while
    // frames are still owed (just after input, a screenshot being prepared).
    void wait_for_events();
    // One ImGui frame: shortcuts, the panels, undo steps, render requests.
    void draw();
    // After ImGui has drawn into the back buffer: the screenshot, if due.
    void after_render(int framebuffer_width, int framebuffer_height);
    bool should_exit() const { return loop_.exit; }
    // Saves settings, ends the autosave session, frees GL objects. Returns the exit code.
    int shutdown();

    // What drawing the last frame took on the UI thread (milliseconds), for the status bar.
    void set_frame_time(double milliseconds) { loop_.frame_ms = milliseconds; }

private:
    // editor_menu.cpp
    void draw_menu_bar();
    void draw_status_bar(float height);
    void run_command(Command command);
    void request_close();

    // editor_controls.cpp
    void draw_controls(float top, float bottom);
    void draw_compare_tab();
    void draw_export_tab();
    void run_preset_action(const ui::PresetAction& action);
    ImTextureID thumbnail_for(const LibraryEntry& entry);
    void receive_thumbnails();

    // editor_preview.cpp
    void draw_preview(float left, float top, float right, float bottom);
    RenderRequest make_request() const;
    void submit_render();
    void receive_render();
    void update_probe();
    void run_view_key(const ui::ViewKey& key);
    void log_frame(std::chrono::steady_clock::time_point frame_start);

    // editor_side.cpp
    void draw_side(float top, float bottom);

    // editor_dialogs.cpp
    void draw_dialogs();
    // Runs `then` at once, or after asking to save when there are unsaved changes.
    void after_unsaved_check(std::function<void()> then);

    // editor.cpp: the frame's follow-ups to the session's file operations.
    void open_preset(const std::filesystem::path& path);
    void save();
    // About once a second: has another writer changed the open file? (a stat)
    void check_file_on_disk();
    // Reload: the file as another writer left it, unsaved edits dropped.
    void reload_from_disk();
    void schedule_autosave();
    void autosave_if_due();

    AppOptions options_;
    std::filesystem::path config_dir_;
    std::string ini_path_;
    Session session_;
    AutosaveState autosave_;
    std::optional<FrameLog> frame_log_;
    GLFWwindow* window_ = nullptr;
    std::string window_title_;

    PreviewView view_;
    PanelStates panels_;
    ThumbnailTextures thumbnails_;
    Dialogs dialogs_;
    LoopState loop_;
};

}  // namespace shadelab::editor
