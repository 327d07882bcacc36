// JSON nesting, refused before any parser sees it (docs/reliability.md):
// parsers, printers and destructors of nested values recurse, and a few
// hundred kilobytes of "[[[[..." would otherwise exhaust the stack.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace shadelab {

// The deepest nesting of arrays and objects a preset, glTF or --set value may have.
inline constexpr int kMaxJsonDepth = 64;

// The byte offset of the first '[' or '{' that opens level max_depth + 1,
// strings skipped; nullopt when the text nests no deeper than max_depth.
std::optional<std::size_t> json_too_deep(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace shadelab
