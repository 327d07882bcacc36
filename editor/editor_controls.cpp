// The Controls window: the Material, Lights, Render, Presets, Compare and
// Export tabs, and what the Presets and Export tabs ask the session to do.
#include "editor/editor.h"

#include "editor/session/export_state.h"
#include "ui/theme.h"

#include <imgui.h>

#include <algorithm>
#include <utility>

namespace shadelab::editor {

namespace {

const char* tab_name(Tab tab) {
    switch (tab) {
        case Tab::material: return "Material";
        case Tab::lights: return "Lights";
        case Tab::render: return "Render";
        case Tab::presets: return "Presets";
        case Tab::compare: return "Compare";
        case Tab::export_: return "Export";
    }
    return "?";
}

PresetPart part_of(ui::ApplyPart part) {
    switch (part) {
        case ui::ApplyPart::both: break;
        case ui::ApplyPart::material: return PresetPart::material;
        case ui::ApplyPart::scene: return PresetPart::scene;
    }
    return PresetPart::both;
}

}  // namespace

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
        const auto tab = [this](Tab which) {
            ImGuiTabItemFlags f = 0;
            if (panels_.select_tab == which) f |= ImGuiTabItemFlags_SetSelected;
            return ImGui::BeginTabItem(tab_name(which), nullptr, f);
        };
        Model& model = session_.document().model();
        if (tab(Tab::material)) {
            ui::material_panel(panels_.panel, model.material, model.scene.render.specular_model);
            ImGui::EndTabItem();
        }
        if (tab(Tab::lights)) {
            ui::lights_panel(panels_.panel, model.scene, panels_.lights);
            ImGui::EndTabItem();
        }
        if (tab(Tab::render)) {
            ui::render_panel(panels_.panel, model.scene, panels_.render);
            if (!view_.meshes.error().empty() && model.scene.mesh == view_.meshes.spec()) {
                ImGui::PushStyleColor(ImGuiCol_Text, ui::kErrorColour);
                ImGui::TextWrapped("%s", view_.meshes.error().c_str());
                ImGui::PopStyleColor();
            }
            ImGui::EndTabItem();
        }
        if (tab(Tab::presets)) {
            const ui::PresetAction action = ui::presets_panel(
                panels_.panel, panels_.presets, session_.entries(), [this](const LibraryEntry& e) { return thumbnail_for(e); },
                session_.library_name(), session_.document().dirty());
            run_preset_action(action);
            ImGui::EndTabItem();
        }
        if (tab(Tab::compare)) {
            draw_compare_tab();
            ImGui::EndTabItem();
        }
        if (tab(Tab::export_)) {
            draw_export_tab();
            ImGui::EndTabItem();
        }
        panels_.select_tab.reset();
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void Editor::draw_compare_tab() {
    ui::CompareState& compare = panels_.compare;
    ui::compare_panel(compare, session_.material_presets());
    // A preset just chosen (the panel drops the material it showed): the session reads it.
    if (compare.mode == ui::CompareState::Mode::preset && !compare.preset_name.empty() && !compare.preset_material) {
        compare.preset_material = session_.compare_material(compare.preset_name);
        if (!compare.preset_material) compare.preset_name.clear();
    }
}

void Editor::draw_export_tab() {
    ui::ExportPanelState& state = panels_.export_;
    std::optional<LookPreview> look;
    if (state.format == ExportFormat::gltf || state.format == ExportFormat::glb) {
        // 40 x 40 pixels of two closed-form BRDFs: cheap enough to redraw every frame.
        const Model& model = session_.document().model();
        look = gltf_look_preview(model.material, model.scene.render.specular_model, 40);
    }
    const std::optional<std::filesystem::path> chosen = ui::export_panel(
        state, std::vector<ExportFormat>(std::begin(kExportFormats), std::end(kExportFormats)), look ? &*look : nullptr);
    if (!chosen) return;
    const std::filesystem::path& path = *chosen;
    const Preset preset = relative_to(session_.document().to_preset(), path.parent_path());
    const ExportChoice choice{state.format, state.include_mesh, state.include_lights};
    Log& log = session_.log();
    try {
        const std::vector<std::string> warnings =
            export_state(path, preset, view_.meshes.get(session_.document().model().scene.mesh, log), choice);
        state.ok = true;
        state.message = "Exported " + path.string();
        log.info(state.message);
        for (const std::string& w : warnings) {
            state.message += "\nwarning: " + w;
            log.error("warning: " + w);
        }
    } catch (const std::exception& e) {
        state.ok = false;
        state.message = std::string("Export failed: ") + e.what();
        log.error(state.message);
    }
}

void Editor::run_preset_action(const ui::PresetAction& action) {
    using Kind = ui::PresetAction::Kind;
    switch (action.kind) {
        case Kind::none: break;
        case Kind::refresh: session_.refresh_library(); break;
        case Kind::apply:
            if (const std::optional<std::string> label = session_.apply(action.name, part_of(action.part))) {
                panels_.panel.edited(*label);
                const int lights = int(session_.document().model().scene.lights.size());
                panels_.lights.selected = std::min(panels_.lights.selected, lights - 1);
            }
            break;
        case Kind::open: {
            const std::string name = action.name;
            after_unsaved_check([this, name] {
                if (const std::optional<LibraryEntry> entry = session_.library().find(name)) open_preset(entry->path);
            });
            break;
        }
        case Kind::save: save(); break;
        case Kind::save_as:
            if (session_.save_as(action.new_name) && dialogs_.after_unsaved) std::exchange(dialogs_.after_unsaved, nullptr)();
            break;
        case Kind::rename:
            if (session_.rename(action.name, action.new_name)) panels_.presets.selected = action.new_name;
            break;
        case Kind::duplicate:
            if (session_.duplicate(action.name, action.new_name)) panels_.presets.selected = action.new_name;
            break;
        case Kind::remove: session_.remove(action.name); break;
    }
}

ImTextureID Editor::thumbnail_for(const LibraryEntry& entry) {
    if (!thumbnails_.renderer) return nullptr;
    ThumbnailTextures::Slot& slot = thumbnails_.slots[entry.path.string()];
    std::error_code ec;
    const std::filesystem::file_time_type modified = std::filesystem::last_write_time(entry.path, ec);
    if (!ec && (!slot.queued || slot.requested != modified)) {
        thumbnails_.renderer->request(entry.path, modified);
        slot.requested = modified;
        slot.queued = true;
    }
    return slot.texture ? (ImTextureID)(intptr_t)slot.texture : nullptr;
}

void Editor::receive_thumbnails() {
    if (!thumbnails_.renderer) return;
    for (const Thumbnail& t : thumbnails_.renderer->take()) {
        ThumbnailTextures::Slot& slot = thumbnails_.slots[t.path.string()];
        if (t.rgb.empty()) continue;  // the list shows why the preset is broken
        slot.texture = make_texture(t.rgb.data(), t.size, t.size, slot.texture);
        loop_.frames_owed = std::max(loop_.frames_owed, 1);
    }
}

}  // namespace shadelab::editor
