#include "core/formats/bounded_read.h"

#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadelab {

BoundedReadError::BoundedReadError(std::string source, std::string reason)
    : std::runtime_error(source + ": " + reason), source_(std::move(source)), reason_(std::move(reason)) {}

std::string size_text(std::uintmax_t bytes) {
    if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

namespace {

std::string too_large(ReadBound bound) {
    return std::string("larger than the ") + size_text(bound.max_bytes) + " limit of a " + bound.kind +
           " (docs/reliability.md)";
}

// Refuses what is not a regular file, and a regular file over the limit.
void check_stat(const struct stat& st, const std::string& source, ReadBound bound) {
    if (S_ISDIR(st.st_mode)) throw BoundedReadError(source, std::string("is a directory, not a ") + bound.kind);
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
        throw BoundedReadError(source, std::string("is a device, not a ") + bound.kind + ": refused");
    if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode))
        throw BoundedReadError(source, std::string("is a FIFO or socket, not a ") + bound.kind + ": refused");
    if (!S_ISREG(st.st_mode)) throw BoundedReadError(source, std::string("is not a regular file: refused"));
    if (static_cast<std::uintmax_t>(st.st_size) > bound.max_bytes) throw BoundedReadError(source, too_large(bound));
}

// Closes a descriptor on every way out.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

int open_for_reading(const std::filesystem::path& path, const std::string& source) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer before it is refused.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) throw BoundedReadError(source, "cannot open the file (missing or unreadable)");
    return fd;
}

}  // namespace

std::string read_bounded_fd(int fd, const std::string& source, ReadBound bound) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw BoundedReadError(source, "read error");
    if (S_ISDIR(st.st_mode)) throw BoundedReadError(source, std::string("is a directory, not a ") + bound.kind);
    if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > bound.max_bytes)
        throw BoundedReadError(source, too_large(bound));
    std::string bytes;
    if (S_ISREG(st.st_mode)) bytes.reserve(static_cast<std::size_t>(st.st_size));
    char chunk[65536];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            throw BoundedReadError(source, "read error");
        }
        // The bound holds while reading too: a file may grow, a pipe has no size.
        if (bytes.size() + static_cast<std::size_t>(n) > bound.max_bytes) throw BoundedReadError(source, too_large(bound));
        bytes.append(chunk, static_cast<std::size_t>(n));
    }
    return bytes;
}

std::string read_bounded(const std::filesystem::path& path, ReadBound bound, const std::string& source_name) {
    const std::string source = source_name.empty() ? path.string() : source_name;
    const Fd file{open_for_reading(path, source)};
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) throw BoundedReadError(source, "read error");
    check_stat(st, source, bound);
    const int flags = ::fcntl(file.fd, F_GETFL);
    if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
    return read_bounded_fd(file.fd, source, bound);
}

void check_bounded(const std::filesystem::path& path, ReadBound bound, const std::string& source_name) {
    const std::string source = source_name.empty() ? path.string() : source_name;
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw BoundedReadError(source, "cannot open the file (missing or unreadable)");
    check_stat(st, source, bound);
}

}  // namespace shadelab
