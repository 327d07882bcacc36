// The frame's state, grouped by concern: what the preview shows, the panels'
// UI state, the thumbnails' textures, the dialogs, autosave and the loop.
// Plain data; the Editor's files (editor/editor.h) act on it.
#pragma once

#include "core/render/probe.h"
#include "editor/preview_texture.h"
#include "editor/session/autosave.h"
#include "editor/session/mesh_cache.h"
#include "editor/session/render_worker.h"
#include "editor/session/thumbnails.h"
#include "ui/compare_panel.h"
#include "ui/export_panel.h"
#include "ui/file_browser.h"
#include "ui/panels.h"
#include "ui/presets_panel.h"
#include "ui/shortcuts.h"
#include "ui/view_panel.h"

#include <glm/vec2.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::editor {

// The windows whose sizes lay out the preview between them.
inline constexpr const char* kControlsWindow = "Controls";
inline constexpr const char* kInspectorWindow = "Inspector";

// The Controls window's tabs, in the order they are shown.
enum class Tab { material, lights, render, presets, compare, export_ };

// The preview: the worker that renders it, the texture that shows it, and
// the pixel inspector's probe of it.
struct PreviewView {
    std::unique_ptr<RenderWorker> worker;
    std::unique_ptr<PreviewTexture> texture;
    std::optional<RenderRequest> last_request;  // the newest submitted
    std::optional<RenderResult> shown;          // what the texture shows (pixels dropped)
    std::uint64_t shown_serial = 0;
    MeshCache meshes;  // the UI's copy of the mesh (wireframe, inspector, export)

    std::optional<PixelProbe> probe;
    std::optional<glm::ivec2> probed_pixel;
    std::optional<Model> probed_model;
    int probe_side = 0;  // 0: the model, 1: the compared variant
};

// The panels' own UI state (none of it is the document).
struct PanelStates {
    ui::PanelContext panel;
    std::vector<ui::WidgetRect> layout;
    ui::LightsPanelState lights;
    ui::RenderPanelState render;
    ui::PreviewState preview;
    ui::ViewState view;  // the preview's view switch
    ui::CompareState compare;
    ui::PresetsPanelState presets;
    ui::ExportPanelState export_;
    std::optional<Tab> select_tab;  // a tab to bring to the front (Ctrl+E: Export)
};

// Preset thumbnails as GL textures, by file path.
struct ThumbnailTextures {
    std::unique_ptr<ThumbnailRenderer> renderer;
    struct Slot {
        unsigned texture = 0;
        std::filesystem::file_time_type requested{};  // of the file last queued
        bool queued = false;
    };
    std::map<std::string, Slot> slots;
};

struct Dialogs {
    enum class Kind { none, open, save_as, save_file, unsaved, restore, changed_on_disk };
    Kind shown = Kind::none;
    bool opened = false;                   // its popup was opened
    std::function<void()> after_unsaved;  // what the unsaved-changes question was asked for
    std::string save_as_name;
    ui::FileBrowser browser;
    bool show_help = false, show_log = false;
    // Another writer changed the open file (checked about once a second): the
    // notice offers Reload until it is reloaded, saved over or dismissed.
    bool file_changed = false, change_dismissed = false;
    std::chrono::steady_clock::time_point next_disk_check{};

    void show(Kind kind) {
        shown = kind;
        opened = false;
    }
};

struct AutosaveState {
    explicit AutosaveState(std::filesystem::path directory) : autosave(std::move(directory)) {}
    Autosave autosave;
    std::optional<std::string> crashed_work;
    bool enabled = false;
    std::optional<std::chrono::steady_clock::time_point> due;
    Model saved;  // what the autosave file holds
};

struct LoopState {
    int frames_owed = 3;  // ImGui needs a few frames after input to settle
    int frames_drawn = 0;
    bool exit = false;
    int exit_code = 0;
    bool screenshot_done = false;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double frame_ms = 0.0;
};

}  // namespace shadelab::editor
