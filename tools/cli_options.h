// Parsing the values of the command line's flags, each with an error message that says what
// was expected (a UsageError naming the flag).
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <utility>
#include <vector>

namespace rk::cli {

// The whole of `s` as a finite float: any decimal or hexadecimal float strtof reads, subnormals
// such as 1e-45 included (std::stof throws for them); false for anything else or an overflow.
bool parse_float(const std::string& s, float& out);

// A number as a message shows it: %g, "0.1" rather than "0.100000".
std::string format_number(double v);

// --size WIDTHxHEIGHT, each 1..max_image_size (16384, llvmpipe's GL_MAX_RENDERBUFFER_SIZE).
std::pair<int, int> parse_size(const std::string& text);

// --eye / --target / --up: "x,y,z", three finite numbers.
glm::vec3 parse_vec3(const std::string& flag, const std::string& text);

// --frames A-B (or a single frame N): 0 ≤ A ≤ B.
struct FrameRange {
    int first = 0, last = 0;
    int count() const { return last - first + 1; }
};
FrameRange parse_frame_range(const std::string& text);

// --frames as other renderers take it: comma-separated items, each N, A-B or A-BxSTEP
// ("1-10x2" = 1, 3, 5, 7, 9; "1,5,9"; "1-3,10"), in the order given, duplicates dropped.
// At most max_frames frames.
inline constexpr std::size_t max_frames = 1000000;
std::vector<int> parse_frame_list(const std::string& text);

// --background R,G,B[,A] (display-referred, 0..1 each; A default 1) or "none" (transparent: 0,0,0,0).
glm::vec4 parse_background(const std::string& text);

// --aov depth,normal, bench --only W1,W4: the comma-separated names, trimmed, without empty ones or duplicates.
std::vector<std::string> split_list(const std::string& text);

// Output patterns of sequences: every run of '#' in the file name is replaced by the frame
// number, zero-padded to the run's length ("out/frame_####.png", 7 → "out/frame_0007.png";
// longer numbers are not cut).
bool has_frame_pattern(const std::string& path);
std::string expand_frame_pattern(const std::string& path, int frame);

}  // namespace rk::cli
