// Did-you-mean suggestions for a CLI11 command line: an unknown option or command is refused
// naming the nearest known one.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace aerowrench::cli {

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// adjacent characters, each one edit.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest `given`, if it is at most |given| / 3 edits away (rounded down; the
// first of equally near ones); else empty. A name of one or two characters gets none.
std::string closest(std::string_view given, const std::vector<std::string>& candidates);

// "<what> <given>", then " (did you mean <nearest>?)" when closest() finds one.
std::string unknown(const std::string& what, const std::string& given,
                    const std::vector<std::string>& candidates);

// Every option name of `app` and of its subcommands, with its dashes ("--set", "-o").
std::vector<std::string> option_names(const CLI::App& app);

// Whether `arg` is an option ("-h", "--seed", "--seed=3"): a '-', then neither a digit nor '.'
// (a negative number is a value).
bool is_option(std::string_view arg);

// Throws std::invalid_argument(unknown("unknown option", ...)) for the first argument before
// "--" that is_option() whose name ("--name" up to any '=', or
// the first two characters of "-xVALUE") is not one of option_names(app). Run before app.parse(), so a mistyped option is not read as a value.
void refuse_unknown_options(const CLI::App& app, int argc, const char* const* argv);

}  // namespace aerowrench::cli
