// The command line's `--set PATH=VALUE` (and `--compare PATH=A,B`) overrides,
// applied to a preset the way `shadelab render` applies them
// (editor/cli/render_plan.cpp: parse_override / make_override, then
// parse_preset with PresetEdits).
//
// Input: override lines, an empty line, then the preset text. A line starting
// with "compare " is split like --compare's values. Without an empty line the
// whole input is overrides, applied to the smallest preset.
//
// Every refusal is a PresetError naming where it came from; a preset that loads
// has a canonical text that is a fixed point, and applying the same overrides
// to that canonical text changes nothing.
#include "core/formats/preset_io.h"
#include "core/formats/preset_overrides.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

constexpr std::size_t kMaxOverrides = 16;

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_override: %s\n%s\n", what, detail.c_str());
    std::abort();
}

void check_error(const shadelab::PresetError& e) {
    if (e.source().empty() || e.reason().empty()) fail("an error without its source or reason", e.what());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const std::size_t blank = input.find("\n\n");
    const std::string_view lines = blank == std::string_view::npos ? input : input.substr(0, blank);
    const std::string_view preset_text =
        blank == std::string_view::npos ? std::string_view(R"({"shadelab": 1})") : input.substr(blank + 2);

    shadelab::PresetEdits edits;
    for (std::size_t start = 0; start <= lines.size() && edits.overrides.size() < kMaxOverrides;) {
        std::size_t end = lines.find('\n', start);
        if (end == std::string_view::npos) end = lines.size();
        const std::string_view line = lines.substr(start, end - start);
        start = end + 1;
        try {
            if (line.substr(0, 8) == "compare ") {
                // --compare FIELD=A,B,...: each value becomes one override (render_plan.cpp).
                const std::string_view spec = line.substr(8);
                const std::size_t equals = spec.find('=');
                if (equals == std::string_view::npos) continue;
                for (const std::string& value : shadelab::split_top_level(spec.substr(equals + 1)))
                    edits.overrides.push_back(shadelab::make_override(spec.substr(0, equals), value, "--compare"));
            } else {
                edits.overrides.push_back(shadelab::parse_override(line, "--set"));
            }
        } catch (const shadelab::PresetError& e) {
            check_error(e);
        }
    }

    shadelab::Preset preset;
    try {
        preset = shadelab::parse_preset(preset_text, "fuzz.json", edits);
    } catch (const shadelab::PresetError& e) {
        check_error(e);
        return 0;
    }
    const std::string once = shadelab::format_preset(preset);
    shadelab::Preset again;
    try {
        again = shadelab::parse_preset(once, "canonical.json");
    } catch (const shadelab::PresetError& e) {
        fail("the canonical text of an overridden preset does not load", std::string(e.what()) + "\n" + once);
    }
    if (shadelab::format_preset(again) != once) fail("the canonical text is not a fixed point", once);
    // The overrides already hold in the result: applying them again is a no-op.
    try {
        const std::string twice = shadelab::format_preset(shadelab::parse_preset(once, "canonical.json", edits));
        if (twice != once) fail("applying the overrides twice differs from once", once + "\n---\n" + twice);
    } catch (const shadelab::PresetError& e) {
        fail("the overrides do not apply to their own result", std::string(e.what()) + "\n" + once);
    }
    return 0;
}
