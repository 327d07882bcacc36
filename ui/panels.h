// The editor's panels. Each is a function that draws widgets over the data it
// edits; the per-panel UI state (selection, toggles) is a plain struct here.
// No panel calls GLFW or OpenGL: the preview receives its texture as an id.
#pragma once

#include "core/model/mesh.h"
#include "core/model/model.h"
#include "core/render/probe.h"
#include "ui/file_browser.h"
#include "ui/widgets.h"

#include <glm/vec2.hpp>
#include <imgui.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::ui {

// Material: ka, kd, ks, shininess, and the specular lobe for the current n.
void material_panel(PanelContext& ctx, Material& material, SpecularModel specular_model);

struct LightsPanelState {
    int selected = 0;  // index into scene.lights; the preview's right-drag moves it
};
// Lights: La, the list of lights, and the selected light's parameters with f_att(d).
void lights_panel(PanelContext& ctx, Scene& scene, LightsPanelState& state);

struct RenderPanelState {
    bool choosing_file = false;  // the glTF file browser is open
    FileBrowser browser{{}, "", {".gltf", ".glb"}, true, ""};
};
// Render: shading, specular model, viewer, overflow, interpolation, background,
// mesh (a built-in shape or a glTF file) and tessellation, preview resolution, camera.
void render_panel(PanelContext& ctx, Scene& scene, RenderPanelState& state);

// The preview image as the GPU has it: the texture holds `image_width` x
// `image_height` pixels in its top-left corner (coarse images are smaller).
struct PreviewImage {
    ImTextureID texture = nullptr;
    int texture_width = 0, texture_height = 0;
    int image_width = 0, image_height = 0;
    float split = -1.0f;  // when in [0,1]: the compare split, drawn as a line
};

struct PreviewState {
    bool wireframe = false;
    std::optional<glm::ivec2> hovered;  // the full-resolution pixel under the mouse
    ImVec2 image_min{}, image_max{};    // where the image was drawn, screen pixels
    float reserve_bottom = 0.0f;        // height left free under the image (the view strip)
};

// Preview: the image fitted to the panel keeping its aspect; left-drag
// orbits, the wheel zooms, right-drag moves the selected light; the optional
// wireframe overlay draws `mesh`'s front-facing edges.
void preview_panel(PanelContext& ctx, Scene& scene, const PreviewImage& image, PreviewState& state,
                   int selected_light, const Mesh* mesh);

// Pixel inspector: every term of the equation at the hovered pixel.
// `display_scale` is the overflow factor (1 for clamp).
void inspector_panel(const std::optional<PixelProbe>& probe, const Scene& scene, float display_scale);

// History: the undo steps, the current one highlighted; returns a clicked step.
std::optional<std::size_t> history_panel(const std::vector<std::string>& labels, std::size_t current);

// The help window's body: shortcuts and the equations.
void help_contents();

}  // namespace shadelab::ui
