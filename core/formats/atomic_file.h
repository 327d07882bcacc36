// Writing files so that they are replaced whole or not at all.
//
// The bytes go to a temporary file in the target's own folder (so the final
// rename never crosses file systems), are flushed to the disk with fsync, and
// the temporary file is then renamed over the target, which POSIX makes
// atomic: a reader, a crash or a full disk sees the old file or the new one,
// never a half-written one. The folder is fsynced too, so the rename itself
// survives a power cut.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

// A file that could not be written. what() is "<path>: <reason>".
class AtomicFileError : public std::runtime_error {
public:
    AtomicFileError(const std::filesystem::path& path, const std::string& reason);
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

struct AtomicWriteOptions {
    // Keep the file being replaced as "<path>.bak": hard-linked to a name of
    // its own, then renamed over the backup, so that the target never
    // disappears and the backup is always one whole earlier version, even
    // while another process saves the same file.
    bool keep_backup = false;
};

// The backup write_file_atomically keeps of `path`: "<path>.bak".
std::filesystem::path backup_path(const std::filesystem::path& path);

// Replaces `path` with `bytes` atomically. Throws AtomicFileError; on failure
// `path` is untouched and no temporary file is left behind.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           const AtomicWriteOptions& options = {});

// A target that is a device or a pipe (/dev/null, /dev/full, a FIFO) is
// written in place instead: it cannot be replaced, and its errors (a full
// /dev/full) are reported like any other.
//
// For writers that must be given a path of their own (an image or glTF
// library): write to temp_path(), then commit(). The temporary file keeps the
// target's extension, so libraries that choose the format by extension choose
// the right one. If commit() is never reached (an exception, an early return)
// the destructor removes the temporary file and the target stays as it was.
//
//     AtomicFile file("out.png");
//     library_write(file.temp_path());
//     file.commit();
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path target, AtomicWriteOptions options = {});
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temp_path() const { return temp_; }
    // True when the target is a device or a pipe: temp_path() is the target itself.
    bool direct() const { return direct_; }

    // fsyncs the temporary file, keeps the backup if asked, renames it over
    // the target and fsyncs the folder. Throws AtomicFileError.
    void commit();

private:
    std::filesystem::path target_, temp_;
    AtomicWriteOptions options_;
    bool committed_ = false;
    bool direct_ = false;
};

}  // namespace shadelab
