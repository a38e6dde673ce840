// Running a CLI11 parser the way the master's tools do: an unknown option is refused with the
// nearest known one (aerowrench/cli/did_you_mean.hpp) before CLI11 reads anything, and every
// error is a std::invalid_argument naming the option.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace aerowrench::cosim {

// Parses `args` (argv without argv[0]) with `app`. Throws std::invalid_argument: "unknown
// option --sett (did you mean --set?)", "--set needs a value" for an option that takes a value
// given last, else CLI11's message. The value of an option that takes one may start with '-';
// "--name=" gives it the empty value.
void parse_arguments(CLI::App& app, std::vector<std::string> args);

}  // namespace aerowrench::cosim
