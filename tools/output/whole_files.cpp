#include "tools/output/whole_files.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rk {

namespace {

namespace fs = std::filesystem;

std::runtime_error cannot_write(const std::string& path, const std::string& why) {
    return std::runtime_error(path + ": cannot write: " + why);
}

std::string errno_text(int err) { return std::strerror(err); }

// ---- The temporaries that exist right now, for the signal handler --------------------------
// A signal handler may only call async-signal-safe functions (POSIX.1-2017 §2.4.3): unlink()
// and _exit() are; std::string, malloc and locks are not. So the names live in fixed slots
// that the handler reads as they are, and a slot is published (used = true) only after its name
// is complete. The table is constant-initialised (all zero, in .bss): a dynamic initialiser
// would write every slot's flag at start-up and so fault in its 1 MiB page by page in every
// run, where a run that writes one file touches only the first slot's page.
constexpr int registry_slots = 256;
constexpr std::size_t max_temporary_name = 4096;
struct Slot {
    std::atomic<bool> used{false};
    char name[max_temporary_name]{};
};
constinit Slot registry[registry_slots];
std::mutex registry_mutex;           // claiming slots; never taken by the handler
std::atomic<int> pending_signal{0};  // the first signal received, 0 if none
std::atomic<bool> renaming{false};   // a frame's renames are under way: let them finish

int claim_slot(const std::string& name) {
    if (name.size() >= max_temporary_name) return -1;
    std::lock_guard lock(registry_mutex);
    for (int i = 0; i < registry_slots; ++i) {
        if (registry[i].used.load(std::memory_order_relaxed)) continue;
        std::memcpy(registry[i].name, name.c_str(), name.size() + 1);
        registry[i].used.store(true, std::memory_order_release);
        return i;
    }
    return -1;
}

void release_slot(int slot) {
    if (slot >= 0) registry[slot].used.store(false, std::memory_order_release);
}

void remove_registered_temporaries() {
    for (Slot& s : registry)
        if (s.used.load(std::memory_order_acquire)) ::unlink(s.name);
}

extern "C" void on_interrupt(int sig) {
    const bool first = pending_signal.exchange(sig) == 0;
    if (first && renaming.load()) return;  // WholeFiles::commit exits once its renames are done
    remove_registered_temporaries();
    ::_exit(128 + sig);
}

WriteFunction& write_function() {
    static WriteFunction f;
    return f;
}

long write_some(int fd, const void* data, std::size_t size) {
    if (const WriteFunction& f = write_function()) return f(fd, data, size);
    return ::write(fd, data, size);
}

// A hidden name beside the destination: "dir/.name.rk-<pid>-<n>".
std::string temporary_beside(const std::string& destination) {
    static std::atomic<unsigned> counter{0};
    const fs::path p(destination);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    // Appended to "." rather than `"." + p.filename().string()`: GCC 12 reports a false -Wrestrict
    // on `const char* + std::string&&`.
    std::string name = ".";
    name += p.filename().string();
    name += ".rk-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    return (dir / name).string();
}

// Writes all of `bytes` to a new file `temporary`, with the permission bits of the file it will
// replace (if any), and makes them durable. Throws (naming `path`) on any failure; the caller
// removes the temporary.
void write_temporary(const std::string& path, const std::string& destination, const std::string& temporary,
                     const std::vector<std::uint8_t>& bytes) {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw cannot_write(path, errno_text(errno));
    struct stat old {};
    if (::stat(destination.c_str(), &old) == 0) ::fchmod(fd, old.st_mode & 07777);
    std::size_t done = 0;
    while (done < bytes.size()) {
        const long n = write_some(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;  // write(2) returning 0 for a regular file: no room
            ::close(fd);
            throw cannot_write(path, errno_text(err));
        }
        done += static_cast<std::size_t>(n);
    }
    // A delayed-allocation file system (ext4, XFS, NFS) may report a full disk or an I/O error
    // only here: fsync(2) and close(2) are part of the write.
    if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a special file that cannot sync
        const int err = errno;
        ::close(fd);
        throw cannot_write(path, errno_text(err));
    }
    if (::close(fd) != 0) throw cannot_write(path, errno_text(errno));
}

}  // namespace

std::string followed_links(const std::string& path) {
    std::error_code ec;
    fs::path p(path);
    for (int depth = 0; fs::symlink_status(p, ec).type() == fs::file_type::symlink; ++depth) {
        const fs::path target = fs::read_symlink(p, ec);
        if (ec || depth == 40) return path;  // a loop: open() will say so
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    return p.string();
}

std::string checked_destination(const std::string& path) {
    std::error_code ec;
    const fs::path p(followed_links(path));
    if (fs::symlink_status(p, ec).type() == fs::file_type::symlink)
        throw cannot_write(path, "too many levels of symbolic links");
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    const fs::file_status status = fs::status(p, ec);
    if (status.type() == fs::file_type::directory) throw cannot_write(path, "it is a folder");
    const fs::file_status dir_status = fs::status(dir, ec);
    if (dir_status.type() == fs::file_type::not_found)
        throw cannot_write(path, "folder '" + dir.string() + "' does not exist");
    if (dir_status.type() != fs::file_type::directory)
        throw cannot_write(path, "'" + dir.string() + "' is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw cannot_write(path, "no permission to write in folder '" + dir.string() + "'");
    if (status.type() != fs::file_type::not_found) {
        if (status.type() != fs::file_type::regular) throw cannot_write(path, "it is not a regular file");
        // access() grants root everything; a file without any write bit was protected on purpose.
        const bool no_write_bit =
            (status.permissions() & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) ==
            fs::perms::none;
        if (no_write_bit || ::access(p.c_str(), W_OK) != 0)
            throw cannot_write(path, "the file is read-only (no write permission)");
    }
    return p.string();
}

WholeFiles::~WholeFiles() {
    for (const Staged& f : files_) {
        ::unlink(f.temporary.c_str());
        release_slot(f.slot);
    }
}

void WholeFiles::add(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    Staged f{path, checked_destination(path), {}, -1};
    f.temporary = temporary_beside(f.destination);
    // Registered before it exists, so that no moment has an unregistered temporary on disk.
    f.slot = claim_slot(f.temporary);
    files_.push_back(f);
    write_temporary(path, f.destination, f.temporary, bytes);
}

std::vector<std::string> WholeFiles::commit() {
    std::error_code ec;
    // A rename fails for a destination that became a folder meanwhile: checked for all first,
    // so that such a failure leaves none renamed.
    for (const Staged& f : files_)
        if (fs::is_directory(f.destination, ec)) throw cannot_write(f.path, "it is a folder");
    std::vector<std::string> written;
    renaming.store(true);
    for (const Staged& f : files_) {
        if (::rename(f.temporary.c_str(), f.destination.c_str()) != 0) {
            renaming.store(false);
            throw cannot_write(f.path, errno_text(errno));
        }
        written.push_back(f.path);
    }
    for (const Staged& f : files_) release_slot(f.slot);
    files_.clear();
    renaming.store(false);
    if (const int sig = pending_signal.load()) {  // a signal arrived during the renames
        remove_registered_temporaries();
        ::_exit(128 + sig);
    }
    return written;
}

void write_whole_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    WholeFiles files;
    files.add(path, bytes);
    files.commit();
}

void remove_temporaries_on_interrupt() {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

void set_write_function_for_testing(WriteFunction write) { write_function() = std::move(write); }

}  // namespace rk
