// docs/preset.schema.json, checked by an independent validator (Ajv under Node),
// against the shipped presets and against Shadelab's own loader.
#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SHADELAB_SOURCE_DIR;
const fs::path kCases = kSource / "tests" / "schema" / "cases";

// Ajv's verdict on every .json file under `folder`: path -> "" if valid, else its first problem.
std::map<std::string, std::string> ajv_verdicts(const fs::path& folder) {
    const std::string node = SHADELAB_NODE;
    if (node.empty()) ADD_FAILURE() << "node was not found when CMake configured; make test installs it";
    if (!fs::exists(kSource / "tests" / "schema" / "node_modules" / "ajv"))
        ADD_FAILURE() << "Ajv is not installed: run make test, or npm ci in tests/schema";
    const std::string command = "'" + node + "' '" + (kSource / "tests" / "schema" / "validate.mjs").string() + "' '" +
                                (kSource / "docs" / "preset.schema.json").string() + "' '" + folder.string() + "'";
    std::map<std::string, std::string> verdicts;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return verdicts;
    std::string output;
    char buffer[4096];
    while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    pclose(pipe);
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream cells(line);
        std::string verdict, file, reason;
        std::getline(cells, verdict, '\t');
        std::getline(cells, file, '\t');
        std::getline(cells, reason);
        verdicts[file] = verdict == "valid" ? "" : (reason.empty() ? "invalid" : reason);
    }
    return verdicts;
}

// The loader's verdict: "" if it loads, else its message.
std::string loader_verdict(const fs::path& file) {
    try {
        load_preset(file);
        return "";
    } catch (const PresetError& e) {
        return e.what();
    }
}

TEST(Schema, EveryShippedPresetIsValid) {
    const auto verdicts = ajv_verdicts(kSource / "presets");
    EXPECT_GE(verdicts.size(), 24u + 4u + 6u);
    for (const auto& [file, problem] : verdicts) EXPECT_EQ(problem, "") << file;
}

TEST(Schema, LoaderAcceptsExactlyWhatTheSchemaAccepts) {
    const auto verdicts = ajv_verdicts(kCases);
    int good = 0, bad = 0;
    for (const auto& [file, schema_problem] : verdicts) {
        const std::string category = fs::path(file).parent_path().filename().string();
        const std::string loader_problem = loader_verdict(file);
        SCOPED_TRACE(file + "\n  schema: " + (schema_problem.empty() ? "valid" : schema_problem) +
                     "\n  loader: " + (loader_problem.empty() ? "valid" : loader_problem));
        if (category == "good") {
            EXPECT_EQ(schema_problem, "");
            EXPECT_EQ(loader_problem, "");
            ++good;
        } else if (category == "bad") {
            EXPECT_NE(schema_problem, "");
            EXPECT_NE(loader_problem, "");
            ++bad;
        } else {  // loader-only: the one rule JSON Schema cannot state (eye != target)
            ASSERT_EQ(category, "loader-only");
            EXPECT_EQ(schema_problem, "");
            EXPECT_NE(loader_problem, "");
        }
    }
    EXPECT_GE(good, 20);
    EXPECT_GE(bad, 50);
}

// The schema's defaults are the loader's: a preset that spells out every
// default reads back the same as one that leaves everything out.
TEST(Schema, DefaultsAreTheLoadersDefaults) {
    const Preset empty = parse_preset(R"({"shadelab": 1, "material": {}, "scene": {}})", "empty.json");
    const std::string written = format_preset(empty);
    const Preset spelled = parse_preset(written, "spelled.json");
    EXPECT_EQ(format_preset(spelled), written);
    // The documented example's numbers (docs/preset.schema.json "default"s).
    EXPECT_EQ(empty.material->shininess, 51.2);
    EXPECT_EQ(empty.material->kd, glm::dvec3(0.75164, 0.60648, 0.22648));
    EXPECT_EQ(empty.scene->ambient, glm::dvec3(0.2));
    EXPECT_EQ(empty.scene->camera.fov_y, 35);
    EXPECT_EQ(empty.scene->mesh.stacks, 48);
    EXPECT_EQ(empty.scene->render.width, 512);
}

}  // namespace
}  // namespace shadelab
