#include "editor/session/document.h"

namespace shadelab::editor {

Document::Document() { history_.push_back({"New document", model_}); }

void Document::open(const Preset& preset, std::filesystem::path path) {
    model_.material = preset.material.value_or(Material{});
    model_.scene = preset.scene.value_or(Scene{});
    saved_ = model_;
    history_.assign(1, Step{"Open " + (preset.name.empty() ? path.filename().string() : preset.name), model_});
    current_ = 0;
    name_ = preset.name.empty() ? path.stem().string() : preset.name;
    description_ = preset.description;
    path_ = std::move(path);
    unknown_fields_ = preset.unknown_fields;
    unsaved_ = false;
}

void Document::restore(const Preset& preset, const std::string& label) {
    open(preset, {});
    history_.front().label = label;
    unsaved_ = true;
}

bool Document::commit(const std::string& label) {
    if (!pending()) return false;
    history_.resize(current_ + 1);
    history_.push_back({label.empty() ? std::string("Edit") : label, model_});
    if (history_.size() > kMaxHistory) history_.erase(history_.begin());
    current_ = history_.size() - 1;
    return true;
}

void Document::undo() {
    if (pending()) {
        model_ = history_[current_].model;
        return;
    }
    if (can_undo()) model_ = history_[--current_].model;
}

void Document::redo() {
    if (pending()) model_ = history_[current_].model;
    if (can_redo()) model_ = history_[++current_].model;
}

void Document::jump_to(std::size_t step) {
    if (step >= history_.size()) return;
    current_ = step;
    model_ = history_[current_].model;
}

void Document::mark_saved(std::filesystem::path path, std::string name) {
    saved_ = model_;
    unsaved_ = false;
    path_ = std::move(path);
    name_ = std::move(name);
}

void Document::set_file(std::filesystem::path path, std::string name) {
    if (path.empty()) unsaved_ = true;  // no file holds this work any more
    path_ = std::move(path);
    name_ = std::move(name);
}

Preset Document::to_preset() const {
    Preset preset;
    preset.name = name_;
    preset.description = description_;
    preset.material = model_.material;
    preset.scene = model_.scene;
    preset.unknown_fields = unknown_fields_;
    return preset;
}

}  // namespace shadelab::editor
