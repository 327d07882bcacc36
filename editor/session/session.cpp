#include "editor/session/session.h"

#include "core/formats/atomic_file.h"
#include "core/formats/file_kind.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"

#include <sys/stat.h>

#include <exception>
#include <utility>

namespace shadelab::editor {

Preset found_from(Preset preset, const std::filesystem::path& preset_file) {
    if (preset.scene) preset.scene->mesh = mesh_found_from(preset.scene->mesh, preset_file.parent_path());
    return preset;
}

Preset relative_to(Preset preset, const std::filesystem::path& folder) {
    if (preset.scene) preset.scene->mesh = mesh_relative_to(preset.scene->mesh, folder);
    return preset;
}

Session::Session(PresetLibrary library, Settings settings) : library_(std::move(library)), settings_(std::move(settings)) {
    refresh_library();
}

void Session::refresh_library() {
    try {
        entries_ = library_.list();
    } catch (const std::exception& e) {
        log_.error(std::string("preset library: ") + e.what());
    }
}

std::vector<std::string> Session::material_presets() const {
    std::vector<std::string> names;
    for (const LibraryEntry& e : entries_)
        if (e.has_material && e.problem.empty()) names.push_back(e.name);
    return names;
}

std::string Session::entry_name_of(const std::filesystem::path& path) const {
    std::string name;
    std::error_code ec;
    for (const LibraryEntry& e : entries_)
        if (std::filesystem::equivalent(e.path, path, ec)) name = e.name;
    return name;
}

FileStamp file_stamp(const std::filesystem::path& path) {
    struct stat st {};
    if (path.empty() || ::stat(path.c_str(), &st) != 0) return {};
    return {true, static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino),
            static_cast<std::uint64_t>(st.st_size),
            static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

bool Session::file_changed_on_disk() const {
    return !document_.path().empty() && file_stamp(document_.path()) != disk_stamp_;
}

bool Session::reload() {
    if (document_.path().empty()) return false;
    return open(std::filesystem::path(document_.path()));
}

void Session::remember(const std::filesystem::path& path) { settings_.last_preset = std::filesystem::absolute(path).string(); }

bool Session::open(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".gltf" || ext == ".glb") return open_gltf(path);
    std::vector<std::string> warnings;
    try {
        const Preset preset = found_from(load_preset(path, &warnings), path);
        document_.open(preset, path);
        disk_stamp_ = file_stamp(path);
        library_name_ = entry_name_of(path);
        for (const std::string& w : warnings) log_.error("warning: " + w);
        log_.info("Opened " + path.string());
        remember(path);
        return true;
    } catch (const PresetError& e) {
        log_.error(e.what());
        return false;
    }
}

Session::SaveOutcome Session::save(bool overwrite_changes) {
    if (!overwrite_changes && file_changed_on_disk()) {
        log_.error(document_.path().string() + " changed on disk since it was opened: reload it, or save again to overwrite");
        return SaveOutcome::changed_on_disk;
    }
    if (!library_name_.empty()) {
        try {
            // A shipped preset is read-only: saving it makes the user's own copy, which shadows it.
            const Preset preset = relative_to(document_.to_preset(), library_.user_dir());
            const std::filesystem::path path = library_.save(library_name_, preset);
            document_.mark_saved(path, document_.name());
            disk_stamp_ = file_stamp(path);
            remember(path);
            log_.info("Saved " + library_name_ + " to " + path.string());
            refresh_library();
            return SaveOutcome::saved;
        } catch (const std::exception& e) {
            log_.error(std::string("save failed: ") + e.what());
            return SaveOutcome::failed;
        }
    }
    if (document_.path().empty()) return SaveOutcome::needs_name;
    // A copy: save_to() changes the document's path.
    return save_to(std::filesystem::path(document_.path())) ? SaveOutcome::saved : SaveOutcome::failed;
}

bool Session::save_to(const std::filesystem::path& path) {
    try {
        Preset preset = relative_to(document_.to_preset(), path.parent_path());
        if (document_.path().empty() || path != document_.path()) preset.name = path.stem().string();
        write_file_atomically(path, format_preset(preset));
        document_.mark_saved(path, preset.name);
        disk_stamp_ = file_stamp(path);
        library_name_ = entry_name_of(path);
        remember(path);
        log_.info("Saved " + path.string());
        refresh_library();
        return true;
    } catch (const std::exception& e) {
        log_.error(std::string("save failed: ") + e.what());
        return false;
    }
}

// A library change: its failure is logged, and the listing is read again
// either way, since a failed rename or save may still have changed the folder.
template <class Change>
bool Session::change_library(Change change) {
    bool changed = false;
    try {
        change();
        changed = true;
    } catch (const std::exception& e) {
        log_.error(e.what());
    }
    refresh_library();
    return changed;
}

bool Session::save_as(const std::string& name) {
    return change_library([&] {
        Preset preset = relative_to(document_.to_preset(), library_.user_dir());
        preset.name = name;
        const std::filesystem::path path = library_.save_as(name, preset);
        document_.mark_saved(path, name);
        disk_stamp_ = file_stamp(path);
        library_name_ = name;
        remember(path);
        log_.info("Saved as " + name + " (" + path.string() + ")");
    });
}

bool Session::rename(const std::string& from, const std::string& to) {
    return change_library([&] {
        const std::filesystem::path path = library_.rename(from, to);
        if (library_name_ == from) {
            library_name_ = to;
            document_.set_file(path, to);
            disk_stamp_ = file_stamp(path);
        }
        log_.info("Renamed " + from + " to " + to);
    });
}

bool Session::duplicate(const std::string& from, const std::string& to) {
    return change_library([&] {
        library_.duplicate(from, to);
        log_.info("Duplicated " + from + " as " + to);
    });
}

bool Session::remove(const std::string& name) {
    return change_library([&] {
        library_.remove(name);
        if (library_name_ == name) {
            // The shipped preset it shadowed (if any) is not this work: it has no file now.
            library_name_.clear();
            document_.set_file({}, document_.name());
            disk_stamp_ = {};
        }
        log_.info("Deleted " + name + " (kept as a .bak file)");
    });
}

std::optional<std::string> Session::apply(const std::string& name, PresetPart part) {
    try {
        std::vector<std::string> warnings;
        const std::filesystem::path file = library_.resolve(name);
        const Preset preset = found_from(load_preset(file, &warnings), file);
        for (const std::string& w : warnings) log_.error("warning: " + w);
        Model& model = document_.model();
        Model applied = model;
        apply_preset(preset, applied);
        if (part != PresetPart::scene) model.material = applied.material;
        if (part != PresetPart::material) model.scene = applied.scene;
        const char* named = part == PresetPart::both ? "" : part == PresetPart::material ? " (material)" : " (scene)";
        return "apply " + name + named;
    } catch (const std::exception& e) {
        log_.error(e.what());
        refresh_library();
        return std::nullopt;
    }
}

std::optional<Material> Session::compare_material(const std::string& name) {
    try {
        return library_.load(name).material.value_or(Material{});
    } catch (const std::exception& e) {
        log_.error(e.what());
        return std::nullopt;
    }
}

}  // namespace shadelab::editor
