// OpenImageIO, loaded on first use: the module libshadelab_oiio.so is opened
// with dlopen() only when a format other than PNG (or text drawing) is needed,
// so that start-up costs none of its libraries (docs/startup.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

struct ShadelabOiioApi;

namespace shadelab {

// The module's file name.
inline constexpr const char* kOiioModuleName = "libshadelab_oiio.so";

// Where the module is looked for, in order: $SHADELAB_OIIO_MODULE alone when it
// is set; otherwise beside the executable (a build tree), in ../lib/shadelab/
// beside it (an installed tree), then where this build put it.
std::vector<std::filesystem::path> oiio_module_candidates();

// The module's table, loaded by the first call (thread-safe); nullptr when it
// cannot be loaded, and oiio_module_problem() then says why.
const ShadelabOiioApi* oiio_module();
std::string oiio_module_problem();

}  // namespace shadelab
