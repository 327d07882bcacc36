// The preset fields, each described once: its path as `--set` spells it, its
// type, the values it accepts, the unit, the seed's symbol and one line of
// help. The loader's checks, `--set`, the editor's widgets and
// docs/preset.schema.json all read (or are tested against) this table.
// Defaults are not repeated here: default_value() reads them from the in-class
// initialisers of core/model/model.h.
#pragma once

#include "core/model/enum_names.h"
#include "core/model/model.h"

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace shadelab {

enum class FieldType {
    number,       // one finite double
    integer,      // a whole number
    rgb,          // three channels, each within [min, max]
    vec3,         // three finite numbers (a point or a direction)
    boolean,
    enumeration,  // one of `choices`
    text,         // a string
    list,         // an array of objects, at most `max` of them
};

// A closed interval of values a widget offers.
struct FieldInterval {
    double min, max;
};

// The fewest subdivisions a tessellated shape needs (scene.mesh.stacks/slices).
struct ShapeMinimum {
    MeshShape shape;
    int min;
};

// A field's default, in the terms of its type.
struct FieldValue {
    std::array<double, 3> numbers{};  // number, integer: [0]; rgb, vec3: all three; boolean: 0 or 1; list: the count
    std::string_view name;            // enumeration: the choice; text: the text
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct Field {
    std::string_view path;  // "material.kd", "scene.lights[].position"; [] stands for any index
    FieldType type;
    double min = -kUnbounded;   // number, integer, each channel of rgb/vec3; list: 0
    double max = kUnbounded;    // list: the most elements
    bool min_exclusive = false;  // (min, max] rather than [min, max]
    bool nonzero = false;        // vec3: [0, 0, 0] is not a direction
    std::optional<double> also{};  // number: one more value accepted outside [min, max] (a spot's 180)
    std::span<const std::string_view> choices{};   // enumeration
    std::span<const ShapeMinimum> shape_minimums{};  // integer: a larger minimum for some shapes
    std::optional<FieldInterval> widget{};  // the editor's widget range, inside [min, max]; none: no widget
    std::string_view unit{};
    std::string_view symbol{};  // the seed's symbol: k_a, k_d, k_s, n, L_a, L_d, L_s, c1..c3
    std::array<std::string_view, 2> aliases{};  // short names `--set` accepts ("shading", "kd")
    std::string_view help{};
    FieldValue (*default_value)() = nullptr;  // none: the field has no default (a light's type is required)
};

// Every field, parents before their members, in the order of the canonical file.
std::span<const Field> preset_fields();

// The field at `path` ("scene.lights[].intensity"; an index such as [2] is
// read as []). Throws std::out_of_range for a path the table does not know.
const Field& preset_field(std::string_view path);
// The same, or nullptr.
const Field* find_preset_field(std::string_view path);

// The range as the loader's messages say it: "in [0,1]", ">= 0",
// "in (0, 1000000]", "in [1, 8192]", "(finite)", "in (0, 90] or 180".
std::string field_range_text(const Field& field);

// True when `x` lies in the field's range (each channel, for rgb and vec3).
bool field_accepts(const Field& field, double x);

// The field a short `--set` name stands for ("shading" -> scene.render.shading), or nullptr.
const Field* find_field_alias(std::string_view alias);

// The least value an integer field takes for `shape` (scene.mesh.stacks and slices).
int field_min_for(const Field& field, MeshShape shape);

// The widget's range for `shape`: the widget's interval with its minimum
// raised to the shape's minimum.
FieldInterval widget_interval(const Field& field, MeshShape shape = MeshShape::sphere);

// The names of an enumeration, in the order of EnumNames<E>::table.
template <class E>
inline constexpr auto enum_choices = [] {
    std::array<std::string_view, EnumNames<E>::table.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = EnumNames<E>::table[i].second;
    return names;
}();

}  // namespace shadelab
