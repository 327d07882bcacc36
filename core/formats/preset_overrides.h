// Changes to a preset given on the command line (`--set PATH=VALUE`,
// `--scene RIG.json`, `--compare PATH=A,B`), applied to the preset's JSON
// document before it is read, so that an override is typed, validated and
// reported exactly like the same field written in the file.
#pragma once

#include "core/formats/preset_io.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// One step of a field path: an object key, or an array index.
struct FieldStep {
    std::string key;                   // empty for an index step
    std::optional<std::size_t> index;  // set for an index step
};

// A parsed override. `origin` names where it came from in messages
// ("--set", "--compare", "--shading", ...).
struct PresetOverride {
    std::string origin;
    std::string path;       // canonical dotted path, aliases expanded: "scene.lights[0].position"
    std::vector<FieldStep> steps;
    std::string value;      // JSON text (a bare word has been quoted as a JSON string)
};

// Everything the command line changes, in the order it is applied.
struct PresetEdits {
    std::optional<Scene> scene;               // replaces the preset's scene first (--scene)
    std::vector<PresetOverride> overrides;    // then these, in order; a later one wins
};

// The full path for a short alias (`shading` -> `scene.render.shading`,
// `shininess` -> `material.shininess`, `shape` -> `scene.mesh.shape`, ...);
// any other path is returned unchanged.
std::string expand_field_alias(std::string_view path);

// Parses a dotted field path such as `scene.lights[0].position`. Throws
// PresetError(source = origin + " " + path) for a malformed path.
std::vector<FieldStep> parse_field_path(std::string_view path, const std::string& origin);

// The canonical dotted text of a path.
std::string field_path_text(const std::vector<FieldStep>& steps);

// Parses "PATH=VALUE". VALUE is JSON (`100`, `[1,2,3]`, `true`, `"x"`); a word
// that is not JSON (`flat`, `blinn-phong`) is taken as a string. Throws
// PresetError naming the override for a malformed path or value.
PresetOverride parse_override(std::string_view text, const std::string& origin = "--set");

// An override from a path and a value given separately (for --shading etc.).
PresetOverride make_override(std::string_view path, std::string_view value, const std::string& origin);

// Splits "a,b,[1,2,3]" at the commas that are not inside brackets, braces or
// quotes: {"a", "b", "[1,2,3]"}.
std::vector<std::string> split_top_level(std::string_view text, char separator = ',');

// parse_preset / load_preset with `edits` applied to the document before it is
// read. An error in an overridden field names the override:
// `gold.json: --set scene.lights[5].position: no light 5 (the preset has 2)`.
// An override of a field the format does not know is an error, not a warning.
Preset parse_preset(std::string_view text, const std::string& source, const PresetEdits& edits,
                    std::vector<std::string>* warnings = nullptr);
Preset load_preset(const std::filesystem::path& path, const PresetEdits& edits,
                   std::vector<std::string>* warnings = nullptr);

}  // namespace shadelab
