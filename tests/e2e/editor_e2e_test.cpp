// The real editor under Xvfb: it starts, shows the preview, the preview's
// texture holds exactly the pixels `shadelab render` writes, and a mouse drag
// on a material field (xdotool) changes the preview.
#include "e2e/xvfb.h"

#include "core/formats/image_io.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace shadelab {
namespace {

using namespace e2e;

int byte(const Image& image, int x, int y, int c) { return int(image.at(x, y)[c] * 255.0f + 0.5f); }

class EditorUnderXvfb : public testing::Test {
protected:
    void SetUp() override {
        if (!have("xvfb-run") || !have("xdotool") || !have("import"))
            GTEST_SKIP() << "needs xvfb-run, xdotool and ImageMagick's import (make test installs them)";
        preset = dir.write("red.json", R"({"shadelab": 1, "name": "Red",
            "material": {"ka": [0.1, 0.0, 0.0], "kd": [0.8, 0.1, 0.1], "ks": [0.5, 0.5, 0.5], "shininess": 30},
            "scene": {"render": {"width": 320, "height": 320}, "mesh": {"shape": "sphere", "stacks": 24, "slices": 48}}})");
    }
    TempDir dir;
    std::string preset;
};

TEST_F(EditorUnderXvfb, ScreenshotShowsThePreviewAndItsTextureEqualsAHeadlessRender) {
    const int code = run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --frames 3 --screenshot '" +
                                          dir.path("shot.png") + "' --dump-preview '" + dir.path("preview.png") +
                                          "' --dump-layout '" + dir.path("layout.txt") + "'\n" + "\"$SHADELAB\" render '" +
                                          preset + "' -o '" + dir.path("render.png") + "'\n");
    ASSERT_EQ(code, 0) << read_file(dir.path("log"));

    // The texture the preview shows holds exactly the headless render's pixels.
    const Image preview = read_image(dir.path("preview.png"));
    const Image render = read_image(dir.path("render.png"));
    ASSERT_EQ(preview.width, 320);
    ASSERT_EQ(preview.height, 320);
    ASSERT_EQ(render.width, 320);
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(byte(preview, x, y, c), byte(render, x, y, c)) << x << "," << y;

    // The window shows that image where the layout says the preview is.
    const Image shot = read_image(dir.path("shot.png"));
    ASSERT_EQ(shot.width, 1280);
    ASSERT_EQ(shot.height, 800);
    const std::map<std::string, Rect> layout = read_layout(dir.path("layout.txt"));
    ASSERT_TRUE(layout.count("preview_image")) << read_file(dir.path("layout.txt"));
    const Rect r = layout.at("preview_image");
    EXPECT_GT(r.x1 - r.x0, 400.0f) << "the preview is the largest area";
    int compared = 0;
    for (float v = 0.3f; v <= 0.7f; v += 0.05f)
        for (float u = 0.3f; u <= 0.7f; u += 0.05f) {
            const int sx = int(r.x0 + u * (r.x1 - r.x0)), sy = int(r.y0 + v * (r.y1 - r.y0));
            const int px = int(u * 320), py = int(v * 320);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(byte(shot, sx, sy, c), byte(render, px, py, c), 12) << u << "," << v;
            ++compared;
        }
    EXPECT_GT(compared, 50);
    // The sphere's centre is red: the material, not a blank texture.
    const int cx = int((r.x0 + r.x1) / 2), cy = int((r.y0 + r.y1) / 2);
    EXPECT_GT(byte(shot, cx, cy, 0), 2 * byte(shot, cx, cy, 1));
}

TEST_F(EditorUnderXvfb, XdotoolDragOnAMaterialFieldChangesThePreview) {
    // Where the widgets are, from a scripted run of the same window size.
    ASSERT_EQ(run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --screenshot '" + dir.path("layout.png") +
                                   "' --dump-layout '" + dir.path("layout.txt") + "'\n"),
              0)
        << read_file(dir.path("log"));
    const std::map<std::string, Rect> layout = read_layout(dir.path("layout.txt"));
    ASSERT_TRUE(layout.count("kd") && layout.count("preview_image")) << read_file(dir.path("layout.txt"));
    const Rect kd = layout.at("kd"), p = layout.at("preview_image");
    const int x = int((kd.x0 + kd.x1) / 2), y = int((kd.y0 + kd.y1) / 2);  // kd's green channel
    const int cx = int((p.x0 + p.x1) / 2), cy = int((p.y0 + p.y1) / 2);
    std::ostringstream script;
    script << start_editor(preset) << "import -window root '" << dir.path("before.png") << "'\n"
           << drag_right(x, y) << "sleep 1.5\n"
           << "import -window root '" << dir.path("after.png") << "'\n"
           << "kill $pid\n";
    ASSERT_EQ(run_in_xvfb(dir, script.str()), 0) << read_file(dir.path("log"));
    const Image before = read_image(dir.path("before.png")), after = read_image(dir.path("after.png"));
    // kd's green channel went up by about 150 px x 0.002 = 0.3: the lit sphere is greener.
    EXPECT_GT(byte(after, cx, cy, 1), byte(before, cx, cy, 1) + 20)
        << "before " << byte(before, cx, cy, 1) << " after " << byte(after, cx, cy, 1);
    EXPECT_NEAR(byte(after, cx, cy, 0), byte(before, cx, cy, 0), 3);
}

