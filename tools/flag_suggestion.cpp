#include "tools/flag_suggestion.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace rk::cli {

namespace {

// An argument as a message may show it: control characters (a newline would break the
// one-line contract; found by fuzz_cli) become '?'.
std::string printable(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return s;
}

bool looks_like_flag(const std::string& t) {
    if (t.size() < 2 || t[0] != '-') return false;
    if (t[1] == '-') return true;
    return std::isalpha(static_cast<unsigned char>(t[1])) != 0;  // "-o"; "-1,2,3" is a value
}

// The option of `cmd` called `name` ("--out" or "-o"), or null.
const CLI::Option* find_option(const CLI::App& cmd, const std::string& name) {
    for (const CLI::Option* opt : cmd.get_options()) {
        const auto& names = name.starts_with("--") ? opt->get_lnames() : opt->get_snames();
        const std::string bare = name.substr(name.starts_with("--") ? 2 : 1);
        if (std::find(names.begin(), names.end(), bare) != names.end()) return opt;
    }
    return nullptr;
}

std::vector<std::string> long_flags(const CLI::App& cmd) {
    std::vector<std::string> flags;
    for (const CLI::Option* opt : cmd.get_options())
        for (const std::string& n : opt->get_lnames()) flags.push_back("--" + n);
    return flags;
}

std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) {
    const std::optional<std::string> best = closest_name(name, candidates);
    return best ? " (did you mean " + *best + "?)" : "";
}

// Checks argv[i..] as flags of `cmd`; `i` ends at the first token that is not a flag or value.
std::optional<std::string> check_flags(const CLI::App& cmd, int& i, int argc, const char* const* argv) {
    for (; i < argc; ++i) {
        const std::string token = argv[i];
        if (token == "--") return std::nullopt;  // the rest is positional
        if (!looks_like_flag(token)) return std::nullopt;
        const bool is_long = token.starts_with("--");
        const std::size_t eq = token.find('=');
        // "-ofile" is -o with the value "file"; "--out=file" is --out with "file".
        const std::string name = is_long ? token.substr(0, eq) : token.substr(0, 2);
        const CLI::Option* opt = find_option(cmd, name);
        if (!opt) {
            return "unknown flag " + printable(name) + suggestion(name, long_flags(cmd));
        }
        const bool value_attached = is_long ? eq != std::string::npos : token.size() > 2;
        if (opt->get_type_size_max() == 0 || value_attached) continue;  // a flag, or --x=value
        if (opt->get_expected_max() <= 1) {
            ++i;  // exactly one value, whatever it looks like ("--eye -1,2,3")
            continue;
        }
        while (i + 1 < argc && !looks_like_flag(argv[i + 1])) ++i;  // a list of values
    }
    return std::nullopt;
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
    // d[i][j]: distance of a's first i and b's first j characters (optimal string alignment).
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_distance = 3;  // a typo is at most 2 edits away
    // The leading dashes are not part of the word a user mistyped.
    const auto word = [](const std::string& s) { return s.substr(s.find_first_not_of('-') == std::string::npos ? s.size() : s.find_first_not_of('-')); };
    const std::string w = word(name);
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(w, word(c));
        if (d < best_distance && d < w.size()) {
            best = c;
            best_distance = d;
        }
    }
    return best;
}

std::optional<std::string> find_unknown_argument(const CLI::App& app, int argc, const char* const* argv) {
    int i = 1;
    if (auto bad = check_flags(app, i, argc, argv)) return "rasterkit: " + *bad;
    if (i >= argc) return std::nullopt;
    const std::string command = argv[i];
    const std::vector<const CLI::App*> subs = app.get_subcommands([](const CLI::App*) { return true; });
    const auto it = std::find_if(subs.begin(), subs.end(), [&](const CLI::App* s) { return s->get_name() == command; });
    if (it == subs.end()) {
        std::vector<std::string> names;
        for (const CLI::App* s : subs) names.push_back(s->get_name());
        const std::optional<std::string> best = closest_name(command, names);
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        return "rasterkit: unknown command '" + printable(command) + "' (" + (best ? "did you mean " + *best + "? " : "") +
               "commands: " + list + ")";
    }
    ++i;
    // Flags and values, then positionals (info FILE), which may be followed by more flags.
    while (i < argc) {
        if (auto bad = check_flags(**it, i, argc, argv)) {
            return "rasterkit " + command + ": " + *bad;
        }
        if (i < argc && std::string(argv[i]) == "--") break;
        ++i;  // a positional argument: CLI11 checks how many the command takes
    }
    return std::nullopt;
}

}  // namespace rk::cli
