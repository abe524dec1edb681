// Unknown flags and commands, reported before anything else (a missing required flag would
// otherwise hide the typo that caused it), with the closest valid name as a suggestion.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rk::cli {

// The edit distance of Damerau (insertions, deletions, substitutions and swaps of neighbours,
// each costing 1) between a and b.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `name` if it is close enough to be a typo (distance ≤ 2, and less
// than the name's length), else nothing.
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates);

// The first argument of argv[1..] that is neither a flag of the command it belongs to nor a
// value of one, as the one-line message "rasterkit render: unknown flag --ot (did you mean
// --out?)", or nothing. Also an unknown command ("rasterkit: unknown command 'rendr' (did you
// mean render? commands: ...)").
std::optional<std::string> find_unknown_argument(const CLI::App& app, int argc, const char* const* argv);

}  // namespace rk::cli
