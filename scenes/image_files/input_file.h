// Reading a file the user names, directly or through another file (a model, its buffers, MTL
// libraries and textures, an environment map): one function, so that every input gets the same
// checks. Only a regular file is read: a FIFO would block the run forever, a device such as
// /dev/zero (or a link to it) would be read until memory runs out, and a folder cannot be read
// at all. The file is opened without blocking (O_NONBLOCK: opening a FIFO waits for a writer)
// and its type is taken from the open descriptor (fstat), so a link is judged by what it names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rk {

// Reads the whole of `path` into `bytes`: nullopt, or why not in a few words, for the caller's
// one-line message: "no such file", "is a directory", "is not a regular file", "cannot open the
// file: <reason>", "read error: <reason>".
std::optional<std::string> read_input_file(const std::string& path, std::vector<std::uint8_t>& bytes);

}  // namespace rk
