// shadelab render on many presets: --json, --shard, --contact-sheet,
// --compare, --turntable, standard input and output, EXR, exit codes.
#include "cli/run.h"

#include "core/formats/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

namespace shadelab {
namespace {

using Json = nlohmann::json;

std::vector<Json> json_lines(const std::string& out) {
    std::vector<Json> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));
    return lines;
}

std::string preset_text(const std::string& name, double shininess, const std::string& kd, int w = 24, int h = 20) {
    return R"({"shadelab": 1, "name": ")" + name + R"(", "material": {"kd": )" + kd +
           R"(, "shininess": )" + std::to_string(shininess) + R"(}, "scene": {"render": {"width": )" + std::to_string(w) +
           R"(, "height": )" + std::to_string(h) + "}}}";
}

// The pixels of `sheet` in the w x h rectangle at (x0, y0).
Image crop(const Image& sheet, int x0, int y0, int w, int h) {
    Image out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) out.at(x, y) = sheet.at(x0 + x, y0 + y);
    return out;
}

void expect_same_pixels(const Image& a, const Image& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << what << " pixel " << i;
}

std::vector<std::string> shipped_presets() {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(SHADELAB_SOURCE_DIR "/presets"))
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(RenderBatch, EveryShippedPresetWithJson) {
    TempDir dir;
    const std::vector<std::string> presets = shipped_presets();
    ASSERT_FALSE(presets.empty());
    const CommandResult r = run_shadelab({"render", SHADELAB_SOURCE_DIR "/presets", "--out-dir", dir.path("thumbs"),
                                          "--size", "32", "--json", "--jobs", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Json> lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), presets.size()) << r.out;
    std::set<std::string> inputs;
    for (const Json& line : lines) {
        EXPECT_TRUE(line.at("ok").get<bool>()) << line;
        EXPECT_EQ(line.at("pixels").get<long long>(), 32 * 32);
        EXPECT_EQ(line.at("width").get<int>(), 32);
        EXPECT_GT(line.at("milliseconds").get<double>(), 0.0);
        EXPECT_TRUE(line.at("warnings").is_array());
        const std::string input = line.at("input").get<std::string>();
        inputs.insert(input);
        const std::string path = line.at("path").get<std::string>();
        EXPECT_EQ(path, dir.path("thumbs") + "/" + std::filesystem::path(input).stem().string() + ".png");
        const Image image = read_image(path);
        EXPECT_EQ(image.width, 32);
        EXPECT_EQ(image.height, 32);
    }
    EXPECT_EQ(inputs, std::set<std::string>(presets.begin(), presets.end()));
    // Without a terminal, one line per written file on standard error.
    std::size_t wrote = 0;
    for (std::size_t at = r.err.find("shadelab render: wrote "); at != std::string::npos; at = r.err.find("shadelab render: wrote ", at + 1))
        ++wrote;
    EXPECT_EQ(wrote, presets.size()) << r.err;
}

TEST(RenderBatch, ShardsPartitionTheInputsExactly) {
    TempDir dir;
    std::vector<std::string> args{"render"};
    std::vector<std::string> files;
    for (int i = 0; i < 7; ++i) files.push_back(dir.write(std::string(1, 'p').append(std::to_string(i)).append(".json"), preset_text("P", 10 + i, "[0.5, 0.5, 0.5]", 8, 8)));
    std::multiset<std::string> seen;
    for (int k = 1; k <= 3; ++k) {
        std::vector<std::string> a{"render"};
        a.insert(a.end(), files.begin(), files.end());
        a.insert(a.end(), {"--out-dir", dir.path("out"), "--json", "--shard", std::to_string(k) + "/3"});
        const CommandResult r = run_shadelab(a);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::vector<Json> lines = json_lines(r.out);
        // Contiguous slices of floor((k-1) 7 / 3) .. floor(k 7 / 3): 2, 2, 3 inputs.
        const std::size_t expected[] = {2, 2, 3};
        EXPECT_EQ(lines.size(), expected[k - 1]);
        for (const Json& line : lines) seen.insert(line.at("input").get<std::string>());
    }
    EXPECT_EQ(seen, std::multiset<std::string>(files.begin(), files.end()));  // each exactly once
    EXPECT_EQ(run_shadelab({"render", files[0], "--out-dir", dir.path("o"), "--shard", "4/3"}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"render", files[0], "--out-dir", dir.path("o"), "--shard", "0/3"}).exit_code, 2);
}

