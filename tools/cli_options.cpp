#include "tools/cli_options.h"

#include "raster/image.h"
#include "tools/cli_errors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace rk::cli {

namespace {

// The whole of `s` as an int (no sign, spaces or trailing characters allowed by the callers).
bool parse_int(std::string_view s, int& out) {
    if (s.empty()) return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

// strtof reports ERANGE for a subnormal (1e-45 is the smallest) as for an overflow (±HUGE_VALF):
// only the overflow is refused.
bool parse_float(const std::string& s, float& out) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
    char* end = nullptr;
    errno = 0;
    const float v = std::strtof(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
    if (errno == ERANGE && std::abs(v) >= 1.0f) return false;  // overflow
    out = v;
    return true;
}

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::pair<int, int> parse_size(const std::string& text) {
    const std::string expected = "--size " + text + ": expected WIDTHxHEIGHT, e.g. 640x480";
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) throw UsageError(expected);
    int w = 0, h = 0;
    if (!parse_int(std::string_view(text).substr(0, x), w) || !parse_int(std::string_view(text).substr(x + 1), h))
        throw UsageError(expected);
    if (w < 1 || h < 1 || w > max_image_size || h > max_image_size)
        throw UsageError("--size " + text + ": width and height must be 1.." + std::to_string(max_image_size));
    return {w, h};
}

glm::vec3 parse_vec3(const std::string& flag, const std::string& text) {
    glm::vec3 v(0.0f);
    std::string_view rest(text);
    for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos)) break;
        const std::string item(trim(rest.substr(0, comma)));
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
        if (!parse_float(item, v[i])) break;
        if (i == 2) return v;
    }
    throw UsageError(flag + " " + text + ": expected three finite numbers x,y,z, e.g. 0,1.5,4");
}

FrameRange parse_frame_range(const std::string& text) {
    FrameRange r;
    const auto dash = text.find('-');
    const bool ok = dash == std::string::npos ? parse_int(text, r.first) && (r.last = r.first, true)
                                              : parse_int(std::string_view(text).substr(0, dash), r.first) &&
                                                    parse_int(std::string_view(text).substr(dash + 1), r.last);
    if (!ok || r.first < 0 || r.last < r.first)
        throw UsageError("--frames " + text + ": expected FIRST-LAST with 0 <= FIRST <= LAST, e.g. 1-48");
    return r;
}

std::vector<int> parse_frame_list(const std::string& text) {
    const std::string usage = "--frames " + text + ": expected N, A-B or A-BxSTEP items separated by commas, " +
                              "with 0 <= A <= B and STEP >= 1, e.g. 1-48, 1-10x2 or 1,5,9";
    std::vector<int> frames;
    std::vector<bool> seen;
    std::string_view rest(text);
    while (true) {
        const auto comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        const auto x = item.find('x');
        int step = 1;
        if (x != std::string_view::npos && !(parse_int(item.substr(x + 1), step) && step >= 1)) throw UsageError(usage);
        FrameRange r;
        try {
            r = parse_frame_range(std::string(item.substr(0, x)));
        } catch (const UsageError&) {
            throw UsageError(usage);
        }
        for (long long f = r.first; f <= r.last; f += step) {
            if (frames.size() >= max_frames)
                throw UsageError("--frames " + text + ": more than " + std::to_string(max_frames) + " frames");
            if (std::size_t(f) >= seen.size()) seen.resize(std::size_t(f) + 1, false);
            if (!seen[std::size_t(f)]) frames.push_back(int(f));
            seen[std::size_t(f)] = true;
        }
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    return frames;
}

glm::vec4 parse_background(const std::string& text) {
    if (text == "none") return glm::vec4(0.0f);
    const auto fail = [&] {
        return UsageError("--background " + text +
                          ": expected R,G,B or R,G,B,A (each 0..1) or none, e.g. 1,1,1 or 0.2,0.2,0.2,0.5");
    };
    std::vector<std::string> items;
    std::string_view rest(text);
    while (true) {
        const auto comma = rest.find(',');
        items.emplace_back(trim(rest.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    if (items.size() != 3 && items.size() != 4) throw fail();
    glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (!parse_float(items[i], c[int(i)]) || !(c[int(i)] >= 0.0f && c[int(i)] <= 1.0f)) throw fail();
    }
    return c;
}

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::string_view rest(text);
    while (true) {
        const auto comma = rest.find(',');
        const std::string item(trim(rest.substr(0, comma)));
        if (!item.empty() && std::find(items.begin(), items.end(), item) == items.end()) items.push_back(item);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    return items;
}

bool has_frame_pattern(const std::string& path) { return path.find('#') != std::string::npos; }

std::string expand_frame_pattern(const std::string& path, int frame) {
    const std::string number = std::to_string(frame);
    std::string out;
    for (std::size_t i = 0; i < path.size();) {
        if (path[i] != '#') {
            out += path[i++];
            continue;
        }
        std::size_t run = 0;
        while (i + run < path.size() && path[i + run] == '#') ++run;
        if (number.size() < run) out.append(run - number.size(), '0');
        out += number;
        i += run;
    }
    return out;
}

}  // namespace rk::cli
