// aerowrench-lcm2csv: turns an LCM log of aerowrench.signals_t messages back into the CSV
// aerowrench-cosim writes (lcm_log_reader.hpp).
// usage: aerowrench-lcm2csv LOG [-o OUT.csv] [--prefix AEROWRENCH_] | --version
// Events of other LCM types on <prefix>* channels (e.g. a telemetry plug-in's message) and
// events on other channels are skipped; how many per channel is printed. A file that is not
// an LCM log is refused. On a bad event the rows read before it (if any) are still written,
// and the exit status is 2.
#include "aerowrench_version.hpp"
#include "command_line.hpp"
#include "csv_metadata.hpp"
#include "lcm_log_reader.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

const char kUsage[] =
    "usage: aerowrench-lcm2csv LOG [-o OUT.csv] [--prefix AEROWRENCH_]\n"
    "  LOG            an LCM log (aerowrench-cosim --lcm file://LOG?mode=w, lcm-logger)\n"
    "  -o OUT.csv     the CSV (default: standard output) and its CSVW metadata\n"
    "                 OUT.csv-metadata.json (column titles, time in s)\n"
    "  --prefix P     channel prefix of the aerowrench.signals_t messages\n"
    "  --version      print the version and exit\n"
    "  -h, --help     print this help and exit\n"
    "Events of other types or on other channels are skipped, counted per channel.";

struct Arguments {
  std::string log_path, out_path = "-", prefix = "AEROWRENCH_";
};

int fail(const std::string& message) {
  std::fprintf(stderr, "aerowrench-lcm2csv: %s\n", message.c_str());
  return 2;
}

// The arguments, or std::nullopt after printing the usage or the version; throws
// std::invalid_argument for a bad command line.
std::optional<Arguments> parse(int argc, char** argv) {
  Arguments a;
  bool help = false, version = false;
  std::vector<std::string> logs;
  CLI::App app("aerowrench-lcm2csv");
  app.set_help_flag();  // kUsage is the help
  app.add_flag("-h,--help", help);
  app.add_flag("--version", version);
  app.add_option("-o", a.out_path)->take_last();
  app.add_option("--prefix", a.prefix)->take_last();
  app.add_option("LOG", logs);
  aerowrench::cosim::parse_arguments(app, {argv + 1, argv + argc});
  if (help) {
    std::puts(kUsage);
  } else if (version) {
    std::printf("aerowrench-lcm2csv %s\n", aerowrench::cosim::kAerowrenchVersion);
  } else if (logs.empty()) {
    throw std::invalid_argument("no log file given");
  } else if (logs.size() > 1) {
    throw std::invalid_argument("unexpected argument " + logs[1]);
  } else {
    a.log_path = logs.front();
    return a;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<Arguments> arguments;
  try {
    arguments = parse(argc, argv);
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  if (!arguments) return 0;
  const auto& [log_path, out_path, prefix] = *arguments;

  aerowrench::cosim::SignalTable table;
  std::string read_error;
  try {
    aerowrench::cosim::read_signals_log(log_path, prefix, table);
  } catch (const std::runtime_error& e) {
    read_error = e.what();
  }
  if (!read_error.empty() && table.rows.empty()) return fail(read_error);
  std::FILE* out = out_path == "-" ? stdout : std::fopen(out_path.c_str(), "w");
  if (out == nullptr) return fail("cannot write " + out_path);
  const std::string text = aerowrench::cosim::signals_csv(table);
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const bool closed = out == stdout ? std::fflush(out) == 0 : std::fclose(out) == 0;
  if (!written || !closed) return fail("cannot write " + out_path);
  if (out_path != "-") {
    // The log holds names and values only: the metadata gives the titles and time's unit.
    std::vector<aerowrench::cosim::CsvColumnInfo> columns{aerowrench::cosim::time_column_info()};
    for (const std::string& name : table.columns) columns.emplace_back().title = name;
    try {
      aerowrench::cosim::write_csv_metadata(out_path, columns);
    } catch (const std::runtime_error& e) {
      return fail(e.what());
    }
  }
  if (table.skipped_bytes > 0) {
    std::fprintf(stderr, "aerowrench-lcm2csv: %ju bytes outside LCM events skipped\n",
                 table.skipped_bytes);
  }
  for (const auto& [channel, count] : table.skipped_on) {
    std::fprintf(stderr,
                 "aerowrench-lcm2csv: skipped %ld events on %s (not aerowrench.signals_t)\n", count,
                 channel.c_str());
  }
  for (const auto& [channel, count] : table.outside) {
    std::fprintf(stderr, "aerowrench-lcm2csv: skipped %ld events on %s (not under the prefix %s)\n",
                 count, channel.c_str(), prefix.c_str());
  }
  std::fprintf(stderr, "aerowrench-lcm2csv: %ld messages, %zu rows, %zu columns\n", table.messages,
               table.rows.size(), table.columns.size());
  if (!read_error.empty()) return fail(read_error + " (the rows before it were written)");
  return 0;
}
