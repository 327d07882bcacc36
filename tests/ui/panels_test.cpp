// The panels driven like a user drives them, on a bare ImGui context: the
// mouse presses, drags and releases; the document records undo steps the way
// the editor does (a step when no widget is held any more).
#include "ui/headless_imgui.h"

#include "editor/session/document.h"
#include "ui/shortcuts.h"
#include "ui/view_panel.h"
#include "ui/panels.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <imgui_internal.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace shadelab {
namespace {

using editor::Document;
using test::HeadlessImGui;

// Bit-for-bit equality of doubles: undo must restore exactly, not nearly.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Color& a, const Color& b) { return same_bits(a.r, b.r) && same_bits(a.g, b.g) && same_bits(a.b, b.b); }

class PanelTest : public testing::Test {
protected:
    HeadlessImGui imgui;
    Document document;
    ui::PanelContext ctx;
    ui::RenderPanelState render_state;
    std::vector<ui::WidgetRect> layout;

    // One editor frame of `panel` over the document, then the editor's undo rule.
    void frame(const std::function<void(Model&)>& panel) {
        layout.clear();
        ctx.layout = &layout;
        imgui.frame([&] { panel(document.model()); },
                    [&] {
                        if (!ImGui::IsAnyItemActive() && document.commit(ctx.edit_label)) ctx.edit_label.clear();
                    });
    }
    void material_frame() {
        frame([&](Model& m) { ui::material_panel(ctx, m.material, m.scene.render.specular_model); });
    }
    // Presses at (x, y), moves by dx in `steps` frames, releases.
    void drag(const std::function<void()>& draw, float x, float y, float dx, int steps, std::size_t* history_during = nullptr) {
        // Idle long enough that this press is not the second click of a double-click.
        imgui.mouse(x, y, false);
        for (int i = 0; i < 30; ++i) draw();
        imgui.mouse(x, y, true);
        draw();
        for (int i = 1; i <= steps; ++i) {
            imgui.mouse(x + dx * float(i) / float(steps), y, true);
            draw();
            if (history_during) *history_during = std::max(*history_during, document.history().size());
        }
        imgui.mouse(x + dx, y, false);
        draw();
        draw();
    }
};

TEST_F(PanelTest, DraggingKdRedChangesOnlyKdRed) {
    const Material before = document.model().material;
    material_frame();
    const ui::WidgetRect kd = HeadlessImGui::find(layout, "kd");
    const float red_x = kd.min.x + (kd.max.x - kd.min.x) / 6.0f;  // the first of three channel fields
    drag([&] { material_frame(); }, red_x, (kd.min.y + kd.max.y) / 2, 40.0f, 8);
    const Material& after = document.model().material;
    EXPECT_GT(after.kd.r, before.kd.r + 0.01);
    EXPECT_LE(after.kd.r, 1.0);
    EXPECT_TRUE(same_bits(after.kd.g, before.kd.g));
    EXPECT_TRUE(same_bits(after.kd.b, before.kd.b));
    EXPECT_TRUE(same_bits(after.ka, before.ka));
    EXPECT_TRUE(same_bits(after.ks, before.ks));
    EXPECT_TRUE(same_bits(after.shininess, before.shininess));
}

// Whether a tooltip was drawn in the last frame (ImGui names its tooltip windows so).
bool tooltip_shown() {
    ImGuiWindow* window = ImGui::FindWindowByName("##Tooltip_00");
    return window && window->Active;
}

TEST_F(PanelTest, AFieldsTooltipShowsOnHoverAndHidesWhileItIsDragged) {
    material_frame();
    const ui::WidgetRect kd = HeadlessImGui::find(layout, "kd");
    const float x = kd.min.x + (kd.max.x - kd.min.x) / 2, y = (kd.min.y + kd.max.y) / 2;
    imgui.mouse(x, y, false);
    for (int i = 0; i < 30; ++i) material_frame();
    EXPECT_TRUE(tooltip_shown()) << "kd explains itself on hover";
    imgui.mouse(x, y, true);
    material_frame();
    for (int i = 1; i <= 6; ++i) {
        imgui.mouse(x + 5.0f * float(i), y, true);
        material_frame();
        EXPECT_FALSE(tooltip_shown()) << "no tooltip over the fields while one is dragged (step " << i << ")";
    }
    imgui.mouse(x + 30.0f, y, false);
    material_frame();
    material_frame();
    EXPECT_TRUE(tooltip_shown()) << "back on hover once released";
}

TEST_F(PanelTest, OneDragIsOneUndoStepAndUndoRedoRestoreExactly) {
    const Material before = document.model().material;
    material_frame();
    const ui::WidgetRect ks = HeadlessImGui::find(layout, "ks");
    std::size_t history_during = 0;
    drag([&] { material_frame(); }, ks.max.x - (ks.max.x - ks.min.x) / 6.0f, (ks.min.y + ks.max.y) / 2, -60.0f, 12,
         &history_during);
    EXPECT_EQ(history_during, 1u) << "no step may be recorded while the drag goes on";
    ASSERT_EQ(document.history().size(), 2u) << "twelve moves of one drag are one step";
    EXPECT_EQ(document.history().back().label, "ks");
    const Material dragged = document.model().material;
    ASSERT_LT(dragged.ks.b, before.ks.b);

    document.undo();
    EXPECT_TRUE(same_bits(document.model().material.ks, before.ks));
    EXPECT_TRUE(document.model() == Document().model());
    document.redo();
    EXPECT_TRUE(same_bits(document.model().material.ks, dragged.ks));
}

TEST_F(PanelTest, TwoDragsAreTwoSteps) {
    material_frame();
    const ui::WidgetRect ka = HeadlessImGui::find(layout, "ka");
    const float y = (ka.min.y + ka.max.y) / 2, x = ka.min.x + (ka.max.x - ka.min.x) / 2;
    drag([&] { material_frame(); }, x, y, 20.0f, 4);
    drag([&] { material_frame(); }, x, y, 20.0f, 4);
    EXPECT_EQ(document.history().size(), 3u);
    document.undo();
    document.undo();
    EXPECT_TRUE(same_bits(document.model().material.ka, Material{}.ka));
}

TEST_F(PanelTest, ShininessSliderStaysInItsRange) {
    material_frame();
    const ui::WidgetRect n = HeadlessImGui::find(layout, "n");
    drag([&] { material_frame(); }, (n.min.x + n.max.x) / 2, (n.min.y + n.max.y) / 2, 2000.0f, 4);
    EXPECT_EQ(document.model().material.shininess, 1000.0);
    drag([&] { material_frame(); }, (n.min.x + n.max.x) / 2, (n.min.y + n.max.y) / 2, -4000.0f, 4);
    EXPECT_EQ(document.model().material.shininess, 1.0);
    EXPECT_EQ(document.history().size(), 3u);
}

TEST_F(PanelTest, AddingALightIsOneStepAndUndoRemovesIt) {
    ui::LightsPanelState state;
    const auto lights = [&] { frame([&](Model& m) { ui::lights_panel(ctx, m.scene, state); }); };
    lights();
    const std::size_t count = document.model().scene.lights.size();
    const ui::WidgetRect add = HeadlessImGui::find(layout, "add light");
    const float x = (add.min.x + add.max.x) / 2, y = (add.min.y + add.max.y) / 2;
    imgui.mouse(x, y, false);
    lights();
    imgui.mouse(x, y, true);
    lights();
    imgui.mouse(x, y, false);
    lights();
    EXPECT_EQ(document.model().scene.lights.size(), count + 1);
    EXPECT_EQ(document.history().back().label, "add light");
    EXPECT_EQ(state.selected, int(count));
    document.undo();
    EXPECT_EQ(document.model().scene.lights.size(), count);
}

TEST_F(PanelTest, AttenuationFieldEditsTheSelectedLight) {
    ui::LightsPanelState state;
    state.selected = 0;
    const auto lights = [&] { frame([&](Model& m) { ui::lights_panel(ctx, m.scene, state); }); };
    lights();
    const ui::WidgetRect c2 = HeadlessImGui::find(layout, "c2");
    drag(lights, (c2.min.x + c2.max.x) / 2, (c2.min.y + c2.max.y) / 2, 50.0f, 5);
    EXPECT_GT(document.model().scene.lights[0].attenuation.c2, 0.05);
    EXPECT_EQ(document.model().scene.lights[1].attenuation.c2, 0.0);
    EXPECT_EQ(document.history().back().label, "Light 1 c2");
}

TEST_F(PanelTest, ChoosingAGltfFileInTheRenderPanelSetsTheMeshToItsAbsolutePath) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("shadelab-ui-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "chair.glb") << "glTF";
    std::ofstream(folder / "notes.txt") << "not a mesh";
    document.model().scene.mesh = MeshSpec{MeshShape::file, 48, 96, ""};
    document.commit("file mesh");
    render_state.browser.directory = folder;

    const auto render = [&] { frame([&](Model& m) { ui::render_panel(ctx, m.scene, render_state); }); };
    render();
    EXPECT_TRUE(render_state.choosing_file) << "a file mesh with no file opens the browser";
    bool listed_notes = false;
    for (const ui::WidgetRect& r : layout) listed_notes |= r.label == "entry notes.txt";
    EXPECT_FALSE(listed_notes) << "only .gltf and .glb files are offered";
    const ui::WidgetRect entry = HeadlessImGui::find(layout, "entry chair.glb");
    const float x = (entry.min.x + entry.max.x) / 2, y = (entry.min.y + entry.max.y) / 2;
    imgui.mouse(x, y, false);
    for (int i = 0; i < 30; ++i) render();
    for (int click = 0; click < 2; ++click) {  // a double-click, within ImGui's 0.3 s
        imgui.mouse(x, y, true);
        render();
        imgui.mouse(x, y, false);
        render();
    }
    render();
    EXPECT_EQ(document.model().scene.mesh.path, (folder / "chair.glb").string());
    EXPECT_EQ(document.model().scene.mesh.shape, MeshShape::file);
    EXPECT_FALSE(render_state.choosing_file);
    EXPECT_EQ(document.history().back().label, "mesh file chair.glb");
    std::filesystem::remove_all(folder);
}

TEST_F(PanelTest, CheckboxInRenderPanelTogglesOnce) {
    const auto render = [&] { frame([&](Model& m) { ui::render_panel(ctx, m.scene, render_state); }); };
    render();
    const ui::WidgetRect box = HeadlessImGui::find(layout, "perspective-correct");
    const float x = box.min.x + 6, y = (box.min.y + box.max.y) / 2;
    imgui.mouse(x, y, false);
    render();
    imgui.mouse(x, y, true);
    render();
    imgui.mouse(x, y, false);
    render();
    render();
    EXPECT_FALSE(document.model().scene.render.perspective_correct);
    EXPECT_EQ(document.history().size(), 2u);
    document.undo();
    EXPECT_TRUE(document.model().scene.render.perspective_correct);
}

TEST_F(PanelTest, PreviewLeftDragOrbitsKeepingTheDistance) {
    ui::PreviewState state;
    ui::PreviewImage image;
    const auto preview = [&] {
        frame([&](Model& m) { ui::preview_panel(ctx, m.scene, image, state, 0, nullptr); });
    };
    preview();
    const ImVec2 centre((state.image_min.x + state.image_max.x) / 2, (state.image_min.y + state.image_max.y) / 2);
    const Camera before = document.model().scene.camera;
    drag(preview, centre.x, centre.y, 80.0f, 4);
    const Camera& after = document.model().scene.camera;
    EXPECT_NE(after.eye, before.eye);
    EXPECT_NEAR(glm::length(after.eye - after.target), glm::length(before.eye - before.target), 1e-9);
    EXPECT_EQ(document.history().size(), 2u);
    EXPECT_EQ(document.history().back().label, "orbit camera");
}

TEST_F(PanelTest, PreviewHoverMapsToTheFullResolutionPixel) {
    ui::PreviewState state;
    ui::PreviewImage image;
    const auto preview = [&] {
        frame([&](Model& m) { ui::preview_panel(ctx, m.scene, image, state, 0, nullptr); });
    };
    preview();
    // The image's top-left pixel, then the bottom-right one.
    imgui.mouse(state.image_min.x + 0.1f, state.image_min.y + 0.1f, false);
    preview();
    ASSERT_TRUE(state.hovered);
    EXPECT_EQ(*state.hovered, glm::ivec2(0, 0));
    imgui.mouse(state.image_max.x - 0.1f, state.image_max.y - 0.1f, false);
    preview();
    ASSERT_TRUE(state.hovered);
    EXPECT_EQ(*state.hovered, glm::ivec2(511, 511));
}

TEST(Shortcuts, CtrlZUndoesCtrlShiftZAndCtrlYRedo) {
    HeadlessImGui imgui;
    ImGuiIO& io = ImGui::GetIO();
    const auto press = [&](int key, bool ctrl, bool shift) {
        ui::Command command = ui::Command::none;
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
        io.KeysDown[key] = true;
        imgui.frame([&] { command = ui::shortcut_command(); });
        io.KeysDown[key] = false;
        imgui.frame([] {});
        return command;
    };
    EXPECT_EQ(press(GLFW_KEY_Z, true, false), ui::Command::undo);
    EXPECT_EQ(press(GLFW_KEY_Z, true, true), ui::Command::redo);
    EXPECT_EQ(press(GLFW_KEY_Y, true, false), ui::Command::redo);
    EXPECT_EQ(press(GLFW_KEY_S, true, false), ui::Command::save);
    EXPECT_EQ(press(GLFW_KEY_O, true, false), ui::Command::open);
    EXPECT_EQ(press(GLFW_KEY_E, true, false), ui::Command::export_);
    EXPECT_EQ(press(GLFW_KEY_Q, true, false), ui::Command::quit);
    EXPECT_EQ(press(GLFW_KEY_F1, false, false), ui::Command::help);
    EXPECT_EQ(press(GLFW_KEY_Z, false, false), ui::Command::none);
}

TEST(Shortcuts, ViewKeysPickTheViewsInTheSwitchsOrder) {
    HeadlessImGui imgui;
    ImGuiIO& io = ImGui::GetIO();
    const auto press = [&](int key, bool ctrl) {
        ui::ViewKey view;
        io.KeyCtrl = ctrl;
        io.KeysDown[key] = true;
        imgui.frame([&] { view = ui::view_shortcut(); });
        io.KeysDown[key] = false;
        io.KeyCtrl = false;
        imgui.frame([] {});
        return view;
    };
    ui::ViewState state;
    const ui::ViewKey three = press(GLFW_KEY_3, false);
    ASSERT_EQ(three.action, ui::ViewKey::Action::view);
    ui::choose_view(state, three.choice);
    EXPECT_EQ(state.view, (ViewSpec{ViewKind::term, {TermKind::diffuse, 0}}));
    const ui::ViewKey seven = press(GLFW_KEY_7, false);
    state.light = 1;
    ui::choose_view(state, seven.choice);
    EXPECT_EQ(state.view, (ViewSpec{ViewKind::term, {TermKind::n_dot_l, 1}}));
    ui::step_view_light(state, 5, 3);  // stays within the three lights
    EXPECT_EQ(state.view.term.light, 2u);
    EXPECT_EQ(press(GLFW_KEY_O, false).choice, 11u);
    EXPECT_EQ(press(GLFW_KEY_1, false).choice, 0u);
    EXPECT_EQ(press(GLFW_KEY_H, false).action, ui::ViewKey::Action::histogram);
    EXPECT_EQ(press(GLFW_KEY_RIGHT_BRACKET, false).action, ui::ViewKey::Action::next_light);
    EXPECT_EQ(press(GLFW_KEY_3, true).action, ui::ViewKey::Action::none) << "Ctrl+3 is not a view key";
}

}  // namespace
}  // namespace shadelab
