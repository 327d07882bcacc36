#include "editor/cli/output_template.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

const std::map<std::string, std::string> kGold{{"name", "gold"}, {"preset", "Gold"}, {"shading", "phong"}, {"index", "03"}};

TEST(OutputTemplate, ExpandsPlaceholders) {
    EXPECT_EQ(OutputTemplate("thumbs/{name}_{shading}.png").expand(kGold), "thumbs/gold_phong.png");
    EXPECT_EQ(OutputTemplate("{index}-{preset}.exr").expand(kGold), "03-Gold.exr");
    EXPECT_EQ(OutputTemplate("{{{name}}}.png").expand(kGold), "{gold}.png");
    EXPECT_EQ(OutputTemplate("{name}.png").expand_in(kGold, "out"), "out/gold.png");
    EXPECT_EQ(OutputTemplate("a/../{name}.png").expand_in(kGold, "out"), "out/gold.png");
    EXPECT_EQ(OutputTemplate("/abs/x.png").expand(kGold), "/abs/x.png");
}

TEST(OutputTemplate, LiteralFolder) {
    EXPECT_EQ(OutputTemplate("thumbs/{name}.png").literal_folder(), "thumbs/");
    EXPECT_EQ(OutputTemplate("thumbs/a{name}/x.png").literal_folder(), "thumbs/");
    EXPECT_EQ(OutputTemplate("{name}.png").literal_folder(), "");
    EXPECT_EQ(OutputTemplate("/tmp/x/gold.png").literal_folder(), "/tmp/x");
}

TEST(OutputTemplate, ValuesCannotLeaveTheFolder) {
    std::map<std::string, std::string> hostile = kGold;
    for (const char* name : {"../../etc/passwd", "..", ".", "/etc/x", "a\\b", "a\nb", ""}) {
        hostile["name"] = name;
        const std::filesystem::path p = OutputTemplate("thumbs/{name}.png").expand(hostile);
        EXPECT_TRUE(path_is_inside(p, "thumbs")) << name << " -> " << p;
        EXPECT_EQ(p.parent_path(), "thumbs") << name << " -> " << p;
    }
    hostile["name"] = "..";
    EXPECT_EQ(OutputTemplate("{name}").expand_in(hostile, "out"), "out/_");
    hostile["name"] = std::string(300, 'x');
    EXPECT_EQ(OutputTemplate("{name}.png").expand(hostile).string().size(), 204u);
}

TEST(OutputTemplate, LiteralTextCannotLeaveTheFolderEither) {
    EXPECT_THROW(OutputTemplate("{name}/../../x.png").expand(kGold), TemplateError);
    EXPECT_THROW(OutputTemplate("../{name}.png").expand_in(kGold, "out"), TemplateError);
    EXPECT_THROW(OutputTemplate("/etc/{name}.png").expand_in(kGold, "out"), TemplateError);
    EXPECT_THROW(OutputTemplate("thumbs/{name}/..").expand(kGold), TemplateError);
}

TEST(OutputTemplate, Errors) {
    try {
        OutputTemplate("{nmae}.png");
        FAIL();
    } catch (const TemplateError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "output template \"{nmae}.png\": unknown placeholder {nmae} (known: {name}, {preset}, {index}, {frame}, "
                  "{shading}, {specular_model}, {viewer}, {overflow}, {mesh}, {width}, {height}, {aov})");
    }
    EXPECT_THROW(OutputTemplate("{name.png"), TemplateError);
    EXPECT_THROW(OutputTemplate("name}.png"), TemplateError);
    EXPECT_THROW(OutputTemplate("{frame}.png").expand(kGold), TemplateError);  // no value
}

TEST(OutputTemplate, FrameSuffix) {
    EXPECT_EQ(OutputTemplate("spin/{name}.png").with_frame_suffix().text(), "spin/{name}_{frame}.png");
    EXPECT_EQ(OutputTemplate("a.b/{name}").with_frame_suffix().text(), "a.b/{name}_{frame}");
}

TEST(OutputTemplate, PathIsInside) {
    EXPECT_TRUE(path_is_inside("a.png", ""));
    EXPECT_TRUE(path_is_inside("thumbs/a.png", "thumbs/"));
    EXPECT_TRUE(path_is_inside("thumbs/x/../a.png", "thumbs"));
    EXPECT_FALSE(path_is_inside("thumbs", "thumbs"));
    EXPECT_FALSE(path_is_inside("thumbsx/a.png", "thumbs"));
    EXPECT_FALSE(path_is_inside("../a.png", ""));
    EXPECT_FALSE(path_is_inside("/a.png", "thumbs"));
}

}  // namespace
}  // namespace shadelab
