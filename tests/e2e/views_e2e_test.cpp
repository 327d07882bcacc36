// The preview's views under Xvfb: the diffuse view's texture holds the diffuse term
// of a headless render_terms through the clamp, and key 3 switches a running editor
// to that view.
#include "e2e/xvfb.h"

#include "core/formats/image_io.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"

#include <gtest/gtest.h>

#include <sstream>

namespace shadelab {
namespace {

using namespace e2e;

int byte(const Image& image, int x, int y, int c) { return int(image.at(x, y)[c] * 255.0f + 0.5f); }

class ViewsUnderXvfb : public testing::Test {
protected:
    void SetUp() override {
        if (!have("xvfb-run") || !have("xdotool") || !have("import"))
            GTEST_SKIP() << "needs xvfb-run, xdotool and ImageMagick's import (make test installs them)";
        preset = dir.write("bright.json", R"({"shadelab": 1, "name": "Bright",
            "material": {"ka": [0.4, 0.3, 0.3], "kd": [0.9, 0.5, 0.2], "ks": [0.8, 0.8, 0.8], "shininess": 20},
            "scene": {"ambient": [0.5, 0.5, 0.5], "render": {"width": 256, "height": 256}, "mesh": {"shape": "sphere", "stacks": 24, "slices": 48}}})");
        Model model;
        apply_preset(load_preset(preset), model);
        Renderer renderer;
        terms = render_terms(renderer, model.material, model.scene, build_mesh(model.scene.mesh),
                             TermRequest{{{TermKind::diffuse, 0}}});
    }
    // The diffuse term's display byte: clamp, round(255 v).
    int diffuse_byte(int x, int y, int c) const {
        const float v = terms.terms.front().at(x, y, c, terms.width);
        return v >= 1.0f ? 255 : v <= 0.0f ? 0 : int(v * 255.0f + 0.5f);
    }
    TempDir dir;
    std::string preset;
    TermRender terms;
};

TEST_F(ViewsUnderXvfb, TheDiffuseViewsTextureIsTheDiffuseTermThroughTheClamp) {
    const int code = run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --view diffuse --histogram " +
                                          "--screenshot '" + dir.path("shot.png") + "' --dump-preview '" + dir.path("preview.png") +
                                          "'\n");
    ASSERT_EQ(code, 0) << read_file(dir.path("log"));
    const Image preview = read_image(dir.path("preview.png"));
    ASSERT_EQ(preview.width, 256);
    ASSERT_EQ(preview.height, 256);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(byte(preview, x, y, c), diffuse_byte(x, y, c)) << x << "," << y;
}

TEST_F(ViewsUnderXvfb, KeyThreeSwitchesARunningEditorToTheDiffuseView) {
    ASSERT_EQ(run_in_xvfb(dir, "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 --screenshot '" + dir.path("layout.png") +
                                   "' --dump-layout '" + dir.path("layout.txt") + "'\n"),
              0)
        << read_file(dir.path("log"));
    const std::map<std::string, Rect> layout = read_layout(dir.path("layout.txt"));
    ASSERT_TRUE(layout.count("preview_image")) << read_file(dir.path("layout.txt"));
    const Rect r = layout.at("preview_image");
    std::ostringstream script;
    script << start_editor(preset) << "import -window root '" << dir.path("before.png") << "'\n"
           << press("3") << "sleep 1.5\n"
           << "import -window root '" << dir.path("after.png") << "'\n"
           << "kill $pid\n";
    ASSERT_EQ(run_in_xvfb(dir, script.str()), 0) << read_file(dir.path("log"));
    const Image before = read_image(dir.path("before.png")), after = read_image(dir.path("after.png"));
    int compared = 0, changed = 0;
    for (int j = 3; j <= 7; ++j)
        for (int i = 3; i <= 7; ++i) {
            const float u = i / 10.0f, v = j / 10.0f;
            const int sx = int(r.x0 + u * (r.x1 - r.x0)), sy = int(r.y0 + v * (r.y1 - r.y0));
            const int px = int(u * 256), py = int(v * 256);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(byte(after, sx, sy, c), diffuse_byte(px, py, c), 12) << u << "," << v;
                changed += std::abs(byte(after, sx, sy, c) - byte(before, sx, sy, c)) > 12;
            }
            ++compared;
        }
    EXPECT_GT(compared, 20);
    // The combined image has an ambient of 0.5 ka (about 50 of 255) everywhere; the diffuse view has not.
    EXPECT_GT(changed, 25) << "the combined image has ambient and specular; the diffuse view has not";
}

}  // namespace
}  // namespace shadelab
