// Every widget of the editor offers a range (core/model/fields.h); each end of
// it, set through `--set` and then saved and loaded again
// (format_preset -> parse_preset), must be a preset the loader accepts, and the
// saved file must hold that value. The saved text is read with nlohmann/json,
// independently of the loader.
#include "core/formats/preset_io.h"
#include "core/formats/preset_overrides.h"
#include "core/model/fields.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace shadelab {
namespace {

using Json = nlohmann::json;

// The shapes whose subdivisions the Render panel shows.
constexpr MeshShape kTessellated[] = {MeshShape::sphere, MeshShape::torus, MeshShape::plane, MeshShape::corrugated};

// The override value text of `x` for `field`: one number, or three.
std::string value_text(const Field& field, double x) {
    const Json one = field.type == FieldType::integer ? Json(static_cast<long long>(x)) : Json(x);
    if (field.type == FieldType::rgb || field.type == FieldType::vec3) return Json::array({one, one, one}).dump();
    return one.dump();
}

// The path of one instance: a light's fields on the fill light (directional,
// which keeps a direction in the saved file) or on the key light (point).
std::string instance_path(std::string_view table_path) {
    std::string path(table_path);
    if (auto at = path.find("[]"); at != std::string::npos)
        path.replace(at, 2, path.ends_with(".direction") ? "[1]" : "[0]");
    return path;
}

// "scene.lights[1].direction" -> "/scene/lights/1/direction".
Json::json_pointer pointer_of(const std::string& path) {
    std::string pointer = "/";
    for (char c : path) {
        if (c == '.' || c == '[') pointer += '/';
        else if (c != ']') pointer += c;
    }
    return Json::json_pointer(pointer);
}

// Sets `path` to `value` (and the shape first), saves, loads the saved text
// again; returns the saved document.
Json round_trip(const std::string& path, const std::string& value, const MeshShape* shape) {
    PresetEdits edits;
    if (shape) edits.overrides.push_back(make_override("scene.mesh.shape", std::string(enum_name(*shape)), "--set"));
    // A spot light's cone is saved only on a spot light.
    if (path.find(".spot_") != std::string::npos)
        edits.overrides.push_back(make_override(path.substr(0, path.find(".spot_")) + ".type", "spot", "--set"));
    edits.overrides.push_back(make_override(path, value, "--set"));
    const Preset edited = parse_preset(R"({"shadelab": 1, "material": {}, "scene": {}})", "widget.json", edits);
    const std::string saved = format_preset(edited);
    const Preset reloaded = parse_preset(saved, "saved.json");
    EXPECT_EQ(format_preset(reloaded), saved);
    return Json::parse(saved);
}

// `shape`, when given, is set first (the subdivisions' minimum depends on it).
void expect_end_round_trips(const Field& field, double end, const MeshShape* shape) {
    const std::string path = instance_path(field.path);
    const std::string value = value_text(field, end);
    SCOPED_TRACE(path + "=" + value + (shape ? " on a " + std::string(enum_name(*shape)) : ""));
    Json saved;
    try {
        saved = round_trip(path, value, shape);
    } catch (const PresetError& e) {
        ADD_FAILURE() << "the loader refuses what the widget can produce: " << e.what();
        return;
    }
    // The OpenGL fields are saved only where they differ from their defaults (docs/presets.md).
    if (!saved.contains(pointer_of(path))) {
        const FieldValue d = field.default_value();
        EXPECT_TRUE(field.type == FieldType::rgb && end == d.numbers[0] && d.numbers[0] == d.numbers[1] &&
                    d.numbers[1] == d.numbers[2])
            << "left out of the saved file, but not its default";
        return;
    }
    EXPECT_EQ(saved.at(pointer_of(path)), Json::parse(value));
}

TEST(WidgetRanges, EveryWidgetEndMakesAPresetTheLoaderAccepts) {
    int ends = 0;
    for (const Field& field : preset_fields()) {
        if (!field.widget) continue;
        const bool per_shape = !field.shape_minimums.empty();
        for (MeshShape shape : kTessellated) {
            const FieldInterval range = widget_interval(field, shape);
            const MeshShape* set_shape = per_shape ? &shape : nullptr;
            expect_end_round_trips(field, range.min, set_shape);
            expect_end_round_trips(field, range.max, set_shape);
            ends += 2;
            if (!per_shape) break;
        }
    }
    // ka, kd, ks, n, ke, La, and per light position, direction, La,i, Ld, Ls, c1..c3,
    // spot direction, cutoff and exponent, intensity, eye, target, fov, width, height,
    // background: 24 widgets; stacks, slices on 4 shapes.
    EXPECT_EQ(ends, 2 * 24 + 2 * 2 * 4);
}

// The values the issue named: the loader and the schema need 3 torus segments
// each way, so the Render panel's fields start at 3 for a torus.
TEST(WidgetRanges, TorusSegmentsStartAtThree) {
    EXPECT_EQ(widget_interval(preset_field("scene.mesh.stacks"), MeshShape::torus).min, 3);
    EXPECT_EQ(widget_interval(preset_field("scene.mesh.slices"), MeshShape::torus).min, 3);
    EXPECT_EQ(widget_interval(preset_field("scene.mesh.stacks"), MeshShape::sphere).min, 2);
    EXPECT_EQ(widget_interval(preset_field("scene.mesh.slices"), MeshShape::sphere).min, 3);
    EXPECT_EQ(widget_interval(preset_field("scene.mesh.stacks"), MeshShape::plane).min, 1);
    // One below the widget's end is refused: the widget's end is the loader's.
    PresetEdits edits;
    edits.overrides.push_back(make_override("scene.mesh.shape", "torus", "--set"));
    edits.overrides.push_back(make_override("scene.mesh.stacks", "2", "--set"));
    EXPECT_THROW(parse_preset(R"({"shadelab": 1})", "torus.json", edits), PresetError);
}

// Every widget range lies inside the range the loader accepts.
TEST(WidgetRanges, InsideTheFieldsRange) {
    for (const Field& field : preset_fields()) {
        if (!field.widget) continue;
        SCOPED_TRACE(std::string(field.path));
        EXPECT_LE(field.widget->min, field.widget->max);
        EXPECT_TRUE(field_accepts(field, field.widget->min));
        EXPECT_TRUE(field_accepts(field, field.widget->max));
    }
}

// Every alias of `--set` names a field of the table.
TEST(WidgetRanges, EveryAliasNamesATableField) {
    for (const char* alias : {"shading", "specular_model", "viewer", "overflow", "perspective_correct", "width", "height",
                              "background", "mesh", "shape", "ambient", "fov_y", "ka", "kd", "ks", "shininess"}) {
        const std::string full = expand_field_alias(alias);
        EXPECT_NE(full, alias);
        EXPECT_NE(find_preset_field(full), nullptr) << alias << " -> " << full;
    }
}

// The two states no range can exclude, which the widgets therefore refuse
// themselves (ui/widgets.cpp, ui/render_panel.cpp; tests/ui/widget_ranges_test.cpp):
// the loader refuses a zero direction and an eye on its target.
TEST(WidgetStates, TheLoaderRefusesAZeroDirectionAndAnEyeOnItsTarget) {
    const auto refused = [](const std::string& scene) {
        try {
            parse_preset(R"({"shadelab": 1, "scene": )" + scene + "}", "w.json");
            return std::string("(accepted)");
        } catch (const PresetError& e) {
            return std::string(e.what());
        }
    };
    EXPECT_EQ(refused(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
              "w.json: scene.lights[0].direction: must not be [0, 0, 0]");
    EXPECT_EQ(refused(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})"),
              "w.json: scene.camera.target: must differ from scene.camera.eye");
    EXPECT_TRUE(preset_field("scene.lights[].direction").nonzero);  // what the widget reads
}

}  // namespace
}  // namespace shadelab
