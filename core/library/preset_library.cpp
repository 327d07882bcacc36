#include "core/library/preset_library.h"

#include "core/formats/atomic_file.h"

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kExtension = ".json";
constexpr std::string_view kUserCategory = "user";
// The shipped categories, in the order list() shows them.
constexpr std::string_view kShippedCategories[] = {"materials", "rigs", "artifacts"};

bool ends_with(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

// The length of the UTF-8 sequence starting at text[i], or 0 if it is not a valid one
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    std::size_t n;
    unsigned min;
    unsigned code;
    if (c < 0x80) return 1;
    if ((c & 0xE0) == 0xC0) n = 2, min = 0x80, code = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) n = 3, min = 0x800, code = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) n = 4, min = 0x10000, code = c & 0x07;
    else return 0;
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return n;
}

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7F; }

std::string quoted(std::string_view name) { return "\"" + std::string(name) + "\""; }

void check_name(std::string_view name) {
    if (auto problem = preset_name_problem(name)) throw LibraryError("preset name " + quoted(name) + ": " + *problem);
}

// What the file says about itself, for list().
void describe(LibraryEntry& entry) {
    try {
        const Preset preset = load_preset(entry.path);
        entry.title = preset.name;
        entry.description = preset.description;
        entry.has_material = preset.material.has_value();
        entry.has_scene = preset.scene.has_value();
    } catch (const PresetError& e) {
        entry.problem = e.what();
    }
}

// The library names of the presets in `folder` (files "<name>.json" with a valid name).
std::vector<std::string> names_in(const fs::path& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string file = it->path().filename().string();
        if (!ends_with(file, kExtension) || !it->is_regular_file(ec)) continue;
        std::string name = file.substr(0, file.size() - kExtension.size());
        if (!preset_name_problem(name)) names.push_back(std::move(name));
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

std::optional<std::string> preset_name_problem(std::string_view name) {
    if (name.empty()) return "a name must not be empty";
    if (name.size() > kMaxPresetNameBytes)
        return "a name must be at most " + std::to_string(kMaxPresetNameBytes) + " bytes, this one has " +
               std::to_string(name.size());
    if (name.front() == '.') return "a name must not start with \".\"";
    for (std::size_t i = 0; i < name.size();) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (c == '/' || c == '\\') return "a name must not contain \"/\" or \"\\\"";
        if (is_control(c)) return "a name must not contain control characters";
        const std::size_t n = utf8_length(name, i);
        if (n == 0) return "a name must be valid UTF-8";
        i += n;
    }
    if (name.back() == ' ') return "a name must not end with a space";
    if (ends_with(name, kExtension) || ends_with(name, ".bak"))
        return "a name must not end with \".json\" or \".bak\" (give the name without the extension)";
    return std::nullopt;
}

std::string sanitise_preset_name(std::string_view text) {
    std::string name;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const std::size_t n = utf8_length(text, i);
        if (n == 0 || c == '/' || c == '\\' || is_control(c)) {
            if (name.empty() || name.back() != '-') name += '-';  // one "-" for a run of bad bytes
            i += n == 0 ? 1 : n;
            continue;
        }
        if (name.size() + n > kMaxPresetNameBytes) break;  // cut on a character boundary
        name.append(text.substr(i, n));
        i += n;
    }
    const auto strip = [&] {
        name.erase(0, std::min(name.find_first_not_of(". -"), name.size()));
        while (!name.empty() && (name.back() == ' ' || name.back() == '-')) name.pop_back();
        for (std::string_view suffix : {kExtension, std::string_view(".bak")})
            while (ends_with(name, suffix)) name.resize(name.size() - suffix.size());
    };
    strip();
    strip();  // removing ".json" may uncover a trailing space
    return name.empty() ? "untitled" : name;
}

fs::path user_library_dir(const char* xdg_data_home, const char* home) {
    // The XDG Base Directory spec: a relative $XDG_DATA_HOME is invalid and ignored.
    if (xdg_data_home && *xdg_data_home && fs::path(xdg_data_home).is_absolute())
        return fs::path(xdg_data_home) / "shadelab" / "presets";
    if (!home || !*home) throw LibraryError("cannot find the user library: neither XDG_DATA_HOME nor HOME is set");
    return fs::path(home) / ".local" / "share" / "shadelab" / "presets";
}

