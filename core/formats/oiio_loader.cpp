#include "core/formats/oiio_loader.h"

#include "core/formats/oiio/oiio_api.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

namespace shadelab {

namespace {

struct Loaded {
    const ShadelabOiioApi* api = nullptr;
    std::string problem;
};

std::string joined(const std::vector<std::filesystem::path>& paths) {
    std::string text;
    for (const auto& path : paths) text += (text.empty() ? "" : ", ") + path.string();
    return text;
}

Loaded load() {
    Loaded loaded;
    const std::vector<std::filesystem::path> candidates = oiio_module_candidates();
    for (const std::filesystem::path& path : candidates) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) continue;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            loaded.problem = "the OpenImageIO module " + path.string() + " cannot be loaded: " + (why ? why : "dlopen failed");
            return loaded;
        }
        auto entry = reinterpret_cast<shadelab_oiio_entry>(dlsym(handle, SHADELAB_OIIO_ENTRY));
        const ShadelabOiioApi* api = entry ? entry() : nullptr;
        if (!api || api->version != SHADELAB_OIIO_API_VERSION) {
            loaded.problem = "the OpenImageIO module " + path.string() + " is not one of this Shadelab " SHADELAB_VERSION;
            return loaded;  // kept open: its static objects may already be in use
        }
        loaded.api = api;
        return loaded;
    }
    loaded.problem = "the OpenImageIO module " + std::string(kOiioModuleName) + " is missing (looked for " + joined(candidates) + ")";
    return loaded;
}

const Loaded& loaded() {
    static const Loaded once = load();  // C++ makes the first call's initialisation thread-safe
    return once;
}

}  // namespace

std::vector<std::filesystem::path> oiio_module_candidates() {
    if (const char* chosen = std::getenv("SHADELAB_OIIO_MODULE"); chosen && *chosen) return {chosen};
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back(exe.parent_path() / kOiioModuleName);
        paths.push_back((exe.parent_path() / ".." / "lib" / "shadelab" / kOiioModuleName).lexically_normal());
    }
#ifdef SHADELAB_OIIO_BUILD_MODULE
    // Test and benchmark programs live in other folders of the build tree.
    const std::filesystem::path built(SHADELAB_OIIO_BUILD_MODULE);
    if (std::find(paths.begin(), paths.end(), built) == paths.end()) paths.push_back(built);
#endif
    return paths;
}

const ShadelabOiioApi* oiio_module() { return loaded().api; }

std::string oiio_module_problem() { return loaded().problem; }

}  // namespace shadelab