TEST(RenderBatch, StandardInputAndOutput) {
    TempDir dir;
    const std::string text = preset_text("Piped", 30, "[0.2, 0.6, 0.3]", 20, 16);
    const std::string file = dir.write("piped.json", text);
    const CommandResult piped = run_shadelab({"render", "-", "-o", "-"}, text);
    ASSERT_EQ(piped.exit_code, 0) << piped.err;
    ASSERT_GT(piped.out.size(), 8u);
    EXPECT_EQ(piped.out.substr(1, 3), "PNG");
    dir.write("from_stdout.png", piped.out);
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("from_file.png")}).exit_code, 0);
    expect_same_pixels(read_image(dir.path("from_stdout.png")), read_image(dir.path("from_file.png")), "stdout vs file");

    const CommandResult exr = run_shadelab({"render", "-", "-o", "-", "--format", "exr"}, text);
    ASSERT_EQ(exr.exit_code, 0) << exr.err;
    EXPECT_EQ(exr.out.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));  // the OpenEXR magic number

    // {name} of standard input is the preset's name.
    ASSERT_EQ(run_shadelab({"render", "-", "--out-dir", dir.path("named")}, text).exit_code, 0);
    EXPECT_TRUE(std::filesystem::exists(dir.path("named/Piped.png")));
    // A bad preset on standard input names <stdin>.
    const CommandResult bad = run_shadelab({"render", "-", "-o", dir.path("bad.png")}, R"({"shadelab": 1, "material": {"ka": 1}})");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(bad.err, "shadelab render: <stdin>: material.ka: expected an array of 3 numbers in [0,1], got 1\n");
}

