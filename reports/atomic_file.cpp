// Atomic replacement: the runner rewrites results.json after every case, and a crash or a reader
// at any moment must find either the previous file or the new one, never a torn mix.
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

[[noreturn]] void failWrite(const std::filesystem::path& path, std::string_view step, int error) {
    throw std::runtime_error(fmt::format("cannot write '{}': {}: {}", path.string(), step,
                                         std::generic_category().message(error)));
}

// Unique among threads (counter) and processes (pid), in the target's directory so that the
// final rename stays on one file system.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    static std::atomic<unsigned long> counter{0};
    const std::string name = fmt::format(".{}.tmp.{}.{}", path.filename().string(),
                                         static_cast<long>(::getpid()), counter++);
    return path.has_parent_path() ? path.parent_path() / name : std::filesystem::path(name);
}

// Owns the temporary file until it has been renamed into place; removes it otherwise.
class TemporaryFile {
  public:
    explicit TemporaryFile(std::filesystem::path temp) : path_(std::move(temp)) {
        fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        owned_ = fd_ >= 0;  // never remove a file this object did not create
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        if (fd_ >= 0) ::close(fd_);
        if (owned_) ::unlink(path_.c_str());
    }

    int fd() const { return fd_; }
    const std::filesystem::path& path() const { return path_; }
    // Closes the descriptor; returns 0 or an errno value (close can report a deferred write error).
    int close() {
        const int result = ::close(fd_);
        fd_ = -1;
        return result == 0 ? 0 : errno;
    }
    void committed() { owned_ = false; }

  private:
    std::filesystem::path path_;
    int fd_ = -1;
    bool owned_ = false;
};

// Writes everything, resuming after short writes and signals.
int writeAll(int fd, const std::string& contents) {
    std::size_t written = 0;
    while (written < contents.size()) {
        const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        written += static_cast<std::size_t>(n);
    }
    return 0;
}

// Makes the rename itself durable. Best effort: some file systems refuse fsync on directories.
void syncDirectory(const std::filesystem::path& dir) {
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
    if (!path.has_filename()) failWrite(path, "not a file name", EISDIR);
    TemporaryFile temp(temporaryPathFor(path));
    if (temp.fd() < 0) failWrite(path, "cannot create a temporary file", errno);
    if (const int error = writeAll(temp.fd(), contents)) failWrite(path, "write", error);
    if (::fsync(temp.fd()) != 0) failWrite(path, "fsync", errno);
    if (const int error = temp.close()) failWrite(path, "close", error);
    if (::rename(temp.path().c_str(), path.c_str()) != 0) failWrite(path, "rename", errno);
    temp.committed();
    syncDirectory(path.parent_path());
}

}  // namespace glassay::reports
