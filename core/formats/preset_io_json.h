// Private to the preset format's files (preset_io*.cpp, preset_overrides.cpp) and the
// CLI's JSON lines (json_text.cpp):
// the one header that includes nlohmann/json, and what those files share.
// No public header includes it; they speak Preset and PresetError.
#pragma once

#include "core/formats/preset_io.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace shadelab::preset_json {

using Json = nlohmann::ordered_json;

// A short rendering of an offending value for error messages.
std::string shown(const Json& value);

// A key as a JSON pointer reference token (RFC 6901): ~ is ~0 and / is ~1.
std::string pointer_token(const std::string& key);

// The document of a preset's text; a syntax error is a PresetError naming the place.
Json parse_document(std::string_view text, const std::string& source);

// Reads a preset from its document; every problem names its field. With
// `problems`, a field that cannot be read is noted there and reading goes on.
Preset read_document(const Json& root, const std::string& source, std::vector<std::string>* warnings,
                     std::vector<PresetError>* problems = nullptr);

// The document format_preset writes, before its canonical layout.
Json preset_document(const Preset& preset);

}  // namespace shadelab::preset_json
