// The command line's contract: exit status 0 on success, 1 on an input or output error (a file
// that cannot be read, parsed or written), 2 on a usage error (flags that make no sense).
// Every error is one line on stderr, "rasterkit: <file or flag>: <what is wrong>".
#pragma once

#include <stdexcept>

namespace rk::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_io_error = 1;
inline constexpr int exit_usage_error = 2;

// A request that cannot be carried out as asked: a bad flag value, contradicting flags, an
// unknown name. Anything else thrown (std::runtime_error, rk::ModelError) is an I/O error.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Text a command was asked to print (stdout) that could not be written — a full disk, a closed
// stdout — is an I/O error: flushes stdout and throws std::runtime_error "standard output: cannot
// write: <reason>" if any write to it failed.
void check_standard_output();

}  // namespace rk::cli
