#include "core/formats/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <vector>

namespace shadelab {

namespace fs = std::filesystem;

AtomicFileError::AtomicFileError(const fs::path& path, const std::string& reason)
    : std::runtime_error(path.string() + ": " + reason), path_(path) {}

namespace {

std::string errno_text(int error) { return std::strerror(error); }

// A file descriptor closed on every path out of a scope.
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    // Closes now and reports the error close() may be the first to see (NFS, quotas).
    int close() {
        const int result = ::close(fd_);
        fd_ = -1;
        return result == 0 ? 0 : errno;
    }

private:
    int fd_;
};

// The folder `path` lives in, "." for a bare file name.
fs::path folder_of(const fs::path& path) {
    const fs::path parent = path.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

void fsync_folder(const fs::path& folder, const fs::path& target) {
    Descriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() < 0) throw AtomicFileError(target, "cannot open the folder to sync it: " + errno_text(errno));
    // Some file systems cannot fsync a directory (EINVAL); the rename has happened anyway.
    if (::fsync(dir.get()) != 0 && errno != EINVAL)
        throw AtomicFileError(target, "cannot sync the folder: " + errno_text(errno));
}

// A name beside `path` no other process or call uses: ".<name>.bak-<pid>-<n>".
fs::path unique_beside(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    std::string name(1, '.');  // (not "." + name: g++ 12 warns falsely, -Wrestrict)
    name.append(path.filename().string()).append(".bak-").append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter++));
    return folder_of(path) / name;
}

// Replaces "<target>.bak" with the target as it is now, atomically: the old
// version is hard-linked (or, without hard links, copied) to a name of its own,
// then renamed over the backup. So the backup is always one whole version,
// never missing and never half-copied, even while another process saves the
// same file (docs/reliability.md).
void keep_backup(const fs::path& target) {
    const fs::path backup = backup_path(target);
    const fs::path staged = unique_beside(target);
    if (::link(target.c_str(), staged.c_str()) != 0) {
        const int error = errno;
        if (error == ENOENT) return;  // nothing to keep: the target is new
        std::error_code ec;
        // File systems without hard links: a copy, still renamed into place whole.
        fs::copy_file(target, staged, fs::copy_options::overwrite_existing, ec);
        if (ec) {
            fs::remove(staged, ec);
            throw AtomicFileError(target, "cannot keep the backup " + backup.string() + ": " + errno_text(error));
        }
    }
    const int renamed = ::rename(staged.c_str(), backup.c_str());
    const int error = errno;
    // rename() of two links to one file does nothing and succeeds (POSIX): the
    // backup already is this version, and the staged name is ours to remove.
    ::unlink(staged.c_str());
    if (renamed != 0) throw AtomicFileError(target, "cannot keep the backup " + backup.string() + ": " + errno_text(error));
}

}  // namespace

fs::path backup_path(const fs::path& path) { return fs::path(path.string() + ".bak"); }

AtomicFile::AtomicFile(fs::path target, AtomicWriteOptions options) : target_(std::move(target)), options_(options) {
    if (target_.filename().empty()) throw AtomicFileError(target_, "is not a file name");
    std::error_code ec;
    const fs::file_status status = fs::status(target_, ec);
    if (fs::is_directory(status)) throw AtomicFileError(target_, "is a directory");
    // A device or a pipe (/dev/null, /dev/full, a FIFO) cannot be replaced, and
    // must not be: it is written in place, and its errors (ENOSPC) reported.
    if (fs::is_character_file(status) || fs::is_fifo(status)) {
        direct_ = true;
        temp_ = target_;
        return;
    }
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw AtomicFileError(target_, "is not a regular file, a device or a pipe");
    // ".<stem>.tmp-XXXXXX<ext>": hidden, recognisable, and with the target's extension.
    const std::string extension = target_.extension().string();
    std::string temp_name = target_.stem().string();
    temp_name.insert(0, 1, '.');  // (not "." + stem: g++ 12 warns falsely, -Wrestrict)
    temp_name.append(".tmp-XXXXXX").append(extension);
    const std::string pattern = (folder_of(target_) / temp_name).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkstemps(buffer.data(), static_cast<int>(extension.size()));
    if (fd < 0) {
        const int error = errno;
        throw AtomicFileError(target_, "cannot create a temporary file in " + folder_of(target_).string() + ": " +
                                           errno_text(error));
    }
    temp_ = fs::path(buffer.data());
    // mkstemps makes the file 0600; a replaced file keeps its mode, a new one gets 0644.
    struct stat old {};
    const mode_t mode = ::stat(target_.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;
    ::fchmod(fd, mode);
    ::close(fd);
}

AtomicFile::~AtomicFile() {
    if (!committed_ && !direct_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::commit() {
    if (committed_) throw AtomicFileError(target_, "already committed");
    if (direct_) {
        committed_ = true;
        return;
    }
    {
        Descriptor fd(::open(temp_.c_str(), O_RDONLY | O_CLOEXEC));
        if (fd.get() < 0) throw AtomicFileError(target_, "cannot reopen the temporary file: " + errno_text(errno));
        if (::fsync(fd.get()) != 0) throw AtomicFileError(target_, "cannot sync the file to disk: " + errno_text(errno));
    }
    if (options_.keep_backup) keep_backup(target_);
    if (::rename(temp_.c_str(), target_.c_str()) != 0)
        throw AtomicFileError(target_, "cannot replace the file: " + errno_text(errno));
    committed_ = true;
    fsync_folder(folder_of(target_), target_);
}

void write_file_atomically(const fs::path& path, std::string_view bytes, const AtomicWriteOptions& options) {
    AtomicFile file(path, options);
    {
        Descriptor fd(::open(file.temp_path().c_str(), O_WRONLY | (file.direct() ? 0 : O_TRUNC) | O_CLOEXEC));
        if (fd.get() < 0) throw AtomicFileError(path, "cannot open the temporary file: " + errno_text(errno));
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
            if (n < 0) {
                if (errno == EINTR) continue;
                throw AtomicFileError(path, "cannot write: " + errno_text(errno));
            }
            done += static_cast<std::size_t>(n);
        }
        if (const int error = fd.close(); error != 0) throw AtomicFileError(path, "cannot write: " + errno_text(error));
    }
    file.commit();
}

}  // namespace shadelab
