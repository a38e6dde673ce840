// aerowrench-monolithic: runs a DronePlant + DroneController system (pk_contact) through the
// FMUs' own models in one process, without FMI: the reference loop of scripts/bench.
#include "csv_writer.hpp"
#include "monolithic_loop.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

namespace {

const char* const kUsage =
    "usage: aerowrench-monolithic SYSTEM.ssp|SYSTEM.ssd [options]\n"
    "  -o, --output-file FILE   CSV results, the master's format (default results.csv)\n"
    "  --no-csv                 write no CSV (pure timing)\n"
    "  --output comp.var|comp.* CSV column(s) (repeatable, comma lists; default: every output)\n"
    "  --stop T                 stop time [s] (default: the SSD's DefaultExperiment)\n"
    "  --time                   print the wall time of the run to stderr\n";

struct Options {
  aerowrench::bench::LoopOptions loop;
  std::string csv_file = "results.csv";
  bool csv = true;
  bool time = false;
};

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" || a == "--output-file")
      o.csv_file = value(i);
    else if (a == "--no-csv")
      o.csv = false;
    else if (a == "--time")
      o.time = true;
    else if (a == "--stop") {
      const std::string text = value(i);
      size_t used = 0;
      try {
        o.loop.stop_time = std::stod(text, &used);
      } catch (const std::logic_error&) {
        used = 0;
      }
      if (used == 0 || used != text.size())
        throw std::invalid_argument("--stop '" + text + "' is not a number");
    } else if (a == "--output") {
      std::stringstream list(value(i));
      for (std::string item; std::getline(list, item, ',');) {
        if (!item.empty()) o.loop.outputs.push_back(item);
      }
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option " + a);
    } else if (o.loop.system_file.empty()) {
      o.loop.system_file = a;
    } else {
      throw std::invalid_argument("more than one system file: " + a);
    }
  }
  if (o.loop.system_file.empty()) throw std::invalid_argument("no system file");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") {
      std::cout << kUsage;
      return 0;
    }
  }
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "aerowrench-monolithic: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    aerowrench::bench::MonolithicLoop loop(options.loop);
    const auto start = std::chrono::steady_clock::now();
    if (options.csv) {
      aerowrench::cosim::CsvWriter csv(options.csv_file, loop.column_names());
      loop.run([&csv](double t, const double* values) { csv.write_row(t, values); });
      csv.close();  // a failed last flush or close is an error, not a short file
    } else {
      loop.run(nullptr);
    }
    if (options.time) {
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
      std::fprintf(stderr, "aerowrench-monolithic: %ld steps in %.6f s\n", loop.step_count(),
                   wall.count());
    }
  } catch (const std::exception& e) {
    std::cerr << "aerowrench-monolithic: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
