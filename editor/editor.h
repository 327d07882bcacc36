// The editor's state and its frame: the document, the render worker, the
// preview texture, the panels' UI state, the dialogs, settings and autosave.
// app.cpp owns the window and the loop and calls into this once per frame.
#pragma once

#include "core/model/mesh.h"
#include "core/library/preset_library.h"
#include "core/render/probe.h"
#include "editor/app.h"
#include "editor/session/autosave.h"
#include "editor/session/document.h"
#include "editor/frame_log.h"
#include "editor/session/log.h"
#include "editor/preview_texture.h"
#include "editor/session/render_worker.h"
#include "editor/session/settings.h"
#include "ui/shortcuts.h"
#include "editor/session/thumbnails.h"
#include "ui/compare_panel.h"
#include "ui/export_panel.h"
#include "ui/file_browser.h"
#include "ui/panels.h"
#include "ui/presets_panel.h"

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace shadelab::editor {

using ui::Command;

class Editor {
public:
    // Throws std::runtime_error when --frame-log's file cannot be written.
    explicit Editor(const AppOptions& options);
    ~Editor();

    const Settings& settings() const { return settings_; }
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
    bool should_exit() const { return exit_; }
    // Saves settings, ends the autosave session, frees GL objects. Returns the exit code.
    int shutdown();

    // What drawing the last frame took on the UI thread (milliseconds), for the status bar.
    void set_frame_time(double milliseconds) { frame_ms_ = milliseconds; }

private:
    void run_command(Command command);
    void open_preset(const std::filesystem::path& path);
    // Runs `then` at once, or after asking to save when there are unsaved changes.
    void after_unsaved_check(std::function<void()> then);
    void refresh_library();
    void run_preset_action(const ui::PresetAction& action);
    ImTextureID thumbnail_for(const LibraryEntry& entry);
    void receive_thumbnails();
    std::vector<std::string> material_presets() const;
    void save_to(const std::filesystem::path& path);
    void save();
    void request_close();

    void draw_menu_bar();
    void draw_controls(float top, float bottom);
    void draw_preview(float left, float top, float right, float bottom);
    void draw_side(float top, float bottom);
    void draw_status_bar(float height);
    void draw_dialogs();
    void draw_export_panel();
    void export_to(const std::filesystem::path& path);

    void submit_render();
    void receive_render();
    void log_frame(std::chrono::steady_clock::time_point frame_start);
    void update_probe();
    void schedule_autosave();
    void autosave_if_due();
    // The mesh a spec names, built once per spec; null when it cannot be built (mesh_error_ says why).
    const Mesh* mesh_for(const MeshSpec& spec);
    RenderRequest make_request() const;

    AppOptions options_;
    Settings settings_;
    std::filesystem::path config_dir_;
    std::string ini_path_;
    Log log_;
    Document document_;
    Autosave autosave_;
    std::optional<std::string> crashed_work_;
    bool autosaving_ = false;
    GLFWwindow* window_ = nullptr;
    std::string window_title_;

    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<PreviewTexture> texture_;
    std::optional<RenderRequest> last_request_;  // the newest submitted
    std::optional<RenderResult> shown_;          // what the texture shows (pixels dropped)
    std::uint64_t shown_serial_ = 0;
    std::optional<FrameLog> frame_log_;

    MeshSpec mesh_spec_;  // the UI's copy of the mesh (wireframe, inspector)
    std::optional<Mesh> mesh_;
    std::string mesh_error_;

    ui::PanelContext panel_;
    std::vector<ui::WidgetRect> layout_;
    ui::LightsPanelState lights_state_;
    ui::RenderPanelState render_state_;
    ui::PreviewState preview_state_;
    ui::CompareState compare_;
    PresetLibrary library_;
    std::vector<LibraryEntry> entries_;
    std::string library_name_;  // the open document's library name; empty when it is a plain file
    ui::PresetsPanelState presets_state_;
    std::unique_ptr<ThumbnailRenderer> thumbnails_;
    struct ThumbnailSlot {
        unsigned texture = 0;
        std::filesystem::file_time_type modified{};  // of the file the texture shows
        std::filesystem::file_time_type requested{}; // of the file last queued
        bool queued = false;
    };
    std::map<std::string, ThumbnailSlot> thumbnail_slots_;  // by file path
    std::optional<PixelProbe> probe_;
    std::optional<glm::ivec2> probed_pixel_;
    std::optional<Model> probed_model_;
    int probe_side_ = 0;

    enum class Dialog { none, open, save_as, save_file, unsaved, restore };
    std::function<void()> after_unsaved_;  // what the unsaved-changes question was asked for
    std::string save_as_name_;
    Dialog dialog_ = Dialog::none;
    bool dialog_opened_ = false;
    ui::FileBrowser browser_;
    bool show_help_ = false, show_log_ = false;
    int select_tab_ = -1;  // a tab to bring to the front (Ctrl+E: Export)

    ui::ExportPanelState export_;

    std::optional<std::chrono::steady_clock::time_point> autosave_due_;
    Model autosaved_;
    int frames_owed_ = 3;  // ImGui needs a few frames after input to settle
    int frames_drawn_ = 0;
    bool exit_ = false;
    int exit_code_ = 0;
    bool screenshot_done_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    double frame_ms_ = 0.0;
};

}  // namespace shadelab::editor