TEST(RenderBatch, ContactSheetCellsAreTheSingleRenders) {
    TempDir dir;
    const std::vector<std::string> files{dir.write("a.json", preset_text("Alpha", 5, "[0.9, 0.1, 0.1]")),
                                         dir.write("b.json", preset_text("Beta", 50, "[0.1, 0.9, 0.1]")),
                                         dir.write("c.json", preset_text("Gamma", 500, "[0.1, 0.1, 0.9]"))};
    const CommandResult r = run_shadelab({"render", files[0], files[1], files[2], "--contact-sheet", dir.path("sheet.png"),
                                          "--columns", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image sheet = read_image(dir.path("sheet.png"));
    // docs/cli.md: padding P = 8, label band B = 24, cells of 24 x 20.
    const int P = 8, B = 24, W = 24, H = 20;
    EXPECT_EQ(sheet.width, P + 2 * (W + P));
    EXPECT_EQ(sheet.height, P + 2 * (B + H + P));
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(run_shadelab({"render", files[k], "-o", dir.path("single.png")}).exit_code, 0);
        const int x = P + (k % 2) * (W + P), y = P + (k / 2) * (B + H + P) + B;
        expect_same_pixels(crop(sheet, x, y, W, H), read_image(dir.path("single.png")), "cell " + std::to_string(k));
        // Its title is drawn in the band above it.
        const Image band = crop(sheet, x, y - B, W, B);
        EXPECT_TRUE(std::any_of(band.pixels.begin(), band.pixels.end(), [&](const glm::vec3& p) { return p != band.pixels[0]; }))
            << "no label over cell " << k;
    }
    // The empty fourth cell is background only.
    const Image empty = crop(sheet, P + W + P, P + B + H + P, W, B + H);
    EXPECT_TRUE(std::all_of(empty.pixels.begin(), empty.pixels.end(), [&](const glm::vec3& p) { return p == empty.pixels[0]; }));
}

TEST(RenderBatch, CompareCellsAreTheSingleRendersWithTheFieldSet) {
    TempDir dir;
    const std::string file = dir.write("p.json", preset_text("P", 40, "[0.6, 0.5, 0.2]", 30, 24));
    const int P = 8, B = 24, W = 30, H = 24;
    struct Case {
        std::string compare, option;
        std::vector<std::string> values;
    };
    for (const Case& c : {Case{"shading=flat,gouraud,phong", "--shading", {"flat", "gouraud", "phong"}},
                          Case{"specular_model=phong,blinn-phong", "--specular-model", {"phong", "blinn-phong"}},
                          Case{"material.shininess=2,200", "--set", {"material.shininess=2", "material.shininess=200"}}}) {
        const CommandResult r = run_shadelab({"render", file, "-o", dir.path("cmp.png"), "--compare", c.compare});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const Image strip = read_image(dir.path("cmp.png"));
        const int n = static_cast<int>(c.values.size());
        ASSERT_EQ(strip.width, P + n * (W + P)) << c.compare;
        ASSERT_EQ(strip.height, P + B + H + P) << c.compare;
        for (int k = 0; k < n; ++k) {
            ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("single.png"), c.option, c.values[k]}).exit_code, 0);
            expect_same_pixels(crop(strip, P + k * (W + P), P + B, W, H), read_image(dir.path("single.png")),
                               c.compare + " cell " + std::to_string(k));
        }
    }
    const CommandResult bad = run_shadelab({"render", file, "-o", dir.path("x.png"), "--compare", "shading=flat,smooth"});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find(file + R"(: --compare scene.render.shading: expected one of "flat", "gouraud", "phong", got "smooth")"),
              std::string::npos)
        << bad.err;
    EXPECT_EQ(run_shadelab({"render", file, "-o", dir.path("x.png"), "--compare", "shading=flat"}).exit_code, 2);
}

TEST(RenderBatch, TurntableFramesOrbitTheTarget) {
    TempDir dir;
    const std::string file = dir.write("t.json", preset_text("T", 40, "[0.6, 0.5, 0.2]", 20, 20));
    const CommandResult r = run_shadelab({"render", file, "--out-dir", dir.path("spin"), "--turntable", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* f : {"t_000.png", "t_001.png", "t_002.png", "t_003.png"})
        EXPECT_TRUE(std::filesystem::exists(dir.path(std::string("spin/") + f))) << f;
    // Frame 2 of 4 is half a turn about +y: the eye at (0, 0, -4), where the key light is behind the sphere.
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("half.png"), "--set", "scene.camera.eye=[0,0,-4]"}).exit_code, 0);
    const Image half = read_image(dir.path("half.png")), frame2 = read_image(dir.path("spin/t_002.png"));
    ASSERT_EQ(half.pixels.size(), frame2.pixels.size());
    for (std::size_t i = 0; i < half.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(half.pixels[i][c], frame2.pixels[i][c], 1.0 / 255 + 1e-6);
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("plain.png")}).exit_code, 0);
    expect_same_pixels(read_image(dir.path("plain.png")), read_image(dir.path("spin/t_000.png")), "frame 0");
}

TEST(RenderBatch, ExrKeepsRadianceAboveOne) {
    TempDir dir;
    const std::string file = dir.write("hot.json", R"({"shadelab": 1, "material": {"kd": [1, 1, 1], "ks": [1, 1, 1]},
        "scene": {"lights": [{"type": "point", "position": [0, 0, 4], "diffuse": [3, 3, 3], "specular": [3, 3, 3]}],
                  "render": {"width": 32, "height": 32}}})");
    for (const char* ext : {"exr", "hdr"}) {
        ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path(std::string("hot.") + ext)}).exit_code, 0);
        const Image radiance = read_image(dir.path(std::string("hot.") + ext));
        float brightest = 0;
        for (const glm::vec3& p : radiance.pixels) brightest = std::max({brightest, p.r, p.g, p.b});
        // At the centre N = L = V: ambient 0.2 ka + 3 kd + 3 ks = well above 1.
        EXPECT_GT(brightest, 5.0f) << ext;
    }
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("hot.png")}).exit_code, 0);
    const Image clamped = read_image(dir.path("hot.png"));
    for (const glm::vec3& p : clamped.pixels) ASSERT_LE(std::max({p.r, p.g, p.b}), 1.0f);
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("hot16.tif"), "--bits", "16"}).exit_code, 0);
}

