#include "core/formats/file_kind.h"

#include <algorithm>
#include <cctype>

namespace shadelab {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace shadelab
