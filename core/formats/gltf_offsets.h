// The optional offsets of a glTF file, checked in its JSON text before tinygltf
// reads it: tinygltf takes an optional byteOffset or byteStride that is no
// unsigned integer (-1, 1e300, 4.5, "8") for an absent one, that is 0, and the
// file would then be drawn from the wrong bytes without a word (docs/gltf.md).
#pragma once

#include <string>
#include <string_view>

namespace shadelab {

// Throws GltfError naming `source` and the field ("bufferViews[1].byteOffset") when
// a bufferView's byteOffset or byteStride, or an accessor's byteOffset, is present
// and not a JSON integer in [0, 2^64). Text that is not JSON is left to tinygltf.
// The nesting must already be bounded (check_json_depth): the walk recurses.
void check_gltf_offsets(std::string_view json, const std::string& source);

}  // namespace shadelab