TEST(RenderBatch, BadInputsAreReportedAndTheGoodOnesRendered) {
    TempDir dir;
    const std::string good = dir.write("good.json", preset_text("Good", 10, "[0.5, 0.5, 0.5]", 8, 8));
    const std::string bad = dir.write("bad.json", R"({"shadelab": 1, "material": {"kd": [0.5, "x", 0.5]}})");
    const std::string missing = dir.path("missing.json");
    const CommandResult r = run_shadelab({"render", good, bad, missing, "--out-dir", dir.path("out"), "--json"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(std::filesystem::exists(dir.path("out/good.png")));
    EXPECT_FALSE(std::filesystem::exists(dir.path("out/bad.png")));
    EXPECT_NE(r.err.find("shadelab render: " + bad + R"(: material.kd[1]: expected a number in [0,1], got "x")" "\n"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shadelab render: " + missing +
                         ": no such file, and no library preset by that name (shadelab preset list shows the presets)\n"),
              std::string::npos)
        << r.err;
    const std::vector<Json> lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(std::count_if(lines.begin(), lines.end(), [](const Json& j) { return j.at("ok").get<bool>(); }), 1);
}

TEST(RenderBatch, FailedWritesExitOneAndLeaveNoPartialFile) {
    TempDir dir;
    const std::string file = dir.write("p.json", preset_text("P", 10, "[0.5, 0.5, 0.5]", 8, 8));
    std::filesystem::create_directories(dir.path("out/p.png"));  // a folder where the image should go
    const CommandResult r = run_shadelab({"render", file, "--out-dir", dir.path("out")});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path("out")))
        EXPECT_EQ(entry.path().filename(), "p.png") << "left behind: " << entry.path();
    // An existing file is replaced whole.
    const std::string out = dir.path("replace.png");
    dir.write("replace.png", "old contents");
    ASSERT_EQ(run_shadelab({"render", file, "-o", out}).exit_code, 0);
    EXPECT_EQ(read_image(out).width, 8);
}

TEST(RenderBatch, UsageErrorsExitTwoBeforeRendering) {
    TempDir dir;
    const std::string a = dir.write("a.json", preset_text("A", 10, "[0.5, 0.5, 0.5]", 8, 8));
    const std::string b = dir.write("b.json", preset_text("B", 10, "[0.5, 0.5, 0.5]", 8, 8));
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    for (const Case& c : std::vector<Case>{
             {{"render", a, b, "-o", dir.path("same.png")}, "would write this file; put {name} or {index} in the -o template"},
             {{"render", a, b, "-o", "-"}, "-o - writes one image to standard output, but there are 2"},
             {{"render", a, "-o", dir.path("{nmae}.png")}, "unknown placeholder {nmae}"},
             {{"render", a, "-o", dir.path("x.nope")}, "no image format for the extension '.nope'"},
             {{"render", a, "--out-dir", dir.path("o"), "-o", "../{name}.png"}, "lies outside the output folder"},
             {{"render", a, "-o", dir.path("x.png"), "--set", "material.kd=[1,2"}, "--set material.kd=[1,2: the value is not valid JSON"},
             {{"render", a, "-o", dir.path("x.png"), "--set", "nonsense"}, "expected PATH=VALUE"},
             {{"render", a, "-o", "-", "--json"}, "where --json and --stats would write too"},
             {{"render", a}, "nothing to write"},
             {{"render", a, "-o", dir.path("x.png"), "--scene", b}, ""},  // b has a scene: fine
             {{"render", a, "-o", dir.path("x.png"), "--scene", dir.path("nope.json")}, "--scene " + dir.path("nope.json") + ": no such file, and no library preset by that name"},
         }) {
        const CommandResult r = run_shadelab(c.args);
        if (c.message.empty()) {
            EXPECT_EQ(r.exit_code, 0) << r.err;
            continue;
        }
        EXPECT_EQ(r.exit_code, 2) << c.message << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path("same.png")));
}

