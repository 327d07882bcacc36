// The Render panel driven to the ends of its ranges, headlessly: whatever the
// mouse makes of a field, the preset saved from it loads again.
#include "ui/headless_imgui.h"

#include "core/formats/preset_io.h"
#include "ui/panels.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

using test::HeadlessImGui;

class RenderPanelEnds : public testing::Test {
protected:
    HeadlessImGui imgui;
    Model model;
    ui::PanelContext ctx;
    ui::RenderPanelState state;
    std::vector<ui::WidgetRect> layout;

    void frame() {
        layout.clear();
        ctx.layout = &layout;
        imgui.frame([&] { ui::render_panel(ctx, model.scene, state); });
    }
    // Presses in the middle of `label`'s field, moves by dx, releases.
    void drag(const std::string& label, float dx) {
        frame();
        const ui::WidgetRect r = HeadlessImGui::find(layout, label);
        const float x = (r.min.x + r.max.x) / 2, y = (r.min.y + r.max.y) / 2;
        imgui.mouse(x, y, false);
        for (int i = 0; i < 30; ++i) frame();
        imgui.mouse(x, y, true);
        frame();
        for (int i = 1; i <= 10; ++i) {
            imgui.mouse(x + dx * float(i) / 10.0f, y, true);
            frame();
        }
        imgui.mouse(x + dx, y, false);
        frame();
        frame();
    }
    // The model, saved and loaded again; a refusal fails the test.
    void expect_loads() {
        Preset preset;
        preset.material = model.material;
        preset.scene = model.scene;
        try {
            const Preset loaded = parse_preset(format_preset(preset), "saved.json");
            EXPECT_EQ(loaded.scene->mesh, model.scene.mesh);
        } catch (const PresetError& e) {
            ADD_FAILURE() << "the editor saved a preset it cannot open: " << e.what();
        }
    }
};

// A torus's segments, dragged as far down as the mouse goes, stop at 3: the
// loader's and the schema's minimum (docs/preset.schema.json).
TEST_F(RenderPanelEnds, TorusSegmentsStopAtThree) {
    model.scene.mesh.shape = MeshShape::torus;
    model.scene.mesh.stacks = 5;
    model.scene.mesh.slices = 5;
    drag("tube segments", -200.0f);
    EXPECT_EQ(model.scene.mesh.stacks, 3);
    drag("ring segments", -200.0f);
    EXPECT_EQ(model.scene.mesh.slices, 3);
    expect_loads();
}

TEST_F(RenderPanelEnds, SphereSubdivisionsStopAtTheLoadersMinimum) {
    model.scene.mesh.stacks = 4;
    model.scene.mesh.slices = 5;
    drag("stacks", -200.0f);
    drag("slices", -200.0f);
    EXPECT_EQ(model.scene.mesh.stacks, 2);
    EXPECT_EQ(model.scene.mesh.slices, 3);
    expect_loads();
}

TEST_F(RenderPanelEnds, FieldOfViewAtBothEndsLoads) {
    drag("fov y", -400.0f);
    EXPECT_GT(model.scene.camera.fov_y, 0.0);
    expect_loads();
    drag("fov y", 2000.0f);
    EXPECT_LE(model.scene.camera.fov_y, 179.9);
    expect_loads();
}

// Drags the first of a vector field's three numbers left one pixel a frame:
// each step is 0.02 of the field (rounded to its two decimals), so the drag
// meets every value on its way; `each_frame` checks the model after every frame.
template <class Draw, class Check>
void drag_first_component(HeadlessImGui& imgui, std::vector<ui::WidgetRect>& layout, const Draw& frame,
                          const std::string& label, int pixels, const Check& each_frame) {
    frame();
    const ui::WidgetRect r = HeadlessImGui::find(layout, label);
    const float x = r.min.x + 6.0f, y = (r.min.y + r.max.y) / 2;
    imgui.mouse(x, y, false);
    for (int i = 0; i < 30; ++i) frame();
    imgui.mouse(x, y, true);
    frame();
    for (int i = 1; i <= pixels; ++i) {
        imgui.mouse(x - float(i), y, true);
        frame();
        each_frame();
    }
    imgui.mouse(x - float(pixels), y, false);
    frame();
    frame();
}

// The camera's eye dragged onto its target: the loader refuses that preset
// (no view direction), so the field never lands there; it stops one step short.
TEST_F(RenderPanelEnds, TheEyeStopsShortOfTheTarget) {
    model.scene.camera.target = {0, 0, 0};
    model.scene.camera.eye = {0.1, 0, 0};
    int frames_on_target = 0;
    drag_first_component(imgui, layout, [this] { frame(); }, "eye", 20,
                         [&] { frames_on_target += model.scene.camera.eye == model.scene.camera.target; });
    EXPECT_EQ(frames_on_target, 0);
    EXPECT_NEAR(model.scene.camera.eye.x, 0.02, 1e-9);  // the drag went on towards the target, and stopped before it
    expect_loads();
}

class LightsPanelEnds : public testing::Test {
protected:
    HeadlessImGui imgui;
    Model model;
    ui::PanelContext ctx;
    ui::LightsPanelState state;
    std::vector<ui::WidgetRect> layout;

    void frame() {
        layout.clear();
        ctx.layout = &layout;
        imgui.frame([&] { ui::lights_panel(ctx, model.scene, state); });
    }
};

// A directional light's direction dragged to [0, 0, 0]: no direction at all,
// which the loader refuses; the field keeps the last direction instead.
TEST_F(LightsPanelEnds, ADirectionNeverBecomesZero) {
    state.selected = 0;
    model.scene.lights[0].type = LightType::directional;
    model.scene.lights[0].direction = {0.1, 0, 0};
    int frames_at_zero = 0;
    drag_first_component(imgui, layout, [this] { frame(); }, "direction", 20,
                         [&] { frames_at_zero += model.scene.lights[0].direction == Vec3(0.0); });
    EXPECT_EQ(frames_at_zero, 0);
    EXPECT_NEAR(model.scene.lights[0].direction.x, 0.02, 1e-9);
    Preset preset;
    preset.material = model.material;
    preset.scene = model.scene;
    try {
        const Preset loaded = parse_preset(format_preset(preset), "saved.json");
        EXPECT_EQ(loaded.scene->lights[0].direction, model.scene.lights[0].direction);
    } catch (const PresetError& e) {
        ADD_FAILURE() << "the editor saved a preset it cannot open: " << e.what();
    }
}

}  // namespace
}  // namespace shadelab
