// aerowrench-lcm2csv: turns an LCM log of aerowrench.signals_t messages back into the CSV
// aerowrench-cosim writes: `time,<component>.<name>,...`, one row per simulation time.
// usage: aerowrench-lcm2csv LOG [-o OUT.csv] [--prefix AEROWRENCH_]
// The <prefix>DRONE_STATE channel (aerowrench.drone_state_t) is skipped: its values are
// also in the per-component messages when the columns include them.
#include "aerowrench_signals_t.h"
#include "number_format.hpp"

#include <lcm/eventlog.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct Row {
  double time = 0.0;
  std::map<size_t, double> values;  // column -> value
};

int fail(const std::string& message) {
  std::fprintf(stderr, "aerowrench-lcm2csv: %s\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using aerowrench::cosim::append_number;
  std::string log_path, out_path = "-", prefix = "AEROWRENCH_";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "-o" || arg == "--prefix") && i + 1 >= argc) return fail(arg + " needs a value");
    if (arg == "-o") out_path = argv[++i];
    else if (arg == "--prefix") prefix = argv[++i];
    else if (arg == "-h" || arg == "--help") {
      std::puts("usage: aerowrench-lcm2csv LOG [-o OUT.csv] [--prefix AEROWRENCH_]");
      return 0;
    } else if (log_path.empty()) log_path = arg;
    else return fail("unexpected argument " + arg);
  }
  if (log_path.empty()) return fail("no log file given");
  lcm_eventlog_t* log = lcm_eventlog_create(log_path.c_str(), "r");
  if (log == nullptr) return fail("cannot open LCM log " + log_path);

  std::vector<std::string> names;
  std::map<std::string, size_t> column_of;
  std::vector<Row> rows;
  long decoded = 0;
  for (lcm_eventlog_event_t* event; (event = lcm_eventlog_read_next_event(log)) != nullptr;
       lcm_eventlog_free_event(event)) {
    if (std::strncmp(event->channel, prefix.c_str(), prefix.size()) != 0) continue;
    if (event->channel + prefix.size() == std::string("DRONE_STATE")) continue;
    aerowrench_signals_t msg;
    if (aerowrench_signals_t_decode(event->data, 0, event->datalen, &msg) < 0) {
      std::fprintf(stderr, "aerowrench-lcm2csv: event %lld on %s is not an aerowrench.signals_t; skipped\n",
                   static_cast<long long>(event->eventnum), event->channel);
      continue;
    }
    if (rows.empty() || rows.back().time != msg.sim_time_s) rows.push_back({msg.sim_time_s, {}});
    for (int32_t i = 0; i < msg.num_signals; ++i) {
      const std::string name = std::string(msg.component) + "." + msg.name[i];
      auto [it, added] = column_of.emplace(name, names.size());
      if (added) names.push_back(name);
      rows.back().values[it->second] = msg.value[i];
    }
    aerowrench_signals_t_decode_cleanup(&msg);
    ++decoded;
  }
  lcm_eventlog_destroy(log);

  std::FILE* out = out_path == "-" ? stdout : std::fopen(out_path.c_str(), "w");
  if (out == nullptr) return fail("cannot write " + out_path);
  std::string text = "time";
  for (const auto& n : names) text += "," + n;
  text += '\n';
  for (const Row& r : rows) {
    append_number(text, r.time);
    for (size_t c = 0; c < names.size(); ++c) {
      text += ',';
      if (const auto it = r.values.find(c); it != r.values.end()) append_number(text, it->second);
    }
    text += '\n';
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  if (out != stdout) std::fclose(out);
  if (!written) return fail("cannot write " + out_path);
  std::fprintf(stderr, "aerowrench-lcm2csv: %ld messages, %zu rows, %zu columns\n", decoded,
               rows.size(), names.size());
  return 0;
}
