// Attribute access to a preset's fields (p.material.kd, p.scene.lights[0]) and
// the field table itself. Every write goes through the loader as a `--set`
// override would (core/formats/preset_overrides.h), so a setter accepts exactly
// the values of the field table (core/model/fields.h) and words its refusals as
// the CLI does; no range is repeated here.
#include "python/src/bindings.h"

#include "core/formats/preset_overrides.h"
#include "core/model/fields.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

namespace shadelab::python {

namespace {

py::object json_module() { return py::module_::import("json"); }

// The table's path of a concrete path: "scene.lights[2].position" -> "scene.lights[].position".
std::string table_path(std::string_view path) {
    std::string out;
    for (std::size_t i = 0; i < path.size(); ++i) {
        out += path[i];
        if (path[i] == '[')
            while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
    return out;
}

// True when some field of the table lies below `path` (an object such as "scene.camera").
bool is_group(std::string_view path) {
    const std::string prefix = table_path(path) + ".";
    return std::any_of(preset_fields().begin(), preset_fields().end(),
                       [&](const Field& f) { return f.path.substr(0, prefix.size()) == prefix; });
}

// The names directly below a group, in the table's order.
std::vector<std::string> members(std::string_view path) {
    const std::string prefix = path.empty() ? "" : table_path(path) + ".";
    std::vector<std::string> names;
    for (const Field& f : preset_fields()) {
        if (f.path.substr(0, prefix.size()) != prefix) continue;
        std::string rest(f.path.substr(prefix.size()));
        rest = rest.substr(0, rest.find_first_of(".["));
        if (std::find(names.begin(), names.end(), rest) == names.end()) names.push_back(rest);
    }
    return names;
}

py::object field_default(const Field& field) {
    if (!field.default_value) return py::none();
    const FieldValue v = field.default_value();
    switch (field.type) {
        case FieldType::number: return py::float_(v.numbers[0]);
        case FieldType::integer: return py::int_(static_cast<long long>(v.numbers[0]));
        case FieldType::rgb:
        case FieldType::vec3: return py::make_tuple(v.numbers[0], v.numbers[1], v.numbers[2]);
        case FieldType::boolean: return py::bool_(v.numbers[0] != 0);
        case FieldType::enumeration:
        case FieldType::text: return py::str(std::string(v.name));
        case FieldType::list: return py::int_(static_cast<long long>(v.numbers[0]));
    }
    return py::none();
}

// Lists of numbers read as tuples, so that p.material.kd == (r, g, b).
py::object as_value(const py::object& data, const Field* field) {
    if (field && (field->type == FieldType::rgb || field->type == FieldType::vec3) && py::isinstance<py::list>(data))
        return py::tuple(data);
    if (field && field->type == FieldType::number && py::isinstance<py::int_>(data)) return py::float_(data);
    return data;
}

class LightList;

// One object of a preset (the material, the scene, the camera, one light): its
// fields as attributes.
class FieldGroup {
public:
    FieldGroup(PresetPtr handle, std::string path) : handle_(std::move(handle)), path_(std::move(path)) {}

    py::object get(const std::string& name) const;
    void set(const std::string& name, const py::object& value) {
        const std::string path = path_ + "." + name;
        if (!find_preset_field(path) || is_group(path))
            throw py::attribute_error(path_ + " has no field " + py::repr(py::str(name)).cast<std::string>() +
                                      "; it has " + joined(members(path_)));
        set_field(*handle_, path, value);
    }
    std::vector<std::string> dir() const { return members(path_); }
    py::object data() const { return get_field(*handle_, path_); }
    std::string repr() const { return "<" + path_ + " " + py::repr(data()).cast<std::string>() + ">"; }
    const std::string& path() const { return path_; }

private:
    static std::string joined(const std::vector<std::string>& names) {
        std::string text;
        for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
        return text;
    }
    PresetPtr handle_;
    std::string path_;
};

// scene.lights: a list of light groups you can append to and delete from.
class LightList {
public:
    explicit LightList(PresetPtr handle) : handle_(std::move(handle)) {}

    std::size_t size() const { return py::len(get_field(*handle_, "scene.lights")); }
    std::size_t index(long long i) const {
        const long long n = static_cast<long long>(size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("scene.lights: no light " + std::to_string(i) + " (the preset has " +
                                                   std::to_string(n) + ")");
        return static_cast<std::size_t>(i);
    }
    FieldGroup at(long long i) const { return FieldGroup(handle_, "scene.lights[" + std::to_string(index(i)) + "]"); }
    // A new light: the keys given, the rest the table's defaults ("type" defaults to point).
    void append(const py::object& light, const py::kwargs& fields) {
        py::dict object;
        object["type"] = "point";
        if (!light.is_none()) object.attr("update")(light_data(light));
        object.attr("update")(fields);
        set_field(*handle_, "scene.lights[" + std::to_string(size()) + "]", object);
    }
    void assign(long long i, const py::object& light) {
        set_field(*handle_, "scene.lights[" + std::to_string(index(i)) + "]", light_data(light));
    }
    void remove(long long i) {
        py::list lights = get_field(*handle_, "scene.lights");
        lights.attr("pop")(index(i));
        set_field(*handle_, "scene.lights", lights);
    }
    void clear() { set_field(*handle_, "scene.lights", py::list()); }
    py::object data() const { return get_field(*handle_, "scene.lights"); }

private:
    static py::object light_data(const py::object& light) {
        if (py::isinstance<FieldGroup>(light)) return light.cast<const FieldGroup&>().data();
        return light;
    }
    PresetPtr handle_;
};

py::object FieldGroup::get(const std::string& name) const {
    const std::string path = path_ + "." + name;
    const Field* field = find_preset_field(path);
    if (field && field->type == FieldType::list) return py::cast(LightList(handle_));
    if (field && !is_group(path)) return get_field(*handle_, path);
    if (is_group(path)) return py::cast(FieldGroup(handle_, path));
    throw py::attribute_error(path_ + " has no field " + py::repr(py::str(name)).cast<std::string>() + "; it has " +
                              joined(members(path_)));
}

std::vector<std::string> choices_of(const Field& f) { return {f.choices.begin(), f.choices.end()}; }
std::string type_name(FieldType t) {
    switch (t) {
        case FieldType::number: return "number";
        case FieldType::integer: return "integer";
        case FieldType::rgb: return "rgb";
        case FieldType::vec3: return "vec3";
        case FieldType::boolean: return "boolean";
        case FieldType::enumeration: return "enumeration";
        case FieldType::text: return "text";
        case FieldType::list: return "list";
    }
    return "?";
}
py::object bound(double x) {
    if (std::isinf(x)) return py::none();
    return py::float_(x);
}

}  // namespace

std::string to_json(const py::handle& value) {
    py::object v = py::reinterpret_borrow<py::object>(value);
    if (py::hasattr(v, "tolist") && !py::isinstance<py::str>(v)) v = v.attr("tolist")();  // numpy arrays and scalars
    try {
        return json_module().attr("dumps")(v, py::arg("allow_nan") = false).cast<std::string>();
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_ValueError)) throw;
        throw py::value_error("cannot be written as a preset value: " + py::repr(v).cast<std::string>() + " (" +
                              e.what() + ")");
    }
}

void raise_value_error(const PresetError& e) {
    // An override's field is "set PATH"; in Python the path alone says it.
    std::string field = e.field();
    if (field.rfind("set ", 0) == 0) field.erase(0, 4);
    throw py::value_error(e.source() + ": " + (field.empty() ? "" : field + ": ") + e.reason());
}

void set_field(PresetHandle& handle, std::string_view path, const py::handle& value) {
    const std::string json = to_json(value);
    PresetEdits edits;
    try {
        edits.overrides.push_back(make_override(path, json, "set"));
        handle.preset = parse_preset(format_preset(handle.preset), handle.source, edits);
    } catch (const PresetError& e) {
        raise_value_error(e);
    }
}

py::object preset_data(const PresetHandle& handle) {
    return json_module().attr("loads")(format_preset(handle.preset));
}

py::object get_field(const PresetHandle& handle, std::string_view path) {
    std::vector<FieldStep> steps;
    try {
        steps = parse_field_path(path, "get");
    } catch (const PresetError& e) {
        raise_value_error(e);
    }
    // What the preset leaves out reads as what it renders with: the defaults
    // of core/model/model.h (a material-only preset has the default lights).
    Preset filled = handle.preset;
    if (!filled.material) filled.material.emplace();
    if (!filled.scene) filled.scene.emplace();
    py::object node = json_module().attr("loads")(format_preset(filled));
    const Field* field = find_preset_field(path);
    for (const FieldStep& step : steps) {
        const bool present = step.index ? py::isinstance<py::list>(node) && *step.index < py::len(node)
                                        : py::isinstance<py::dict>(node) && node.contains(py::str(step.key));
        if (!present) {
            if (field && field->type == FieldType::list) return py::list();
            if (field) return field_default(*field);
            if (is_group(path)) return py::dict();
            throw py::attribute_error(std::string(path) + ": no such field");
        }
        node = step.index ? py::object(node[py::int_(*step.index)]) : py::object(node[py::str(step.key)]);
    }
    return as_value(node, field);
}

void bind_fields(py::module_& m) {
    py::class_<FieldGroup>(m, "FieldGroup", R"doc(
One object of a preset: the material, the scene, its camera, mesh or render
settings, or one light. Its fields are attributes; assigning one is checked
against the field table (ValueError names the field and leaves the preset as it was).)doc")
        .def("__getattr__", &FieldGroup::get)
        .def("__setattr__", &FieldGroup::set)
        .def("__dir__", &FieldGroup::dir)
        .def("__repr__", &FieldGroup::repr)
        .def("to_dict", &FieldGroup::data, "The object as plain Python data.")
        .def_property_readonly("path", &FieldGroup::path, "Its `--set` path, e.g. \"scene.lights[0]\".");

    py::class_<LightList>(m, "LightList", R"doc(
scene.lights: the preset's light sources, a list of FieldGroup.

    p.scene.lights.append(type="directional", direction=[0, -1, 0])
    del p.scene.lights[0])doc")
        .def("__len__", &LightList::size)
        .def("__getitem__", &LightList::at)
        .def("__setitem__", &LightList::assign)
        .def("__delitem__", &LightList::remove)
        .def("__iter__", [](const LightList& l) {
            py::list items;
            for (std::size_t i = 0; i < l.size(); ++i) items.append(l.at(static_cast<long long>(i)));
            return py::iter(items);
        })
        .def("append", &LightList::append, py::arg("light") = py::none(),
             "Adds a light: a dict or a FieldGroup of another light, and/or its fields as keywords;\n"
             "what is not given takes the field table's defaults (a point light).")
        .def("clear", &LightList::clear, "Removes every light.")
        .def("to_list", &LightList::data, "The lights as plain Python data.")
        .def("__repr__", [](const LightList& l) { return "<scene.lights " + py::repr(l.data()).cast<std::string>() + ">"; });

    py::reinterpret_borrow<py::class_<PresetHandle, PresetPtr>>(m.attr("Preset"))
        .def_property(
            "material", [](const PresetPtr& h) { return FieldGroup(h, "material"); },
            [](PresetHandle& h, const py::object& v) { set_field(h, "material", v); },
            "The material (ka, kd, ks, shininess); a preset without one reads the defaults.")
        .def_property(
            "scene", [](const PresetPtr& h) { return FieldGroup(h, "scene"); },
            [](PresetHandle& h, const py::object& v) { set_field(h, "scene", v); },
            "The scene: ambient, lights, camera, mesh and render settings.");

    py::class_<Field>(m, "Field", "One row of the field table: a field's path, type, range, default, unit and help.")
        .def_property_readonly("path", [](const Field& f) { return std::string(f.path); })
        .def_property_readonly("type", [](const Field& f) { return type_name(f.type); })
        .def_property_readonly("min", [](const Field& f) { return bound(f.min); }, "None: unbounded")
        .def_property_readonly("max", [](const Field& f) { return bound(f.max); }, "None: unbounded")
        .def_property_readonly("min_exclusive", [](const Field& f) { return f.min_exclusive; })
        .def_property_readonly("nonzero", [](const Field& f) { return f.nonzero; })
        .def_property_readonly("choices", &choices_of)
        .def_property_readonly("widget", [](const Field& f) -> py::object {
            if (!f.widget) return py::none();
            return py::make_tuple(f.widget->min, f.widget->max);
        })
        .def_property_readonly("unit", [](const Field& f) { return std::string(f.unit); })
        .def_property_readonly("symbol", [](const Field& f) { return std::string(f.symbol); })
        .def_property_readonly("aliases", [](const Field& f) {
            std::vector<std::string> names;
            for (std::string_view a : f.aliases)
                if (!a.empty()) names.emplace_back(a);
            return names;
        })
        .def_property_readonly("help", [](const Field& f) { return std::string(f.help); })
        .def_property_readonly("default", [](const Field& f) { return field_default(f); })
        .def_property_readonly("range_text", [](const Field& f) { return field_range_text(f); },
                               "The range as the loader's messages say it, e.g. \"in [0,1]\".")
        .def("accepts", [](const Field& f, double x) { return field_accepts(f, x); }, py::arg("x"),
             "True when x lies in the range (each channel, for rgb and vec3).")
        .def("__repr__", [](const Field& f) {
            return "<shadelab.Field " + std::string(f.path) + " " + type_name(f.type) + " " + field_range_text(f) + ">";
        });

    m.def("fields", [] {
        py::list rows;
        for (const Field& f : preset_fields()) rows.append(py::cast(&f, py::return_value_policy::reference));
        return rows;
    }, "The field table (core/model/fields.h): every preset field, parents before their members.");
    m.def("field", [](const std::string& path) -> const Field& {
        const Field* f = find_preset_field(expand_field_alias(path));
        if (!f) throw py::key_error("no field " + path);
        return *f;
    }, py::arg("path"), py::return_value_policy::reference,
          "The row of one field, by its path (\"scene.lights[0].position\") or alias (\"kd\").");
}

}  // namespace shadelab::python
