// The document's history: steps, undo, redo, jumps, the dirty flag.
#include "editor/session/document.h"

#include <gtest/gtest.h>

namespace shadelab::editor {
namespace {

TEST(Document, CommitRecordsOnlyChanges) {
    Document d;
    EXPECT_FALSE(d.commit("nothing"));
    d.model().material.shininess = 10;
    EXPECT_TRUE(d.pending());
    EXPECT_TRUE(d.commit("n"));
    EXPECT_FALSE(d.pending());
    EXPECT_FALSE(d.commit("n again"));
    ASSERT_EQ(d.history().size(), 2u);
    EXPECT_EQ(d.history()[1].label, "n");
}

TEST(Document, UndoRedoWalkTheSteps) {
    Document d;
    for (double n : {10.0, 20.0, 30.0}) {
        d.model().material.shininess = n;
        d.commit("n");
    }
    d.undo();
    EXPECT_EQ(d.model().material.shininess, 20.0);
    d.undo();
    d.undo();
    EXPECT_EQ(d.model().material.shininess, Material{}.shininess);
    EXPECT_FALSE(d.can_undo());
    d.undo();  // nothing more to undo: no change
    EXPECT_EQ(d.model().material.shininess, Material{}.shininess);
    d.redo();
    d.redo();
    EXPECT_EQ(d.model().material.shininess, 20.0);
    // A new edit after an undo drops the redo steps.
    d.model().material.shininess = 99;
    d.commit("n");
    EXPECT_FALSE(d.can_redo());
    EXPECT_EQ(d.history().size(), 4u);
}

TEST(Document, UndoDuringAnEditDropsTheEditFirst) {
    Document d;
    d.model().material.shininess = 10;
    d.commit("n");
    d.model().material.shininess = 500;  // still being dragged
    d.undo();
    EXPECT_EQ(d.model().material.shininess, 10.0);
}

TEST(Document, JumpToAnyStep) {
    Document d;
    d.model().scene.ambient = {1, 0, 0};
    d.commit("La");
    d.model().scene.lights.pop_back();
    d.commit("remove light");
    d.jump_to(0);
    EXPECT_TRUE(d.model() == Document().model());
    d.jump_to(2);
    EXPECT_EQ(d.model().scene.lights.size(), 1u);
    d.jump_to(17);  // out of range: ignored
    EXPECT_EQ(d.current_step(), 2u);
}

TEST(Document, DirtyUntilSavedAndAfterUndoingBackIsClean) {
    Document d;
    EXPECT_FALSE(d.dirty());
    d.model().material.kd = {0, 0, 1};
    EXPECT_TRUE(d.dirty());
    d.commit("kd");
    d.undo();
    EXPECT_FALSE(d.dirty());
    d.redo();
    d.mark_saved("/tmp/x.json", "x");
    EXPECT_FALSE(d.dirty());
    EXPECT_EQ(d.name(), "x");
}

TEST(Document, OpenTakesDefaultsForMissingPartsAndResetsHistory) {
    Document d;
    d.model().material.shininess = 3;
    d.commit("n");
    Preset p;
    p.name = "Rig";
    Scene s;
    s.ambient = {0.5, 0.5, 0.5};
    p.scene = s;
    d.open(p, "/tmp/rig.json");
    EXPECT_EQ(d.history().size(), 1u);
    EXPECT_EQ(d.model().material, Material{});
    EXPECT_EQ(d.model().scene.ambient, Vec3(0.5));
    EXPECT_EQ(d.name(), "Rig");
    EXPECT_FALSE(d.dirty());
    const Preset back = d.to_preset();
    EXPECT_EQ(back.name, "Rig");
    EXPECT_EQ(*back.scene, s);
}

TEST(Document, RestoredWorkIsUnsaved) {
    Document d;
    Preset p;
    p.name = "Autosaved";
    p.material = Material{};
    d.restore(p);
    EXPECT_TRUE(d.dirty());
    EXPECT_TRUE(d.path().empty());
    d.mark_saved("/tmp/a.json", "a");
    EXPECT_FALSE(d.dirty());
}

TEST(Document, HistoryIsBounded) {
    Document d;
    for (std::size_t i = 0; i < Document::kMaxHistory + 50; ++i) {
        d.model().material.shininess = 1.0 + double(i);
        d.commit("n");
    }
    EXPECT_EQ(d.history().size(), Document::kMaxHistory);
    EXPECT_EQ(d.model().material.shininess, double(Document::kMaxHistory + 49) + 1.0);
}

}  // namespace
}  // namespace shadelab::editor
