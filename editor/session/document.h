// The edited document: the material and scene being edited, where they came
// from, and the undo/redo history of every edit.
//
// Panels edit `model()` in place, so the preview follows a slider while it is
// dragged. The editor calls commit() when no widget is active any more: an
// edit becomes one step of the history when it is finished, so a whole drag is
// one undo step. The history holds whole snapshots: the model is small, and a
// snapshot restores it exactly (bit for bit), which diffs would have to prove.
#pragma once

#include "core/model/model.h"
#include "core/formats/preset_io.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::editor {

class Document {
public:
    struct Step {
        std::string label;  // what the edit did, e.g. "Material ks"
        Model model;        // the model after the edit
    };

    // A new, untitled document with the default material and scene.
    Document();

    // Replaces the document with a loaded preset (a preset without a material
    // or a scene takes the defaults). The history starts again from it.
    void open(const Preset& preset, std::filesystem::path path);
    // Opens work that has no file and counts as unsaved: restored from an
    // autosave, or a material imported from a glTF asset. `label` names the
    // first step of the history.
    void restore(const Preset& preset, const std::string& label = "Restore autosave");

    // The live model: panels edit it directly.
    Model& model() { return model_; }
    const Model& model() const { return model_; }

    // Records the live model as a step if it differs from the current step.
    // Returns true when a step was added. Redo steps beyond the current one
    // are dropped, as in every editor.
    bool commit(const std::string& label);
    // True while the live model holds edits that are not yet a step.
    bool pending() const { return !(model_ == history_[current_].model); }

    bool can_undo() const { return current_ > 0; }
    bool can_redo() const { return current_ + 1 < history_.size(); }
    // Undo first drops any pending edit, then moves one step back.
    void undo();
    void redo();
    // Moves to any step of the history (the history panel's click).
    void jump_to(std::size_t step);

    const std::vector<Step>& history() const { return history_; }
    std::size_t current_step() const { return current_; }

    // Unsaved changes: the live model differs from what was last opened or saved.
    bool dirty() const { return unsaved_ || !(model_ == saved_); }
    void mark_saved(std::filesystem::path path, std::string name);
    // The file moved (renamed, deleted: an empty path); unsaved changes stay unsaved.
    void set_file(std::filesystem::path path, std::string name);

    const std::string& name() const { return name_; }
    const std::filesystem::path& path() const { return path_; }

    // The document as a preset (material and scene), keeping the fields of
    // the opened file that this version does not know.
    Preset to_preset() const;

    static constexpr std::size_t kMaxHistory = 1000;

private:
    Model model_;
    Model saved_;
    std::vector<Step> history_;
    std::size_t current_ = 0;
    std::string name_ = "Untitled";
    std::string description_;
    std::filesystem::path path_;
    bool unsaved_ = false;  // restored work: unsaved whatever the model
    std::vector<std::pair<std::string, std::string>> unknown_fields_;
};

}  // namespace shadelab::editor
