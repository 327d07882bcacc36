// Writing JSON output lines (--json, --stats) without a JSON library in the
// command code: strings quoted and escaped per RFC 8259, numbers as printf prints them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// `text` as a JSON string literal, quotes included.
std::string json_quote(std::string_view text);

// A JSON array of strings.
std::string json_string_array(const std::vector<std::string>& items);

}  // namespace shadelab
