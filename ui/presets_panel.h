// Presets: the shipped and user libraries with thumbnails, search, apply,
// and the library operations. The panel only asks; the editor's session does
// the file work (editor/session/session.h) and reports the outcome in its log.
#pragma once

#include "core/library/preset_library.h"
#include "ui/widgets.h"

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

namespace shadelab::ui {

enum class ApplyPart { both, material, scene };

struct PresetAction {
    enum class Kind { none, apply, open, save, save_as, rename, duplicate, remove, refresh };
    Kind kind = Kind::none;
    std::string name;      // the library entry acted on
    std::string new_name;  // save as, rename, duplicate
    ApplyPart part = ApplyPart::both;
};

struct PresetsPanelState {
    std::string search;
    std::string selected;            // library name
    ApplyPart part = ApplyPart::both;
    std::string new_name;            // the name field of save as / rename / duplicate
    std::string pending_delete;      // a delete waiting for confirmation
};

// `thumbnail(entry)` returns the entry's texture, or nullptr while it is being
// rendered. `current` names the open document's library entry (marked, with a
// "*" when `dirty`).
// Each entry's row is placed in `ctx` as "preset <name>".
PresetAction presets_panel(PanelContext& ctx, PresetsPanelState& state, const std::vector<LibraryEntry>& entries,
                           const std::function<ImTextureID(const LibraryEntry&)>& thumbnail, const std::string& current,
                           bool dirty);

}  // namespace shadelab::ui
