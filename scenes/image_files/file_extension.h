// A file name's extension, compared as users type it: ".PNG" is ".png".
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace rk {

// True if `path`'s extension (std::filesystem's: the last '.' of the file name on) is `ext`
// (".png", ".exr"), case-insensitive.
inline bool has_extension(const std::string& path, const std::string& ext) {
    const std::string own = std::filesystem::path(path).extension().string();
    return own.size() == ext.size() &&
           std::equal(own.begin(), own.end(), ext.begin(),
                      [](unsigned char a, unsigned char b) { return std::tolower(a) == std::tolower(b); });
}

}  // namespace rk
