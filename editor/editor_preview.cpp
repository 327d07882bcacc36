// The preview window, the requests it hands the render worker, the images it
// takes back, and the pixel probe under the mouse.
#include "editor/editor.h"

#include "ui/view_panel.h"
#include "ui/widgets.h"

#include <imgui.h>

#include <algorithm>

namespace shadelab::editor {

void Editor::draw_preview(float left, float top, float right, float bottom) {
    ImGui::SetNextWindowPos(ImVec2(left, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, right - left), std::max(1.0f, bottom - top)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 6));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoScrollWithMouse |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;
    ui::PreviewState& preview = panels_.preview;
    if (ImGui::Begin("Preview", nullptr, flags)) {
        ImGui::Checkbox("wireframe", &preview.wireframe);
        ui::tooltip("Overlay the mesh's front-facing polygons, to see Gouraud's artifacts against the mesh.");
        ImGui::SameLine();
        Model& edited = session_.document().model();
        ui::view_switch(panels_.view, edited.scene);
        ImGui::SameLine();
        ImGui::TextDisabled("left-drag: orbit   wheel: zoom   right-drag: move light %d", panels_.lights.selected + 1);
        ui::PreviewImage image;
        if (const PreviewTexture* texture = view_.texture.get(); texture && texture->id()) {
            image.texture = (ImTextureID)(intptr_t)texture->id();
            image.texture_width = texture->texture_width();
            image.texture_height = texture->texture_height();
            image.image_width = texture->image_width();
            image.image_height = texture->image_height();
        }
        if (view_.shown && view_.shown->request.compare) image.split = view_.shown->request.split;
        // The legend and the histogram of the image shown, in a strip under it.
        const std::optional<Legend>* legend = view_.shown ? &view_.shown->legend : nullptr;
        const std::optional<Histogram>* histogram = view_.shown ? &view_.shown->histogram : nullptr;
        const bool strip_legend = legend && legend->has_value();
        const bool strip_histogram = histogram && histogram->has_value() && panels_.view.histogram;
        preview.reserve_bottom = ui::view_strip_height(strip_legend, strip_histogram);
        const ImVec2 region = ImGui::GetCursorScreenPos();
        const float region_h = ImGui::GetContentRegionAvail().y;
        Model& model = session_.document().model();
        ui::preview_panel(panels_.panel, model.scene, image, preview, panels_.lights.selected,
                          preview.wireframe ? view_.meshes.get(model.scene.mesh, session_.log()) : nullptr);
        if (preview.reserve_bottom > 0.0f) {
            ImGui::SetCursorScreenPos(ImVec2(region.x, region.y + region_h - preview.reserve_bottom + 4.0f));
            ui::view_strip(strip_legend ? *legend : std::nullopt, strip_histogram ? *histogram : std::nullopt);
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
    update_probe();
}

RenderRequest Editor::make_request() const {
    RenderRequest request;
    request.model = session_.document().model();
    request.interactive = ImGui::IsAnyItemActive();
    request.view = fit_view(panels_.view.view, request.model.scene.lights.size());
    request.histogram = panels_.view.histogram;
    const ui::CompareState& compare = panels_.compare;
    if (compare.mode != ui::CompareState::Mode::off) {
        Model right = request.model;
        switch (compare.mode) {
            case ui::CompareState::Mode::off: break;
            case ui::CompareState::Mode::shading:
                request.model.scene.render.shading = compare.left_shading;
                right.scene.render.shading = compare.right_shading;
                break;
            case ui::CompareState::Mode::specular_model:
                request.model.scene.render.specular_model = compare.left_specular;
                right.scene.render.specular_model = compare.right_specular;
                break;
            case ui::CompareState::Mode::preset:
                if (compare.preset_material) right.material = *compare.preset_material;
                break;
        }
        request.compare = right;
        request.split = compare.split;
    }
    return request;
}

void Editor::submit_render() {
    if (!view_.worker) return;
    RenderRequest request = make_request();
    const std::optional<RenderRequest>& last = view_.last_request;
    const bool same = last && last->model == request.model && last->compare == request.compare && last->split == request.split &&
                      last->view == request.view && last->histogram == request.histogram;
    // Nothing changed: nothing is rendered. A drag that ends asks for the full image.
    if (same && !(last->interactive && !request.interactive)) return;
    view_.worker->submit(request);
    view_.last_request = std::move(request);
}

void Editor::receive_render() {
    if (!view_.worker) return;
    std::optional<RenderResult> result = view_.worker->take();
    if (!result) return;
    if (!result->error.empty()) {
        session_.log().error("render failed: " + result->error);
        return;
    }
    const RenderSettings& settings = result->request.model.scene.render;
    view_.texture->upload(result->rgb.data(), result->width, result->height, settings.width, settings.height);
    view_.shown_serial = result->serial;
    result->rgb.clear();
    result->rgb.shrink_to_fit();
    view_.shown = std::move(result);
    view_.probed_pixel.reset();  // the inspector follows the new image
    loop_.frames_owed = std::max(loop_.frames_owed, 1);
}

void Editor::update_probe() {
    const Model& model = session_.document().model();
    if (panels_.preview.hovered == view_.probed_pixel && view_.probed_model && *view_.probed_model == model) return;
    view_.probed_pixel = panels_.preview.hovered;
    if (!view_.probed_pixel) {
        view_.probe.reset();
        view_.probed_model.reset();
        return;
    }
    // The side of a split preview the pixel is on decides which variant it shows.
    RenderRequest request = make_request();
    const int split_x = int(request.split * request.model.scene.render.width + 0.5f);
    view_.probe_side = request.compare && view_.probed_pixel->x >= split_x ? 1 : 0;
    view_.probed_model = view_.probe_side ? *request.compare : request.model;
    const Model& probed = *view_.probed_model;
    if (const Mesh* mesh = view_.meshes.get(probed.scene.mesh, session_.log()))
        view_.probe = probe_pixel(probed.material, probed.scene, *mesh, view_.probed_pixel->x, view_.probed_pixel->y);
    else
        view_.probe.reset();
}

void Editor::run_view_key(const ui::ViewKey& key) {
    const std::size_t lights = session_.document().model().scene.lights.size();
    switch (key.action) {
        case ui::ViewKey::Action::none: return;
        case ui::ViewKey::Action::view: ui::choose_view(panels_.view, key.choice); break;
        case ui::ViewKey::Action::previous_light: ui::step_view_light(panels_.view, -1, lights); break;
        case ui::ViewKey::Action::next_light: ui::step_view_light(panels_.view, 1, lights); break;
        case ui::ViewKey::Action::histogram: panels_.view.histogram = !panels_.view.histogram; break;
    }
    loop_.frames_owed = std::max(loop_.frames_owed, 1);
}

void Editor::log_frame(std::chrono::steady_clock::time_point frame_start) {
    if (!frame_log_) return;
    FrameRecord r;
    r.frame = loop_.frames_drawn;
    r.time_ms = std::chrono::duration<double, std::milli>(frame_start - loop_.start).count();
    r.submitted = view_.worker ? view_.worker->submit_count() : 0;
    r.interactive = view_.last_request && view_.last_request->interactive;
    r.shown = view_.shown_serial;
    if (const std::optional<RenderResult>& shown = view_.shown) {
        r.coarse = shown->coarse;
        r.width = shown->width;
        r.height = shown->height;
        r.render_ms = shown->milliseconds;
    }
    try {
        frame_log_->write(r);
    } catch (const std::exception& e) {
        session_.log().error(e.what());
        frame_log_.reset();  // the session goes on without it
    }
}

}  // namespace shadelab::editor
