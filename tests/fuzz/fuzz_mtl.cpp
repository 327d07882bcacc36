// MTL import on arbitrary bytes: refused with an MtlError or a PresetError, or
// every preset it makes is valid and survives format -> parse unchanged.
#include "core/formats/mtl_io.h"
#include "core/formats/preset_io.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<shadelab::Preset> presets;
    std::vector<std::string> warnings;
    try {
        presets = shadelab::parse_mtl(text, "fuzz.mtl", &warnings);
    } catch (const shadelab::MtlError&) {
        return 0;
    } catch (const shadelab::PresetError&) {
        return 0;
    }
    for (const shadelab::Preset& preset : presets) {
        const std::string once = shadelab::format_preset(preset);
        const std::string twice = shadelab::format_preset(shadelab::parse_preset(once, "mtl.json"));
        if (once != twice) std::abort();
    }
    return 0;
}
