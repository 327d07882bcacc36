// Preset files: parsing, problems and the canonical text of format version 1
// (docs/presets.md).
#pragma once

#include "core/model/preset.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadelab {

// A preset that cannot be read. what() is "<source>: <field path>: <reason>",
// for example `gold.json: material.kd[1]: expected a number in [0,1], got "x"`.
class PresetError : public std::runtime_error {
public:
    PresetError(std::string source, std::string field, std::string reason);
    const std::string& source() const { return source_; }
    const std::string& field() const { return field_; }
    const std::string& reason() const { return reason_; }

private:
    std::string source_, field_, reason_;
};

// Parses preset text. `source` names the file in messages. Problems that do
// not stop the load (unknown fields) are appended to `warnings`.
Preset parse_preset(std::string_view text, const std::string& source,
                    std::vector<std::string>* warnings = nullptr);

// Every problem of preset text, each naming its field, in the order of the
// file (empty: parse_preset accepts it). A field that cannot be read does not
// hide the fields after it; text that is no JSON, or has no valid "shadelab"
// version, gives that one problem.
std::vector<PresetError> preset_problems(std::string_view text, const std::string& source,
                                         std::vector<std::string>* warnings = nullptr);

// The text of a preset file; a missing or unreadable file is a PresetError.
std::string read_preset_text(const std::filesystem::path& path);

// Reads and parses a file; a missing or unreadable file is a PresetError too.
Preset load_preset(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

// The canonical text of a preset: 2-space indent, fixed key order, arrays of
// numbers on one line, numbers in the shortest form that reads back
// bit-identical (integral values without ".0"), a final newline. So
// save -> load -> save gives the same bytes.
std::string format_preset(const Preset& preset);

}  // namespace shadelab
