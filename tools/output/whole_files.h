// Files that appear whole or not at all.
//
// An image is encoded into memory first; its bytes are then written to a hidden temporary in
// the destination's folder with every write(), fsync() and close() checked, and the temporary is
// renamed over the destination only when all of that succeeded. rename(2) within one file system
// is atomic, so a reader (or a crash, a full disk, a signal) sees the old file or the whole new
// one, never a part. A frame with several files (PNG + AOV files) stages all of them and renames
// them together: a failure before the renames leaves none of them.
//
// Errors are std::runtime_error "<the path the user gave>: cannot write: <reason>" — never the
// temporary's name.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rk {

// Where writing `path` would go, after the checks that give a clearer message than a failed
// open(): the folder exists and may be written, `path` is not a folder, and an existing file may
// be written (a file without any write permission bit is refused even for root, as a protected
// file). A symbolic link is followed: the link's target is replaced, the link stays (as `cp`
// does). Throws std::runtime_error naming `path`.
std::string checked_destination(const std::string& path);

// `path` with its symbolic links followed to the file they name (which may not exist yet);
// `path` itself if it is no link or the links loop. Relative links are relative to their folder.
std::string followed_links(const std::string& path);

// The files of one frame. add() writes a temporary at once (so the encoded bytes can be freed);
// commit() renames every temporary onto its destination; whatever was not committed is removed
// by the destructor.
class WholeFiles {
public:
    WholeFiles() = default;
    WholeFiles(const WholeFiles&) = delete;
    WholeFiles& operator=(const WholeFiles&) = delete;
    ~WholeFiles();

    void add(const std::string& path, const std::vector<std::uint8_t>& bytes);
    // Returns the paths as given to add(), in order.
    std::vector<std::string> commit();

private:
    struct Staged {
        std::string path;         // as the user gave it (for messages)
        std::string destination;  // after following symbolic links
        std::string temporary;
        int slot;  // in the interrupt registry, or -1
    };
    std::vector<Staged> files_;
};

// One file, whole or not at all.
void write_whole_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Makes SIGINT, SIGTERM and SIGHUP (what Ctrl-C, `timeout`, Slurm and a closed terminal send)
// leave no temporary behind: the first signal removes the temporaries of the frame being
// written and exits with status 128 + signal — after the renames if they have begun, so that a
// frame is either all there or not at all; a second signal exits at once. For the command line.
void remove_temporaries_on_interrupt();

// Tests: replaces write(2) for the temporaries (to inject a failing disk); nullptr restores it.
using WriteFunction = std::function<long(int fd, const void* data, std::size_t size)>;
void set_write_function_for_testing(WriteFunction write);

}  // namespace rk
