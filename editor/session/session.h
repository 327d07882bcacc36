// The editing session without a window: the document, the preset library,
// the settings, the log, and the file operations over them (open, save, save
// as, rename, duplicate, remove, apply a preset, load a material to compare).
//
// The frame asks and shows; the session does the file work once, with its
// bookkeeping (which library entry the document is, the last preset the
// settings remember) written in one place. Every outcome is a message in
// log(): errors never escape as exceptions, and the return values say what
// happened so that the frame can follow up (close a dialog, select an entry).
#pragma once

#include "core/library/preset_library.h"
#include "editor/session/document.h"
#include "editor/session/log.h"
#include "editor/session/settings.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::editor {

// What a file on disk is, cheaply: a stat, no read. Another writer's save
// (an atomic rename: a new inode) or an edit in place (a new size or time)
// changes it.
struct FileStamp {
    bool exists = false;
    std::uint64_t device = 0, inode = 0, size = 0;
    std::int64_t modified_ns = 0;
    bool operator==(const FileStamp&) const = default;
};
FileStamp file_stamp(const std::filesystem::path& path);

// Which part of a preset applying it replaces.
enum class PresetPart { both, material, scene };

class Session {
public:
    Session(PresetLibrary library, Settings settings);

    Document& document() { return document_; }
    const Document& document() const { return document_; }
    const PresetLibrary& library() const { return library_; }
    Settings& settings() { return settings_; }
    const Settings& settings() const { return settings_; }
    Log& log() { return log_; }
    const Log& log() const { return log_; }

    // The library as last listed (refresh_library() lists it again).
    const std::vector<LibraryEntry>& entries() const { return entries_; }
    // The open document's library name; empty when it is a plain file (or untitled).
    const std::string& library_name() const { return library_name_; }
    // The names of the listed presets that hold a loadable material.
    std::vector<std::string> material_presets() const;
    void refresh_library();

    // Replaces the document with the preset file, or with the first material
    // of a glTF file (.gltf, .glb: open_gltf). False (and an error logged)
    // when it cannot be read.
    bool open(const std::filesystem::path& path);

    // Opens a glTF asset as work: every material it holds becomes a preset
    // (core/formats/preset_import.h: exact from a Shadelab export, else the
    // inverse mapping of docs/gltf.md), listed in gltf_materials(); the first
    // becomes the document, unsaved and without a file, named after the
    // material. When the asset holds triangles they are the preview mesh
    // (a `file` mesh naming the asset); without, each material keeps its own
    // scene's mesh. False (an error logged, the document unchanged) when no
    // material can be imported.
    bool open_gltf(const std::filesystem::path& path);
    // The materials of the glTF asset last opened, and the asset.
    const std::vector<Preset>& gltf_materials() const { return gltf_materials_; }
    const std::filesystem::path& gltf_file() const { return gltf_file_; }
    // Replaces the document with material `index` of gltf_materials(), unsaved, as open_gltf opens the first.
    bool open_gltf_material(std::size_t index);

    enum class SaveOutcome { saved, failed, needs_name, changed_on_disk };
    // Saves where the document came from: a library entry into the user's
    // library (a shipped one gets a user copy that shadows it), a file into
    // that file. An untitled document needs a name first (needs_name). When
    // the document's file changed on disk since it was opened or saved
    // (another writer), nothing is written (changed_on_disk) unless
    // `overwrite_changes`: the frame asks first.
    SaveOutcome save(bool overwrite_changes = false);

    // True when the document's file is no longer what was opened or last
    // saved (another process wrote, replaced or deleted it). A stat: cheap
    // enough for the frame to call about once a second.
    bool file_changed_on_disk() const;
    // Reads the document's file again, dropping unsaved edits (Reload).
    bool reload();
    // Writes the document to the file `path` (atomically); the document takes
    // the file's name unless it is the file it came from.
    bool save_to(const std::filesystem::path& path);
    // Saves as the new user preset `name`; refuses to replace one that exists.
    bool save_as(const std::string& name);
    // Library operations on user presets; the document follows its own entry.
    bool rename(const std::string& from, const std::string& to);
    bool duplicate(const std::string& from, const std::string& to);
    bool remove(const std::string& name);
    // Applies the library preset `name` (or a part of it) to the live model.
    // Returns the undo step's label, or nullopt when the preset cannot be read.
    std::optional<std::string> apply(const std::string& name, PresetPart part);

    // The material the Compare tab shows beside the current one: the library
    // preset's (defaults when it has none); nullopt (an error logged) when it
    // cannot be read.
    std::optional<Material> compare_material(const std::string& name);

private:
    // The library entry the file is, if it is one.
    std::string entry_name_of(const std::filesystem::path& path) const;
    void remember(const std::filesystem::path& path);
    template <class Change>
    bool change_library(Change change);

    PresetLibrary library_;
    Settings settings_;
    Log log_;
    Document document_;
    std::vector<LibraryEntry> entries_;
    std::string library_name_;
    FileStamp disk_stamp_;  // of document_.path() when it was opened or last saved
    std::filesystem::path gltf_file_;
    std::vector<Preset> gltf_materials_;  // the preview mesh already set in each
};

// The editor keeps a file mesh's path absolute while it edits (core/model/mesh.h):
// found from the folder of the preset it was read from, written relative to
// the folder it is saved into.
Preset found_from(Preset preset, const std::filesystem::path& preset_file);
Preset relative_to(Preset preset, const std::filesystem::path& folder);

}  // namespace shadelab::editor
