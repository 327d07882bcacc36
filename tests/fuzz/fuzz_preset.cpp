// The preset loader and validator on arbitrary bytes: it must either refuse
// with a PresetError or produce a preset whose canonical text reads back to the
// same canonical text.
#include "core/formats/preset_io.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    shadelab::Preset preset;
    std::vector<std::string> warnings;
    try {
        preset = shadelab::parse_preset(text, "fuzz.json", &warnings);
    } catch (const shadelab::PresetError&) {
        return 0;
    }
    const std::string once = shadelab::format_preset(preset);
    const std::string twice = shadelab::format_preset(shadelab::parse_preset(once, "canonical.json"));
    if (once != twice) std::abort();  // the canonical form must be a fixed point
    return 0;
}
