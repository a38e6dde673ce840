#include "aerowrench/cli/did_you_mean.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace aerowrench::cli {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // d[i][j]: distance of a[0, i) and b[0, j); three rows suffice for the swap rule.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
  for (std::size_t j = 0; j <= n; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[n];
}

std::string closest(std::string_view given, const std::vector<std::string>& candidates) {
  const std::size_t limit = given.size() / 3;
  std::string best;
  std::size_t best_distance = limit + 1;
  if (limit == 0) return best;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(given, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string unknown(const std::string& what, const std::string& given,
                    const std::vector<std::string>& candidates) {
  const std::string nearest = closest(given, candidates);
  return what + " " + given + (nearest.empty() ? "" : " (did you mean " + nearest + "?)");
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  for (const CLI::App* command : app.get_subcommands({})) {
    for (std::string& name : option_names(*command)) names.push_back(std::move(name));
  }
  return names;
}

bool is_option(std::string_view arg) {
  return arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) &&
         arg[1] != '.';
}

void refuse_unknown_options(const CLI::App& app, int argc, const char* const* argv) {
  const std::vector<std::string> known = option_names(app);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") return;
    if (!is_option(arg)) continue;
    // "--name=value", or "-xVALUE" (a short option with its value attached).
    const std::string name = arg[1] == '-' ? arg.substr(0, arg.find('=')) : arg.substr(0, 2);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw std::invalid_argument(unknown("unknown option", name, known));
    }
  }
}

}  // namespace aerowrench::cli
