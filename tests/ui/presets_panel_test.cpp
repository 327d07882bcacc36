// The presets panel on a bare ImGui context: search, apply, broken entries.
#include "ui/headless_imgui.h"

#include "ui/presets_panel.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

using test::HeadlessImGui;

std::vector<LibraryEntry> entries() {
    LibraryEntry gold;
    gold.name = "gold";
    gold.category = "materials";
    gold.origin = PresetOrigin::shipped;
    gold.path = "/shipped/materials/gold.json";
    gold.has_material = true;
    gold.description = "Classic OpenGL gold";
    LibraryEntry broken;
    broken.name = "mine";
    broken.category = "user";
    broken.path = "/user/mine.json";
    broken.problem = "mine.json: material.kd[1]: expected a number in [0,1], got \"x\"";
    return {broken, gold};
}

struct PresetsPanelTest : testing::Test {
    HeadlessImGui imgui;
    ui::PanelContext ctx;
    std::vector<ui::WidgetRect> layout;
    ui::PresetsPanelState state;
    ui::PresetAction frame() {
        ui::PresetAction action;
        layout.clear();
        ctx.layout = &layout;
        imgui.frame([&] { action = ui::presets_panel(ctx, state, entries(), [](const LibraryEntry&) { return nullptr; }, "", false); });
        return action;
    }
    ui::PresetAction click(const std::string& label) {
        frame();
        const ui::WidgetRect r = HeadlessImGui::find(layout, label);
        const float x = (r.min.x + r.max.x) / 2, y = (r.min.y + r.max.y) / 2;
        for (int i = 0; i < 30; ++i) {
            imgui.mouse(x, y, false);
            frame();
        }
        imgui.mouse(x, y, true);
        ui::PresetAction a = frame();
        imgui.mouse(x, y, false);
        const ui::PresetAction b = frame();
        return a.kind != ui::PresetAction::Kind::none ? a : b;
    }
};

TEST_F(PresetsPanelTest, ClickingAnEntryAppliesItWithTheChosenPart) {
    state.part = ui::ApplyPart::material;
    const ui::PresetAction action = click("preset gold");
    EXPECT_EQ(action.kind, ui::PresetAction::Kind::apply);
    EXPECT_EQ(action.name, "gold");
    EXPECT_EQ(action.part, ui::ApplyPart::material);
    EXPECT_EQ(state.selected, "gold");
}

TEST_F(PresetsPanelTest, ABrokenPresetIsListedButNotApplied) {
    frame();
    EXPECT_NO_THROW(HeadlessImGui::find(layout, "preset mine")) << "broken presets are listed, not hidden";
    const ui::PresetAction action = click("preset mine");
    EXPECT_EQ(action.kind, ui::PresetAction::Kind::none);
    EXPECT_EQ(state.selected, "mine");
}

TEST_F(PresetsPanelTest, SearchFiltersByNameAndDescription) {
    state.search = "opengl";
    frame();
    EXPECT_NO_THROW(HeadlessImGui::find(layout, "preset gold"));
    EXPECT_THROW(HeadlessImGui::find(layout, "preset mine"), std::runtime_error);
    state.search = "zzz";
    frame();
    EXPECT_THROW(HeadlessImGui::find(layout, "preset gold"), std::runtime_error);
}

}  // namespace
}  // namespace shadelab
