// docs/preset.schema.json, checked by an independent validator (Ajv under Node),
// against the shipped presets and against Shadelab's own loader.
#include "core/formats/preset_io.h"
#include "core/model/fields.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <sstream>
#include <set>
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
    EXPECT_GE(verdicts.size(), 24u + 7u + 6u);  // materials, rigs (3 OpenGL examples among them), artifacts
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


// The field table (core/model/fields.h) and the schema say the same of every
// field: its type, range, choices and default, and the schema has no field the
// table lacks. The schema is read with nlohmann/json, not with the loader.
using Json = nlohmann::json;

Json read_schema() {
    std::ifstream in(kSource / "docs" / "preset.schema.json");
    return Json::parse(in);
}

// `node` with its "$ref" chain followed: the first of them that has `key`.
const Json* member(const Json& schema, const Json& node, const std::string& key) {
    if (node.contains(key)) return &node[key];
    if (!node.contains("$ref")) return nullptr;
    const std::string ref = node["$ref"].get<std::string>();  // "#/$defs/NAME"
    return member(schema, schema.at(Json::json_pointer(ref.substr(1))), key);
}

// The schema node of a table path such as "scene.lights[].attenuation.c1".
const Json& schema_node(const Json& schema, std::string_view path) {
    const Json* node = &schema;
    std::size_t start = 0;
    while (start <= path.size()) {
        std::size_t dot = path.find('.', start);
        if (dot == std::string_view::npos) dot = path.size();
        std::string key(path.substr(start, dot - start));
        const bool each = key.size() > 2 && key.ends_with("[]");
        if (each) key.resize(key.size() - 2);
        const Json* properties = member(schema, *node, "properties");
        if (!properties || !properties->contains(key)) throw std::out_of_range("the schema has no " + std::string(path));
        node = &(*properties)[key];
        if (each) node = member(schema, *node, "items");
        start = dot + 1;
    }
    return *node;
}

void expect_bound(const Json* bound, double table, const std::string& what) {
    if (std::isinf(table)) {
        EXPECT_EQ(bound, nullptr) << what << ": the table has no bound";
    } else {
        ASSERT_NE(bound, nullptr) << what << ": the table says " << table;
        EXPECT_EQ(bound->get<double>(), table) << what;
    }
}

// Checks the schema's minimum and maximum of one number against the table.
void expect_range(const Json& schema, const Json& node, const Field& f, const std::string& what) {
    const Json* minimum = member(schema, node, f.min_exclusive ? "exclusiveMinimum" : "minimum");
    expect_bound(minimum, f.min, what + (f.min_exclusive ? " exclusiveMinimum" : " minimum"));
    expect_bound(member(schema, node, "maximum"), f.max, what + " maximum");
    if (f.min_exclusive) {
        EXPECT_EQ(member(schema, node, "minimum"), nullptr) << what;
    }
}

