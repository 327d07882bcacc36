// Preset thumbnails: rendered off the UI thread, errors reported, not thrown.
#include "editor/session/thumbnails.h"

#include "core/formats/mesh_source.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace shadelab::editor {
namespace {

struct Files {
    std::filesystem::path dir;
    Files() {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-thumbs-XXXXXX").string();
        dir = mkdtemp(pattern.data());
    }
    ~Files() { std::filesystem::remove_all(dir); }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return dir / name;
    }
};

TEST(Thumbnails, AMaterialPresetIsShownOnTheDefaultScene) {
    Files files;
    const auto path = files.write("red.json", R"({"shadelab": 1, "material": {"kd": [1, 0, 0], "ks": [0, 0, 0]}})");
    const Thumbnail t = render_thumbnail(path, 32);
    ASSERT_TRUE(t.error.empty()) << t.error;
    ASSERT_EQ(t.rgb.size(), 32u * 32u * 3u);
    // The same picture rendered directly: the default scene at 32 x 32, tessellation capped at 32 x 64.
    Material m;
    m.kd = {1, 0, 0};
    m.ks = {0, 0, 0};
    Scene s;
    s.render.width = s.render.height = 32;
    s.mesh.stacks = 32;
    s.mesh.slices = 64;
    Renderer renderer;
    EXPECT_EQ(t.rgb, to_display_bytes(apply_overflow(renderer.render(m, s, build_mesh(s.mesh)), s.render.overflow)));
}

TEST(Thumbnails, ABrokenPresetGivesItsErrorAndNoImage) {
    Files files;
    const auto path = files.write("bad.json", R"({"shadelab": 1, "material": {"kd": [1, "x", 0]}})");
    const Thumbnail t = render_thumbnail(path, 32);
    EXPECT_TRUE(t.rgb.empty());
    EXPECT_NE(t.error.find("bad.json: material.kd[1]"), std::string::npos) << t.error;
}

TEST(Thumbnails, TheBackgroundRendererDeliversEveryRequest) {
    Files files;
    ThumbnailRenderer renderer({}, 16);
    for (int i = 0; i < 5; ++i) {
        const std::string name = std::string("p") + char('0' + i) + ".json";
        const auto path = files.write(name, R"({"shadelab": 1})");
        renderer.request(path, std::filesystem::last_write_time(path));
    }
    renderer.wait_idle();
    const std::vector<Thumbnail> done = renderer.take();
    ASSERT_EQ(done.size(), 5u);
    for (const Thumbnail& t : done) EXPECT_EQ(t.rgb.size(), 16u * 16u * 3u);
}

}  // namespace
}  // namespace shadelab::editor
