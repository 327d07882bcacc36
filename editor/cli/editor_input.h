// `shadelab FILE`: what the editor opens when it is started with a file (a
// preset or a glTF asset) or a library name instead of a subcommand.
#pragma once

#include <string>
#include <vector>

namespace shadelab {
class PresetLibrary;
}

namespace shadelab::cli {

struct EditorInput {
    std::string preset;  // the preset or glTF file to open; empty with an error
    std::string how;     // for -v: which file the text named
    std::string error;   // why it cannot be opened, in the user's words (exit code 2)
};

// An existing preset or glTF file wins, then a library name; a word near a subcommand
// name is taken for a mistyped subcommand ("did you mean 'render'?"), else a word
// near a library name for a mistyped preset name.
EditorInput editor_input(const std::string& input, const PresetLibrary& library,
                         const std::vector<std::string>& subcommands);

}  // namespace shadelab::cli