TEST(Schema, EveryTableFieldAgreesWithTheSchema) {
    const Json schema = read_schema();
    for (const Field& f : preset_fields()) {
        SCOPED_TRACE(std::string(f.path));
        const Json& node = schema_node(schema, f.path);
        const Json* type = member(schema, node, "type");
        const std::string path(f.path);
        switch (f.type) {
            case FieldType::number:
                ASSERT_NE(type, nullptr);
                EXPECT_EQ(*type, "number");
                if (f.also) {
                    // A range and one more value: "anyOf": [range, {"const": also}].
                    const Json* any = member(schema, node, "anyOf");
                    ASSERT_NE(any, nullptr);
                    ASSERT_EQ(any->size(), 2u);
                    expect_range(schema, (*any)[0], f, path);
                    EXPECT_EQ((*any)[1]["const"].get<double>(), *f.also);
                } else {
                    expect_range(schema, node, f, path);
                }
                break;
            case FieldType::integer:
                ASSERT_NE(type, nullptr);
                EXPECT_EQ(*type, "integer");
                expect_range(schema, node, f, path);
                break;
            case FieldType::rgb:
            case FieldType::vec3: {
                const Json* channels = member(schema, node, "prefixItems");
                ASSERT_NE(channels, nullptr);
                ASSERT_EQ(channels->size(), 3u);
                EXPECT_EQ(*member(schema, node, "minItems"), 3);
                for (const Json& channel : *channels) {
                    EXPECT_EQ(channel["type"], "number");
                    expect_range(schema, channel, f, path + " channel");
                }
                EXPECT_EQ(member(schema, node, "not") != nullptr, f.nonzero) << "a zero vector refused";
                break;
            }
            case FieldType::boolean:
                ASSERT_NE(type, nullptr);
                EXPECT_EQ(*type, "boolean");
                break;
            case FieldType::enumeration: {
                const Json* names = member(schema, node, "enum");
                ASSERT_NE(names, nullptr);
                EXPECT_EQ(*names, Json(std::vector<std::string>(f.choices.begin(), f.choices.end())));
                break;
            }
            case FieldType::text:
                ASSERT_NE(type, nullptr);
                EXPECT_EQ(*type, "string");
                break;
            case FieldType::list:
                ASSERT_NE(type, nullptr);
                EXPECT_EQ(*type, "array");
                expect_bound(member(schema, node, "maxItems"), f.max, path + " maxItems");
                break;
        }

        // The default, where the schema states one (a list's is the default rig, not a number).
        const Json* stated = member(schema, node, "default");
        if (f.type == FieldType::list) continue;
        if (!f.default_value) {
            EXPECT_EQ(stated, nullptr) << "the table has no default";
            continue;
        }
        ASSERT_NE(stated, nullptr) << "the schema has no default";
        const FieldValue d = f.default_value();
        switch (f.type) {
            case FieldType::number:
            case FieldType::integer: EXPECT_EQ(stated->get<double>(), d.numbers[0]); break;
            case FieldType::rgb:
            case FieldType::vec3: EXPECT_EQ(*stated, Json(std::vector<double>(d.numbers.begin(), d.numbers.end()))); break;
            case FieldType::boolean: EXPECT_EQ(*stated, d.numbers[0] != 0); break;
            case FieldType::enumeration:
            case FieldType::text: EXPECT_EQ(*stated, std::string(d.name)); break;
            case FieldType::list: break;
        }
    }
}

// The mesh's per-shape minimums ("if shape is torus then stacks >= 3") are the table's.
TEST(Schema, ShapeMinimumsAreTheTables) {
    const Json schema = read_schema();
    const Json& mesh = schema["$defs"]["mesh"];
    std::set<std::string> seen;
    for (const Json& rule : mesh["allOf"]) {
        const std::string shape = rule["if"]["properties"]["shape"]["const"].get<std::string>();
        for (const auto& [key, limits] : rule["then"]["properties"].items()) {
            if (!limits.contains("minimum")) continue;
            const Field& f = preset_field("scene.mesh." + key);
            const auto parsed = parse_enum<MeshShape>(shape);
            ASSERT_TRUE(parsed) << shape;
            EXPECT_EQ(limits["minimum"].get<int>(), field_min_for(f, *parsed)) << shape << " " << key;
            seen.insert(shape + " " + key);
        }
    }
    for (const std::string_view key : {"stacks", "slices"}) {
        for (const ShapeMinimum& m : preset_field("scene.mesh." + std::string(key)).shape_minimums) {
            EXPECT_TRUE(seen.count(std::string(enum_name(m.shape)) + " " + std::string(key)))
                << "the schema does not state " << enum_name(m.shape) << " " << key << " >= " << m.min;
        }
    }
}

// Every leaf of the schema (a member that is not an object of members) is a table field.
void expect_leaves_in_table(const Json& schema, const Json& node, const std::string& path) {
    const Json* properties = member(schema, node, "properties");
    if (!properties) {
        if (const Json* items = member(schema, node, "items"); items && items->is_object() && member(schema, *items, "properties"))
            return expect_leaves_in_table(schema, *items, path + "[]");
        EXPECT_NE(find_preset_field(path), nullptr) << "the table has no field " << path;
        return;
    }
    for (const auto& [key, child] : properties->items())
        if (!(path.empty() && key == "shadelab"))  // the version is the format's, not a field
            expect_leaves_in_table(schema, child, path.empty() ? key : path + "." + key);
}

TEST(Schema, EverySchemaFieldIsInTheTable) {
    const Json schema = read_schema();
    expect_leaves_in_table(schema, schema, "");
    EXPECT_NE(find_preset_field("scene.lights"), nullptr);
}

}  // namespace
}  // namespace shadelab
