// The editor's look: one dark theme with a warm accent, and DejaVu Sans.
#pragma once

#include <imgui.h>

namespace shadelab::ui {

// The font file the editor uses when it exists (Debian's fonts-dejavu-core).
inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kMonoFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// Text that reports a failure (errors, broken presets) and a success.
inline const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
inline const ImVec4 kOkColour(0.55f, 0.85f, 0.55f, 1.0f);

struct Fonts {
    bool dejavu = false;  // false: ImGui's own font (the file was missing)
};

// Adds DejaVu Sans (with Greek, super/subscripts and maths symbols) at 15 px
// times `scale` to the font atlas; ImGui's built-in font when the file is
// missing. Call before the atlas is built.
Fonts load_fonts(float scale);

// The colours, spacing and rounding, with sizes multiplied by `scale`.
void apply_theme(float scale);

}  // namespace shadelab::ui