// Where kd's green channel field and the preview's centre are, from a scripted
// run of the same window size.
struct KdAndPreview {
    int x = 0, y = 0, cx = 0, cy = 0;
};

class EditorSessions : public EditorUnderXvfb {
protected:
    KdAndPreview locate() {
        EXPECT_EQ(run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --screenshot '" +
                                       dir.path("layout.png") + "' --dump-layout '" + dir.path("layout.txt") + "'\n"),
                  0)
            << read_file(dir.path("log"));
        const std::map<std::string, Rect> layout = read_layout(dir.path("layout.txt"));
        EXPECT_TRUE(layout.count("kd") && layout.count("preview_image")) << read_file(dir.path("layout.txt"));
        if (!layout.count("kd") || !layout.count("preview_image")) return {};
        const Rect kd = layout.at("kd"), p = layout.at("preview_image");
        return {int((kd.x0 + kd.x1) / 2), int((kd.y0 + kd.y1) / 2), int((p.x0 + p.x1) / 2), int((p.y0 + p.y1) / 2)};
    }
};

TEST_F(EditorSessions, QuittingWithUnsavedChangesAsksFirstAndACleanDocumentQuitsAtOnce) {
    const KdAndPreview at = locate();
    std::ostringstream script;
    // Clean: Ctrl+Q ends the process at once.
    script << start_editor(preset) << "xdotool mousemove 640 400\n" << press("ctrl+q")
           << "for i in $(seq 50); do kill -0 $pid 2> /dev/null || break; sleep 0.1; done\n"
           << "if kill -0 $pid 2> /dev/null; then echo 'a clean document did not quit'; kill $pid; exit 3; fi\n"
           << "wait $pid\n"
           // Edited: Ctrl+Q asks; Escape cancels the question; the editor is still running.
           << start_editor(preset) << drag_right(at.x, at.y) << "sleep 0.5\n"
           << "xdotool mousemove 640 400\n" << press("ctrl+q") << "sleep 1.5\n"
           << "kill -0 $pid || { echo 'quit without asking'; exit 4; }\n"
           << "import -window root '" << dir.path("question.png") << "'\n"
           << press("Escape") << "sleep 1\n"
           << "kill -0 $pid || { echo 'Escape quit'; exit 5; }\n"
           << "import -window root '" << dir.path("cancelled.png") << "'\n"
           << "kill $pid\n";
    ASSERT_EQ(run_in_xvfb(dir, script.str()), 0) << read_file(dir.path("log"));
    // The question dims the window behind it (ImGui's modal background); cancelling lifts it.
    const Image question = read_image(dir.path("question.png")), cancelled = read_image(dir.path("cancelled.png"));
    EXPECT_LT(byte(question, at.cx, at.cy, 1) + 10, byte(cancelled, at.cx, at.cy, 1))
        << "question " << byte(question, at.cx, at.cy, 1) << " cancelled " << byte(cancelled, at.cx, at.cy, 1);
}

TEST_F(EditorSessions, AfterACrashTheNextStartRestoresTheAutosavedWork) {
    const KdAndPreview at = locate();
    // Two X servers, one per session: the X server of the killed editor is not
    // trusted to survive a client killed in the middle of drawing.
    std::ostringstream crash;
    crash << start_editor(preset) << "import -window root '" << dir.path("before.png") << "'\n"
          << drag_right(at.x, at.y) << "sleep 3.5\n"  // the autosave follows 2 s after the last change
          << "kill -9 $pid\nwait $pid || true\n";
    ASSERT_EQ(run_in_xvfb(dir, crash.str()), 0) << read_file(dir.path("log"));
    std::ostringstream script;
    script << start_editor(preset) << "xdotool mousemove 640 400\n" << press("Return") << "sleep 1.5\n"
           << "xdotool mousemove 5 790\nsleep 1\n"
           << "import -window root '" << dir.path("restored.png") << "'\n"
           << "xdotool search --name Shadelab getwindowname > '" << dir.path("title.txt") << "'\n"
           << "kill $pid\n";
    ASSERT_EQ(run_in_xvfb(dir, script.str()), 0) << read_file(dir.path("log"));
    const Image before = read_image(dir.path("before.png")), restored = read_image(dir.path("restored.png"));
    // The restored kd is the dragged one: the sphere is greener than the preset's.
    EXPECT_GT(byte(restored, at.cx, at.cy, 1), byte(before, at.cx, at.cy, 1) + 20)
        << "before " << byte(before, at.cx, at.cy, 1) << " restored " << byte(restored, at.cx, at.cy, 1);
    EXPECT_NE(read_file(dir.path("title.txt")).find(" *"), std::string::npos)
        << "restored work is unsaved: " << read_file(dir.path("title.txt"));
}

