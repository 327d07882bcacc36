// The editor's keyboard shortcuts. The keys are read from ImGui's input state
// (Debian's ImGui 1.86: io.KeysDown indexed by GLFW key codes), so tests can
// press them on a bare ImGui context.
#pragma once

#include <cstddef>
#include <vector>

namespace shadelab::ui {

enum class Command { none, undo, redo, save, save_as, open, export_, help, quit };

// The command the keys pressed in this frame ask for. A text field that has
// the keyboard keeps Ctrl+Z for itself.
Command shortcut_command();

// The preview's view keys: no modifier, and none while a text field has the keyboard.
// 1-9 and 0 pick view_choices()[0..9] (combined ... spot factor), N the normals, O the
// overflow; [ and ] step the per-light views' light; H shows or hides the histogram.
struct ViewKey {
    enum class Action { none, view, previous_light, next_light, histogram };
    Action action = Action::none;
    std::size_t choice = 0;  // Action::view: an index into view_choices()
};
ViewKey view_shortcut();

// The view keys as the Help lists them.
struct ShortcutRow {
    const char* keys;
    const char* what;
};
const std::vector<ShortcutRow>& view_shortcut_rows();

}  // namespace shadelab::ui
