#include "command_line.hpp"

#include "aerowrench/cli/did_you_mean.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aerowrench::cosim {
namespace {

// Whether `arg` is the name of an option of `app` that takes a value ("--set", "-o"; not
// "--set=x" or "-ox", which carry theirs).
bool takes_value(const CLI::App& app, const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  const CLI::Option* option = app.get_option_no_throw(arg);
  return option != nullptr && option->nonpositional() && option->get_items_expected_min() > 0;
}

// `args` with "--name=" of an option that takes a value as "--name", "" (the empty value): of
// "--name=" CLI11 would take the next argument as the value.
std::vector<std::string> with_empty_values(const CLI::App& app, std::vector<std::string> args) {
  for (size_t i = 0; i < args.size() && args[i] != "--"; ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg.find('=') + 1 != arg.size()) continue;
    if (!takes_value(app, arg.substr(0, arg.size() - 1))) continue;
    args[i].pop_back();
    args.insert(args.begin() + static_cast<std::ptrdiff_t>(++i), std::string());
  }
  return args;
}

// argv[0], then `args` but the values of the options that take one: what
// refuse_unknown_options() is to check.
std::vector<const char*> option_words(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<const char*> words{"-"};
  for (size_t i = 0; i < args.size(); ++i) {
    words.push_back(args[i].c_str());
    if (args[i] == "--") break;
    if (!takes_value(app, args[i])) continue;
    if (i + 1 == args.size()) throw std::invalid_argument(args[i] + " needs a value");
    ++i;
  }
  return words;
}

}  // namespace

void parse_arguments(CLI::App& app, std::vector<std::string> given) {
  std::vector<std::string> args = with_empty_values(app, std::move(given));
  const std::vector<const char*> words = option_words(app, args);
  cli::refuse_unknown_options(app, static_cast<int>(words.size()), words.data());
  std::reverse(args.begin(), args.end());  // as App::parse takes them
  try {
    app.parse(args);
  } catch (const CLI::ExtrasError&) {
    // An unknown short option bundled after a known one ("-vx").
    throw std::invalid_argument(
        cli::unknown("unknown option", app.remaining().front(), cli::option_names(app)));
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace aerowrench::cosim
