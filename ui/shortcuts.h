// The editor's keyboard shortcuts. The keys are read from ImGui's input state
// (Debian's ImGui 1.86: io.KeysDown indexed by GLFW key codes), so tests can
// press them on a bare ImGui context.
#pragma once

namespace shadelab::ui {

enum class Command { none, undo, redo, save, save_as, open, export_, help, quit };

// The command the keys pressed in this frame ask for. A text field that has
// the keyboard keeps Ctrl+Z for itself.
Command shortcut_command();

}  // namespace shadelab::ui
