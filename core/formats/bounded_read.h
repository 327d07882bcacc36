// Reading a file into memory with a bound (docs/reliability.md): every file
// the program reads whole goes through here, so that no input, however large
// or endless, can exhaust memory. Devices, FIFOs and sockets named as files
// are refused; standard input is read with the same bound.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

inline constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;

// The size limits of docs/reliability.md, one per kind of file.
inline constexpr std::uintmax_t kMaxPresetBytes = 16 * kMiB;  // preset files and a preset on stdin
inline constexpr std::uintmax_t kMaxMtlBytes = 16 * kMiB;     // Wavefront MTL
inline constexpr std::uintmax_t kMaxGltfBytes = 256 * kMiB;   // .gltf, .glb and each external buffer
inline constexpr std::uintmax_t kMaxImageBytes = 256 * kMiB;  // images read back by import
inline constexpr std::uintmax_t kMaxSettingsBytes = 1 * kMiB;  // the editor's settings.ini and session.lock

// A file that cannot be read whole. what() is "<source>: <reason>".
class BoundedReadError : public std::runtime_error {
public:
    BoundedReadError(std::string source, std::string reason);
    const std::string& source() const { return source_; }
    const std::string& reason() const { return reason_; }

private:
    std::string source_, reason_;
};

// What a file is called in messages, and its limit: {"preset file", kMaxPresetBytes}.
struct ReadBound {
    const char* kind;
    std::uintmax_t max_bytes;
};
inline constexpr ReadBound kPresetRead{"preset file", kMaxPresetBytes};
inline constexpr ReadBound kMtlRead{"MTL file", kMaxMtlBytes};
inline constexpr ReadBound kGltfRead{"glTF file", kMaxGltfBytes};
inline constexpr ReadBound kImageRead{"image", kMaxImageBytes};
inline constexpr ReadBound kSettingsRead{"settings file", kMaxSettingsBytes};
// The editor's autosave.json is a preset: kPresetRead.

// The bytes of the regular file `path`, at most bound.max_bytes of them.
// Throws BoundedReadError for a missing, unreadable or too large file, a
// directory, a device, a FIFO or a socket; `source` names it (default: path).
std::string read_bounded(const std::filesystem::path& path, ReadBound bound, const std::string& source = "");

// Every byte of an open descriptor (standard input: a pipe, a file, a
// terminal or a device alike), refused beyond bound.max_bytes.
std::string read_bounded_fd(int fd, const std::string& source, ReadBound bound);

// For files another library opens itself (images): refuses what read_bounded
// would refuse, without reading.
void check_bounded(const std::filesystem::path& path, ReadBound bound, const std::string& source = "");

// "16 MiB", "300 bytes": a size as the messages show it.
std::string size_text(std::uintmax_t bytes);

}  // namespace shadelab
