// The help texts of aerowrench-design: one table of its commands (input, options with their
// defaults, config keys with their meaning and default) gives the usage lines, `--help` and
// `COMMAND --help`.
#pragma once

#include <string>
#include <vector>

namespace aerowrench::optimise {

struct HelpEntry {
  std::string name;  // an option with its value ("--seed N") or a config key ("ipopt.tol")
  std::string text;  // what it means, then its default or "required"
};

struct CommandHelp {
  std::string name, input, summary, description;
  std::vector<HelpEntry> options, config_keys;
};

const std::vector<CommandHelp>& tool_commands();
// The command called `name`, or nullptr.
const CommandHelp* find_command(const std::string& name);
// "aerowrench-design NAME INPUT [OPTION] ..." for every command, one a line.
std::string usage_lines();
// `aerowrench-design --help`: what the tool does, its commands and exit codes.
std::string tool_help(const std::string& version);
// `aerowrench-design COMMAND --help`: the command, its options and its config keys.
std::string command_help(const CommandHelp& command);

}  // namespace aerowrench::optimise
