// Atomic writes. The temporary lives in the target's own folder so the final rename(2) never
// crosses a file system and is atomic: readers see either the old file or the complete new one.
#include "parley/base/AtomicFile.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <random>

#include "parley/base/Error.h"

namespace parley {
namespace {

std::string systemError(const std::string& what, int err) { return what + " (" + std::strerror(err) + ")"; }

std::string randomSuffix() {
    static thread_local std::mt19937_64 rng{std::random_device{}() ^ (std::uint64_t(::getpid()) << 32)};
    static const char* hex = "0123456789abcdef";
    std::uint64_t v = rng();
    std::string s(12, '0');
    for (char& c : s) {
        c = hex[v & 15];
        v >>= 4;
    }
    return s;
}

std::string parentFolder(const std::string& path) {
    auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// A process killed mid-write (kill -9, power loss) leaves its NAME.tmp-PID-XXXX behind, up to the
// size of the export. The next write of the same NAME removes those whose writer is gone: the
// PID in the name says whose it is, so a temporary another live process is writing is kept.
void removeStaleTemporaries(const std::string& target) {
    const std::string folder = parentFolder(target);
    const auto slash = target.find_last_of('/');
    const std::string prefix = (slash == std::string::npos ? target : target.substr(slash + 1)) + ".tmp-";
    DIR* dir = ::opendir(folder.c_str());
    if (!dir) return;
    while (const dirent* e = ::readdir(dir)) {
        const std::string name = e->d_name;
        if (name.compare(0, prefix.size(), prefix) != 0) continue;
        char* end = nullptr;
        const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
        if (pid <= 0 || !end || *end != '-') continue;               // not one of ours
        if (::kill(pid_t(pid), 0) == 0 || errno == EPERM) continue;  // its writer is still running
        ::unlink((folder + "/" + name).c_str());
    }
    ::closedir(dir);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
    if (target_.empty()) throw Error("cannot write a file with an empty name");
    // The previous file's permission bits carry over, as an in-place overwrite would keep them.
    struct stat old {};
    const bool hadOld = ::stat(target_.c_str(), &old) == 0;
    if (hadOld && S_ISDIR(old.st_mode)) throw Error(target_, "is a folder, not a file");
    int fd = -1;
    for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
        tmp_ = target_ + ".tmp-" + std::to_string(::getpid()) + "-" + randomSuffix();
        fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        const int err = errno;
        tmp_.clear();
        throw Error(target_, systemError("cannot create a file in " + parentFolder(target_), err));
    }
    if (hadOld) (void)::fchmod(fd, old.st_mode & 07777);
    removeStaleTemporaries(target_);
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp_.c_str());
        throw Error(target_, systemError("cannot open for writing", err));
    }
}

AtomicFile::~AtomicFile() {
    if (file_) std::fclose(file_);
    if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::write(const void* data, std::size_t bytes) {
    if (!file_) throw Error(target_, "write after the file was closed");
    if (bytes == 0) return;
    errno = 0;
    if (std::fwrite(data, 1, bytes, file_) != bytes) {
        const int err = errno ? errno : EIO;
        throw Error(target_, systemError("write failed", err));
    }
}

void AtomicFile::commit() {
    if (!file_) throw Error(target_, "commit after the file was closed");
    errno = 0;
    // Buffered data may only fail here (a full disk often shows at flush, not at fwrite).
    if (std::fflush(file_) != 0) throw Error(target_, systemError("write failed", errno ? errno : EIO));
    if (::fsync(::fileno(file_)) != 0) throw Error(target_, systemError("cannot flush to disk", errno));
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0) throw Error(target_, systemError("write failed", errno ? errno : EIO));
    if (::rename(tmp_.c_str(), target_.c_str()) != 0)
        throw Error(target_, systemError("cannot replace the file", errno));
    committed_ = true;
    // Make the rename itself durable; failing to sync the folder does not undo the write.
    int dir = ::open(parentFolder(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        (void)::fsync(dir);
        ::close(dir);
    }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
    AtomicFile file(path);
    file.write(content);
    file.commit();
}

}  // namespace parley