TEST(RenderBatch, SetComesBeforeOrAfterTheInputs) {
    TempDir dir;
    const std::string a = dir.write("a.json", preset_text("A", 10, "[0.5, 0.5, 0.5]", 8, 8));
    const CommandResult r = run_shadelab({"render", "--set", "scene.render.width=12", a, "-o", dir.path("x.png"),
                                          "--set", "scene.render.height=6"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image image = read_image(dir.path("x.png"));
    EXPECT_EQ(image.width, 12);
    EXPECT_EQ(image.height, 6);
}

TEST(RenderBatch, HostilePresetNamesStayInTheFolder) {
    TempDir dir;
    const std::string a = dir.write("a.json", R"({"shadelab": 1, "name": "../../escape", "scene": {"render": {"width": 4, "height": 4}}})");
    const CommandResult r = run_shadelab({"render", a, "--out-dir", dir.path("out"), "-o", "{preset}.png", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json_lines(r.out).at(0).at("path").get<std::string>(), dir.path("out/.._.._escape.png"));
    EXPECT_TRUE(std::filesystem::exists(dir.path("out/.._.._escape.png")));
}

TEST(RenderBatch, HelpHasExamples) {
    const CommandResult r = run_shadelab({"render", "--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("Examples:"), std::string::npos);
    EXPECT_NE(r.out.find("--contact-sheet"), std::string::npos);
    EXPECT_NE(run_shadelab({"--version"}).out.find("shadelab "), std::string::npos);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(RenderBatch, StatsAloneAndDevNull) {
    TempDir dir;
    const std::string a = dir.write("a.json", R"({"shadelab": 1, "scene": {"render": {"width": 8, "height": 8}}})");
    CommandResult r = run_shadelab({"render", a, "--repeat", "3", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(r.out);
    EXPECT_EQ(stats["input"], a);
    EXPECT_EQ(stats["path"], nullptr);
    EXPECT_EQ(stats["triangles"], 9024);
    EXPECT_EQ(stats["pixels"], 64);
    // /dev/null is written into, never replaced by a rename.
    r = run_shadelab({"render", a, "-o", "/dev/null", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// On a terminal (a pseudo-terminal made by util-linux's script), progress is a
// bar redrawn in place; otherwise (every other test) a line per file.
TEST(RenderBatch, ProgressBarOnATerminal) {
    if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
    TempDir dir;
    for (int i = 0; i < 3; ++i) dir.write(std::string(1, 'p').append(std::to_string(i)).append(".json"), R"({"shadelab": 1, "scene": {"render": {"width": 8, "height": 8}}})");
    const std::string command = std::string("script -qec '") + SHADELAB_EXE + " render " + dir.path("") + " --out-dir " +
                                dir.path("out") + " --jobs 1' /dev/null > " + dir.path("tty.txt") + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const std::string tty = read_file(dir.path("tty.txt"));
    EXPECT_NE(tty.find("\r\033[K[##########....................] 1/3"), std::string::npos) << tty;
    EXPECT_NE(tty.find("] 3/3"), std::string::npos) << tty;
    EXPECT_NE(tty.find("shadelab render: 3 written, 0 bad inputs, 0 failed"), std::string::npos) << tty;
    EXPECT_EQ(tty.find("shadelab render: wrote"), std::string::npos) << tty;
}

}  // namespace
}  // namespace shadelab