fs::path default_user_library_dir() { return user_library_dir(std::getenv("XDG_DATA_HOME"), std::getenv("HOME")); }

#ifndef SHADELAB_PRESETS_FROM_EXE
#define SHADELAB_PRESETS_FROM_EXE "../share/shadelab/presets"
#endif

namespace {

bool is_existing_folder(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(path, ec);
}

// True when `path` lies inside `folder` (both absolute and normalised).
[[maybe_unused]] bool is_inside(const fs::path& path, const fs::path& folder) {
    const auto [end, _] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
    return end == folder.end();
}

}  // namespace

std::vector<ShippedPresetsCandidate> shipped_presets_search(const char* presets_dir_env, const fs::path& exe) {
    std::vector<ShippedPresetsCandidate> search;
    const auto add = [&](std::string origin, fs::path path) {
        const bool exists = is_existing_folder(path);
        search.push_back({std::move(origin), std::move(path), exists});
    };
    if (presets_dir_env && *presets_dir_env) {
        add("SHADELAB_PRESETS_DIR", presets_dir_env);
        return search;
    }
    if (!exe.empty()) add("installed", (exe.parent_path() / SHADELAB_PRESETS_FROM_EXE).lexically_normal());
    // A moved or installed binary must not find the tree it was built from: the
    // source tree is for a binary still in its build tree.
#ifdef SHADELAB_BUILD_DIR
    const bool in_build_tree = exe.empty() || is_inside(exe.lexically_normal(), fs::path(SHADELAB_BUILD_DIR).lexically_normal());
#else
    const bool in_build_tree = true;  // a build that does not say where its tree is
#endif
    if (in_build_tree) add("source tree", fs::path(SHADELAB_SOURCE_DIR) / "presets");
    return search;
}

fs::path choose_shipped_presets_dir(const std::vector<ShippedPresetsCandidate>& search) {
    for (const ShippedPresetsCandidate& c : search)
        if (c.exists) return c.path;
    return search.empty() ? fs::path() : search.front().path;
}

fs::path current_executable() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe;
}

fs::path default_shipped_presets_dir() {
    return choose_shipped_presets_dir(shipped_presets_search(std::getenv("SHADELAB_PRESETS_DIR"), current_executable()));
}

PresetLibrary::PresetLibrary(fs::path shipped_dir, fs::path user_dir)
    : shipped_(std::move(shipped_dir)), user_(std::move(user_dir)) {}

PresetLibrary PresetLibrary::from_environment() { return {default_shipped_presets_dir(), default_user_library_dir()}; }

fs::path PresetLibrary::user_path(std::string_view name) const {
    check_name(name);
    return user_ / (std::string(name) + std::string(kExtension));
}

std::optional<fs::path> PresetLibrary::shipped_path(std::string_view name) const {
    if (preset_name_problem(name)) return std::nullopt;
    for (std::string_view category : kShippedCategories) {
        fs::path path = shipped_ / category / (std::string(name) + std::string(kExtension));
        std::error_code ec;
        if (fs::is_regular_file(path, ec)) return path;
    }
    return std::nullopt;
}

std::vector<LibraryEntry> PresetLibrary::list() const {
    std::vector<LibraryEntry> entries;
    const std::vector<std::string> user_names = names_in(user_);
    for (const std::string& name : user_names) {
        LibraryEntry entry;
        entry.name = name;
        entry.category = kUserCategory;
        entry.origin = PresetOrigin::user;
        entry.path = user_path(name);
        entry.shadows_shipped = shipped_path(name).has_value();
        describe(entry);
        entries.push_back(std::move(entry));
    }
    for (std::string_view category : kShippedCategories) {
        for (const std::string& name : names_in(shipped_ / category)) {
            if (std::binary_search(user_names.begin(), user_names.end(), name)) continue;  // shadowed
            // A name in two shipped categories resolves to the first; list only that one.
            if (shipped_path(name) != shipped_ / category / (name + std::string(kExtension))) continue;
            LibraryEntry entry;
            entry.name = name;
            entry.category = category;
            entry.origin = PresetOrigin::shipped;
            entry.path = shipped_ / category / (name + std::string(kExtension));
            describe(entry);
            entries.push_back(std::move(entry));
        }
    }
    return entries;
}