TEST_F(EditorUnderXvfb, AGltfMeshBesideThePresetIsFoundAndPreviewedAsTheHeadlessRender) {
    const std::string gltf_preset = dir.write("chair.json", R"({"shadelab": 1, "name": "Chair",
            "material": {"ka": [0.1, 0.1, 0.0], "kd": [0.2, 0.6, 0.3], "ks": [0.4, 0.4, 0.4], "shininess": 15},
            "scene": {"render": {"width": 200, "height": 160}, "mesh": {"shape": "file", "path": "meshes/torus.glb"}}})");
    const int code = run_in_xvfb(dir, "mkdir -p '" + dir.path("meshes") + "'\n\"$SHADELAB\" export '" + preset + "' -o '" +
                                          dir.path("meshes/torus.glb") + "' --mesh torus\n" + "cd /\n" +
                                          "\"$SHADELAB\" --preset '" + gltf_preset + "' --size 1280x800 --frames 3 --screenshot '" +
                                          dir.path("shot.png") + "' --dump-preview '" + dir.path("preview.png") + "'\n" +
                                          "\"$SHADELAB\" render '" + gltf_preset + "' -o '" + dir.path("render.png") + "'\n");
    ASSERT_EQ(code, 0) << read_file(dir.path("log"));
    const Image preview = read_image(dir.path("preview.png")), render = read_image(dir.path("render.png"));
    ASSERT_EQ(preview.width, 200);
    ASSERT_EQ(preview.height, 160);
    int covered = 0;
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 200; ++x) {
            for (int c = 0; c < 3; ++c) ASSERT_EQ(byte(preview, x, y, c), byte(render, x, y, c)) << x << "," << y;
            covered += byte(render, x, y, 1) > 0;
        }
    EXPECT_GT(covered, 2000) << "the torus is drawn, not an empty frame";
}

TEST_F(EditorUnderXvfb, AGltfAssetOpensAsItsFirstMaterialOnItsOwnMesh) {
    // The asset: red.json's material and scene on a torus (shadelab export), opened as `shadelab FILE.glb`.
    // The same material and scene with the asset as a file mesh, rendered headless, is what the preview must show;
    // the title (named after the material, unsaved) is asserted in tests/session/gltf_open_test.cpp.
    const std::string same = dir.write("same.json", R"({"shadelab": 1, "name": "Red",
            "material": {"ka": [0.1, 0.0, 0.0], "kd": [0.8, 0.1, 0.1], "ks": [0.5, 0.5, 0.5], "shininess": 30},
            "scene": {"render": {"width": 320, "height": 320}, "mesh": {"shape": "file", "path": "torus.glb"}}})");
    const int code = run_in_xvfb(dir, "\"$SHADELAB\" export '" + preset + "' -o '" + dir.path("torus.glb") + "' --mesh torus\n" +
                                          "\"$SHADELAB\" '" + dir.path("torus.glb") + "' --size 1280x800 --frames 3 --screenshot '" +
                                          dir.path("shot.png") + "' --dump-preview '" + dir.path("preview.png") + "'\n" +
                                          "\"$SHADELAB\" render '" + same + "' -o '" + dir.path("render.png") + "'\n" +
                                          "\"$SHADELAB\" render '" + preset + "' -o '" + dir.path("sphere.png") + "'\n");
    ASSERT_EQ(code, 0) << read_file(dir.path("log"));
    const Image preview = read_image(dir.path("preview.png")), render = read_image(dir.path("render.png"));
    const Image sphere = read_image(dir.path("sphere.png"));
    ASSERT_EQ(preview.width, 320);
    ASSERT_EQ(preview.height, 320);
    int covered = 0, unlike_the_sphere = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x) {
            for (int c = 0; c < 3; ++c) ASSERT_EQ(byte(preview, x, y, c), byte(render, x, y, c)) << x << "," << y;
            covered += byte(render, x, y, 0) > 0;
            unlike_the_sphere += byte(render, x, y, 0) != byte(sphere, x, y, 0);
        }
    EXPECT_GT(covered, 2000) << "the torus is drawn";
    EXPECT_GT(unlike_the_sphere, 2000) << "the asset's torus, not the sphere of the scene in its extras";
}

}  // namespace
}  // namespace shadelab
