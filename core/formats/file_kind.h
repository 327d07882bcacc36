// What kind of file a path names, told by its extension: the one rule that
// picks an image format, an importer or a glTF flavour (docs/cli.md).
#pragma once

#include <filesystem>
#include <string>

namespace shadelab {

// The extension of `path` with its dot, in lower case (".PNG" -> ".png"); empty when there is none.
std::string lower_extension(const std::filesystem::path& path);

}  // namespace shadelab