std::optional<LibraryEntry> PresetLibrary::find(std::string_view name) const {
    if (preset_name_problem(name)) return std::nullopt;
    LibraryEntry entry;
    entry.name = name;
    std::error_code ec;
    const auto shipped = shipped_path(name);
    if (fs::is_regular_file(user_path(name), ec)) {
        entry.category = kUserCategory;
        entry.origin = PresetOrigin::user;
        entry.path = user_path(name);
        entry.shadows_shipped = shipped.has_value();
    } else if (shipped) {
        entry.category = shipped->parent_path().filename().string();
        entry.origin = PresetOrigin::shipped;
        entry.path = *shipped;
    } else {
        return std::nullopt;
    }
    describe(entry);
    return entry;
}

Preset PresetLibrary::load(std::string_view name, std::vector<std::string>* warnings) const {
    return load_preset(resolve(name), warnings);
}

fs::path PresetLibrary::resolve(std::string_view name) const {
    check_name(name);
    std::error_code ec;
    if (fs::is_regular_file(user_path(name), ec)) return user_path(name);
    if (auto shipped = shipped_path(name)) return *shipped;
    throw LibraryError("no preset named " + quoted(name) + " in " + user_.string() + " or " + shipped_.string());
}

fs::path PresetLibrary::write(std::string_view name, Preset preset, bool replace) const {
    const fs::path path = user_path(name);
    std::error_code ec;
    if (!replace && fs::exists(path, ec))
        throw LibraryError("a user preset named " + quoted(name) + " already exists (" + path.string() + ")");
    fs::create_directories(user_, ec);
    if (ec) throw LibraryError("cannot create the user library " + user_.string() + ": " + ec.message());
    if (preset.name.empty()) preset.name = name;
    AtomicWriteOptions options;
    options.keep_backup = true;
    try {
        write_file_atomically(path, format_preset(preset), options);
    } catch (const AtomicFileError& e) {
        throw LibraryError(std::string("cannot save preset ") + quoted(name) + ": " + e.what());
    }
    return path;
}

fs::path PresetLibrary::save(std::string_view name, const Preset& preset) const { return write(name, preset, true); }

fs::path PresetLibrary::save_as(std::string_view name, const Preset& preset) const {
    Preset named = preset;
    named.name = name;
    return write(name, std::move(named), false);
}

fs::path PresetLibrary::rename(std::string_view from, std::string_view to) const {
    check_name(from);
    check_name(to);
    std::error_code ec;
    if (!fs::is_regular_file(user_path(from), ec)) {
        if (shipped_path(from))
            throw LibraryError("preset " + quoted(from) + " is shipped with Shadelab and read-only; duplicate it instead");
        throw LibraryError("no user preset named " + quoted(from));
    }
    if (from == to) return user_path(from);
    Preset preset = load_preset(user_path(from));
    preset.name = to;
    const fs::path path = write(to, std::move(preset), false);
    remove(from);
    return path;
}

fs::path PresetLibrary::duplicate(std::string_view from, std::string_view to) const {
    return save_as(to, load(from));
}

void PresetLibrary::remove(std::string_view name) const {
    const fs::path path = user_path(name);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        if (shipped_path(name)) throw LibraryError("preset " + quoted(name) + " is shipped with Shadelab and read-only");
        throw LibraryError("no user preset named " + quoted(name));
    }
    // Deleting keeps the file as its backup, so a mistaken delete can be undone by hand.
    fs::rename(path, backup_path(path), ec);
    if (ec) throw LibraryError("cannot delete preset " + quoted(name) + ": " + ec.message());
}

std::filesystem::path settings_dir() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "shadelab";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".config" / "shadelab";
    return std::filesystem::temp_directory_path() / "shadelab";
}

}  // namespace shadelab
