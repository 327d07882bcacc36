// Wavefront MTL, the classic file format of exactly this model (docs/presets.md):
//   Ka, Kd, Ks  <->  ka, kd, ks        Ns  <->  shininess n (the same exponent)
//   illum 1 (no specular highlight) <-> ks = 0;  illum 2 (highlight on) otherwise.
// The only file that includes tinyobjloader is core/formats/mtl_io.cpp.
#pragma once

#include "core/formats/preset_io.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// An MTL file that cannot be imported. what() is "<source>: <reason>".
class MtlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One material-only preset per `newmtl`, in file order, each named as in the
// file. Values outside the format's ranges are clamped into them, and each
// such change, or anything the model cannot represent (illum 3 and above,
// textures, transparency), is reported in `warnings` as
// "<source>: <material>: <what>". Throws MtlError for text with no material.
std::vector<Preset> parse_mtl(std::string_view text, const std::string& source,
                              std::vector<std::string>* warnings = nullptr);
std::vector<Preset> load_mtl(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

// The newmtl word of a preset name: blanks and control characters, on which
// MTL readers split a line, become '_' ("Black rubber" -> "Black_rubber"); an
// empty name is "material".
std::string mtl_name(const std::string& name);

// The MTL text of one material: a comment naming the preset, then, where
// mtl_name(name) differs from `name`, "# name: NAME" (restored by parse_mtl),
// then newmtl mtl_name(name), Ka, Kd, Ks, Ns and illum, numbers in the shortest form that reads
// back as the same double.
std::string format_mtl(const std::string& name, const Material& material, const std::string& comment = "");

}  // namespace shadelab
