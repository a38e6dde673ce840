#include "cosim_master.hpp"

#include "aerowrench/fmi2/number_format.hpp"
#include "csv_metadata.hpp"
#include "csv_writer.hpp"
#include "lcm_telemetry.hpp"
#include "output_path.hpp"
#include "progress_bar.hpp"
#include "realtime_pacer.hpp"
#include "ssp_system.hpp"
#include "start_value.hpp"
#include "stepping_scheme.hpp"
#include "table_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace aerowrench::cosim {

using fmi2::append_number;

namespace {

constexpr double kMaxSteps = 9007199254740992.0;  // 2^53

struct Column {
  size_t component;
  Slot slot;
};

const ScalarVariable& variable_of(const Component& c, const std::string& name,
                                  const std::string& what) {
  const ScalarVariable* v = c.instance->model().find(name);
  if (v == nullptr) {
    throw std::invalid_argument(what + ": component '" + c.name + "' has no variable '" + name +
                                "'");
  }
  return *v;
}

}  // namespace

struct CoSimulation::Impl {
  std::function<void(const std::string&)> warn;
  MasterOptions options;
  double start = 0.0, stop = 0.0, step = 0.0;
  long steps = 0;
  Algorithm algorithm = Algorithm::GaussSeidel;
  std::vector<StartValue> start_values;  // SSD bindings, file options, --set (later ones win)
  std::map<std::string, std::shared_ptr<Fmu>> fmus;
  CoupledSystem coupled;
  std::unique_ptr<SteppingScheme> scheme;
  TableInputs table;  // --input-file
  std::vector<Column> columns;
  std::vector<std::string> column_names;
  std::vector<const ScalarVariable*> column_variables;  // for the CSV metadata
  std::vector<const double*> column_values;             // once sealed
  std::vector<double> row;
  long lcm_every = 1;
  std::unique_ptr<CsvWriter> csv;
  std::unique_ptr<LcmTelemetry> lcm;
  RunSummary summary;

  size_t component_index(const std::string& name, const std::string& what) const {
    for (size_t i = 0; i < coupled.components.size(); ++i) {
      if (coupled.components[i].name == name) return i;
    }
    throw std::invalid_argument(what + ": no component named '" + name + "'");
  }

  void load(const SspSystem& system) {
    for (const auto& w : system.warnings) warn(w);
    coupled.components.resize(system.components.size());
    for (size_t i = 0; i < system.components.size(); ++i) {
      const SspComponent& desc = system.components[i];
      const std::string key = std::filesystem::weakly_canonical(desc.source).string();
      // An FMU allowing one instance per process is unzipped and loaded again per instance.
      std::shared_ptr<Fmu> fmu;
      const auto shared = fmus.find(key);
      if (shared != fmus.end() &&
          !shared->second->model().co_simulation.can_be_instantiated_only_once_per_process) {
        fmu = shared->second;
      } else {
        fmu = std::make_shared<Fmu>(desc.source);
        fmus.emplace(key, fmu);
      }
      Component& c = coupled.components[i];
      c.name = desc.name;
      c.instance = std::make_unique<FmuInstance>(fmu, desc.name, LogOptions{options.verbose});
      for (const auto& k : desc.connectors) {
        const ScalarVariable& v = variable_of(c, k.name, "SSD connector");
        const std::string causality = causality_name(v.causality);
        if (k.kind != causality && k.kind != "inout") {
          throw std::invalid_argument("SSD connector " + c.name + "." + k.name + " has kind '" +
                                      k.kind + "' but the FMU variable has causality '" +
                                      causality + "'");
        }
      }
    }
  }

  void resolve_order() {
    coupled.order.clear();
    if (options.order.empty()) {
      for (size_t i = 0; i < coupled.components.size(); ++i) coupled.order.push_back(i);
    } else {
      for (const auto& name : options.order)
        coupled.order.push_back(component_index(name, "--order"));
      std::vector<size_t> sorted = coupled.order;
      std::sort(sorted.begin(), sorted.end());
      if (sorted.size() != coupled.components.size() ||
          std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        throw std::invalid_argument("--order must name every component exactly once");
      }
    }
    for (size_t p = 0; p < coupled.order.size(); ++p)
      coupled.components[coupled.order[p]].position = p;
  }

  void resolve_links(const SspSystem& system) {
    std::map<std::string, size_t> link_into;
    for (const SspConnection& k : system.connections) {
      const std::string label = k.start_element + "." + k.start_connector + " -> " + k.end_element +
                                "." + k.end_connector;
      Link link;
      link.source = component_index(k.start_element, "connection " + label);
      link.target = component_index(k.end_element, "connection " + label);
      Component& src = coupled.components[link.source];
      Component& dst = coupled.components[link.target];
      const ScalarVariable& out = variable_of(src, k.start_connector, "connection " + label);
      const ScalarVariable& in = variable_of(dst, k.end_connector, "connection " + label);
      if (out.causality != Causality::Output) {
        throw std::invalid_argument("connection " + label + ": the start is not an output");
      }
      if (in.causality != Causality::Input) {
        throw std::invalid_argument("connection " + label + ": the end is not an input");
      }
      const auto numeric = [](VarType t) {
        return t == VarType::Integer || t == VarType::Enumeration;
      };
      if (out.type != in.type && !(numeric(out.type) && numeric(in.type))) {
        throw std::invalid_argument("connection " + label + ": types differ (" +
                                    type_name(out.type) + " output, " + type_name(in.type) +
                                    " input)");
      }
      const std::string target_name = k.end_element + "." + k.end_connector;
      if (link_into.count(target_name)) {
        throw std::invalid_argument("input " + target_name + " has more than one connection");
      }
      link.source_slot = observe(src, out);
      link.delay_steps = delay_steps(k.delay_s.value_or(0.0), label);
      link_into[target_name] = coupled.links.size();
      add_input(dst, in, coupled.links.size());
      coupled.links.push_back(link);
    }
    for (const Assignment& d : options.delays) {
      const std::string target_name = d.component + "." + d.variable;
      variable_of(coupled.components[component_index(d.component, "--delay " + target_name)],
                  d.variable, "--delay " + target_name);
      const auto it = link_into.find(target_name);
      if (it == link_into.end()) {
        throw std::invalid_argument("--delay " + target_name +
                                    ": no connection ends at this input");
      }
      double seconds = 0.0;
      try {
        size_t used = 0;
        seconds = std::stod(d.value, &used);
        if (used != d.value.size()) throw std::invalid_argument("");
      } catch (const std::logic_error&) {
        throw std::invalid_argument("--delay " + target_name + ": '" + d.value +
                                    "' is not a number");
      }
      coupled.links[it->second].delay_steps = delay_steps(seconds, "into " + target_name);
    }
  }

  long delay_steps(double seconds, const std::string& label) const {
    if (!std::isfinite(seconds) || seconds < 0.0) {
      throw std::invalid_argument("connection " + label + ": delay must be >= 0 s");
    }
    if (seconds / step > static_cast<double>(steps) + 0.5) {  // more steps than the run has
      std::string message = "connection " + label + ": delay ";
      append_number(message, seconds);
      message += " s is longer than the run (";
      append_number(message, stop - start);
      throw std::invalid_argument(message + " s)");
    }
    const long m = std::lround(seconds / step);
    if (std::fabs(seconds - m * step) > 1e-9 * std::max(seconds, step)) {
      warn("connection " + label + ": delay " + std::to_string(seconds) +
           " s is not a multiple of the step; using " + std::to_string(m) +
           " steps = " + std::to_string(m * step) + " s");
    }
    return m;
  }

  void resolve_columns() {
    auto add = [&](size_t ci, const ScalarVariable& v) {
      const std::string name = coupled.components[ci].name + "." + v.name;
      if (std::find(column_names.begin(), column_names.end(), name) != column_names.end()) return;
      columns.push_back({ci, observe(coupled.components[ci], v)});
      column_names.push_back(name);
      column_variables.push_back(&v);
    };
    auto all_outputs = [&](size_t ci) {
      for (const ScalarVariable& v : coupled.components[ci].instance->model().variables) {
        if (v.causality == Causality::Output && v.type != VarType::String) add(ci, v);
      }
    };
    if (options.outputs.empty()) {
      for (size_t ci = 0; ci < coupled.components.size(); ++ci) all_outputs(ci);
    }
    for (const std::string& spec : options.outputs) {
      const size_t dot = spec.find('.');
      if (dot == std::string::npos) {
        throw std::invalid_argument("--output '" + spec +
                                    "' is not component.variable or component.*");
      }
      const size_t ci = component_index(spec.substr(0, dot), "--output " + spec);
      const std::string var = spec.substr(dot + 1);
      if (var == "*")
        all_outputs(ci);
      else
        add(ci, variable_of(coupled.components[ci], var, "--output"));
    }
    row.assign(columns.size(), 0.0);
  }

  void resolve_time(const SspSystem& system) {
    start = options.start_time.value_or(system.start_time.value_or(0.0));
    if (!options.stop_time && !system.stop_time) {
      throw std::invalid_argument(
          system.single_fmu
              ? "no stop time: give --stop (the FMU's DefaultExperiment has no stopTime)"
              : "no stop time: give --stop or an ssd:DefaultExperiment stopTime");
    }
    stop = options.stop_time.value_or(*system.stop_time);
    if (!options.step_size && !system.step_size && system.single_fmu) {
      throw std::invalid_argument(
          "no communication step: give --step (the FMU's DefaultExperiment has no stepSize)");
    }
    if (!options.step_size && !system.step_size) {
      throw std::invalid_argument(
          std::string("no communication step: give --step or an ssc:Annotation "
                      "type=\"") +
          kAnnotationType + "\" with <Master stepSize=...>");
    }
    step = options.step_size.value_or(*system.step_size);
    if (!(step > 0.0) || !std::isfinite(step)) throw std::invalid_argument("the step must be > 0");
    if (!std::isfinite(start) || !std::isfinite(stop)) {
      throw std::invalid_argument("the start and stop times must be finite");
    }
    if (!(stop >= start)) throw std::invalid_argument("the stop time is before the start time");
    const double n = (stop - start) / step;
    if (!(n <= kMaxSteps)) {
      std::string message = "stop - start = ";
      append_number(message, stop - start);
      message += " s is ";
      append_number(message, n);
      throw std::invalid_argument(message + " steps, more than the 2^53 the master counts exactly");
    }
    steps = std::lround(n);
    if (std::fabs(n - steps) > 1e-9 * std::max(1.0, n)) {
      throw std::invalid_argument("stop - start = " + std::to_string(stop - start) +
                                  " s is not a multiple of the step " + std::to_string(step) +
                                  " s");
    }
    algorithm = options.algorithm.value_or(system.algorithm ? parse_algorithm(*system.algorithm)
                                                            : Algorithm::GaussSeidel);
  }

  void resolve_start_values(const SspSystem& system) {
    for (const SspParameter& p : system.parameters) {
      const size_t ci = component_index(p.component, "parameter binding");
      if (coupled.components[ci].instance->model().find(p.variable) == nullptr) {
        warn("parameter binding " + p.component + "." + p.variable + ": no such variable; ignored");
        continue;
      }
      start_values.push_back(parse_start_value(coupled.components[ci].instance->model(),
                                               p.component, p.variable, p.value,
                                               "parameter binding"));
      start_values.back().component = ci;
    }
    for (const FileSetting& f : options.file_settings) set_everywhere(f);
    for (const Assignment& a : options.overrides) {
      const size_t ci = component_index(a.component, "--set");
      start_values.push_back(parse_start_value(coupled.components[ci].instance->model(),
                                               a.component, a.variable, a.value, "--set"));
      start_values.back().component = ci;
    }
  }

  // A file-parameter option: its variable on every component with a String parameter of that
  // name (before the --set values, which may override it per component).
  void set_everywhere(const FileSetting& f) {
    bool used = false;
    for (size_t ci = 0; ci < coupled.components.size(); ++ci) {
      const ScalarVariable* v = coupled.components[ci].instance->model().find(f.variable);
      if (v == nullptr || v->type != VarType::String || v->causality != Causality::Parameter) {
        continue;
      }
      start_values.push_back(parse_start_value(coupled.components[ci].instance->model(),
                                               coupled.components[ci].name, f.variable, f.path,
                                               f.option));
      start_values.back().component = ci;
      used = true;
    }
    if (!used) {
      throw std::invalid_argument(f.option + ": no component of " + options.system_file.string() +
                                  " has a String parameter '" + f.variable + "'");
    }
  }

  // Observes what the telemetry extensions read (before sealing).
  void observe_extensions() {
    if (!options.lcm_url) return;
    for (const TelemetryOption& t : options.telemetry) {
      t.extension->check(causality_lookup(t.option));
      t.extension->bind(lookup(t.option, false));
    }
  }

  void seal_system() {
    seal(coupled, [&](const Link& link) { return scheme->ring_offset(coupled, link); });
    for (const Column& c : columns) {
      column_values.push_back(coupled.components[c.component].observed.address(c.slot));
    }
  }

  // Refuses outputs that would destroy an input or another output, or that are no regular file.
  void check_outputs(const SspSystem& system) {
    std::vector<std::filesystem::path> inputs{options.system_file};
    for (const SspComponent& c : system.components) inputs.push_back(c.source);
    if (options.input_file) inputs.push_back(*options.input_file);
    check_output_path(options.csv_file, "CSV file", inputs);
    check_output_path(csv_metadata_path(options.csv_file), "CSV metadata file", inputs);
    const auto log = options.lcm_url ? lcm_log_path(*options.lcm_url) : std::nullopt;
    if (!log) return;
    check_output_path(*log, "LCM log", inputs);
    std::error_code no_file;
    if (std::filesystem::equivalent(*log, options.csv_file, no_file) ||
        std::filesystem::absolute(*log).lexically_normal() ==
            std::filesystem::absolute(options.csv_file).lexically_normal()) {
      throw std::invalid_argument("CSV file " + options.csv_file.string() + " is also the LCM log");
    }
  }

  // Messages every lcm_every steps; a rate outside [one per run, one per step] is clamped
  // with a warning that says so.
  void resolve_lcm_rate() {
    const double period_steps = 1.0 / (options.lcm_rate_hz * step);
    std::string rate;
    append_number(rate, options.lcm_rate_hz);
    if (!(period_steps <= static_cast<double>(steps))) {
      lcm_every = steps + 1;
      if (steps > 0) {
        warn("--lcm-rate " + rate +
             " Hz is less than one message per run; only t = start is published");
      }
    } else if (period_steps < 0.5) {
      lcm_every = 1;
      warn("--lcm-rate " + rate + " Hz is above the step rate; publishing every step");
    } else {
      lcm_every = std::max(1L, std::lround(period_steps));
    }
  }

  // The CSVW metadata of the columns: the unit, causality and description of each variable.
  std::vector<CsvColumnInfo> column_infos() const {
    std::vector<CsvColumnInfo> infos{time_column_info()};
    for (size_t i = 0; i < column_names.size(); ++i) {
      const ScalarVariable& v = *column_variables[i];
      CsvColumnInfo& info = infos.emplace_back();
      info.title = column_names[i];
      info.datatype = v.type == VarType::Real      ? "double"
                      : v.type == VarType::Boolean ? "boolean"
                                                   : "integer";
      info.unit = v.unit;
      info.causality = causality_name(v.causality);
      info.description = v.description;
    }
    return infos;
  }

  // The metadata goes first: complete whatever becomes of the run.
  void make_outputs() {
    csv = std::make_unique<CsvWriter>(options.csv_file, column_names);
    write_csv_metadata(options.csv_file, column_infos());
    if (!options.lcm_url) return;
    std::vector<TelemetryGroup> groups(coupled.components.size());
    for (size_t ci = 0; ci < coupled.components.size(); ++ci)
      groups[ci].component = coupled.components[ci].name;
    for (size_t i = 0; i < columns.size(); ++i) {
      TelemetryGroup& g = groups[columns[i].component];
      g.names.push_back(column_names[i].substr(g.component.size() + 1));
      g.columns.push_back(i);
    }
    groups.erase(std::remove_if(groups.begin(), groups.end(),
                                [](const TelemetryGroup& g) { return g.columns.empty(); }),
                 groups.end());
    lcm = std::make_unique<LcmTelemetry>(*options.lcm_url, options.lcm_prefix, std::move(groups));
    resolve_lcm_rate();
    for (const TelemetryOption& t : options.telemetry) t.extension->bind(lookup(t.option, true));
  }

  // For the telemetry extensions: observes a variable and, once sealed, returns the address of
  // its value.
  VariableLookup lookup(const std::string& option, bool sealed) {
    return [this, option, sealed](const std::string& component,
                                  const std::string& name) -> const double* {
      Component& c = coupled.components[component_index(component, option)];
      const ScalarVariable* v = c.instance->model().find(name);
      if (v == nullptr || v->type == VarType::String) return nullptr;
      const Slot slot = observe(c, *v);
      return sealed ? c.observed.address(slot) : nullptr;
    };
  }

  CausalityLookup causality_lookup(const std::string& option) const {
    return [this, option](const std::string& component, const std::string& name) -> std::string {
      const Component& c = coupled.components[component_index(component, option)];
      const ScalarVariable* v = c.instance->model().find(name);
      if (v == nullptr || v->type == VarType::String) return "";
      return causality_name(v->causality);
    };
  }

  void emit_row(long k) {
    for (size_t i = 0; i < column_values.size(); ++i) row[i] = *column_values[i];
    const double t = start + static_cast<double>(k) * step;
    csv->write_row(t, row.data());
    if (lcm && k % lcm_every == 0) {
      lcm->publish(t, row.data());
      for (const TelemetryOption& option : options.telemetry) {
        option.extension->publish(lcm->handle(), options.lcm_prefix, t);
        lcm->published_other();
      }
    }
    summary.last_time = t;
  }

  // The first step's inputs (and a delayed connection's values before t_0) are 0: the sources'
  // observed values are cleared after row 0; each source's first step overwrites them.
  void zero_first_inputs() {
    for (Component& c : coupled.components) {
      std::fill(c.observed.real.begin(), c.observed.real.end(), 0.0);
      std::fill(c.observed.integer.begin(), c.observed.integer.end(), 0.0);
      std::fill(c.observed.boolean.begin(), c.observed.boolean.end(), 0.0);
    }
    for (size_t ci = 0; ci < coupled.components.size(); ++ci) store_outputs(coupled, ci, 0);
  }

  void initialise() {
    for (Component& c : coupled.components) c.instance->setup_experiment(start, stop);
    for (const StartValue& v : start_values)
      apply_start_value(*coupled.components[v.component].instance, v);
    for (Component& c : coupled.components) c.instance->enter_initialization_mode();
    table.apply(start);
    // Propagate the initial outputs through the connections, one pass per component.
    for (Component& c : coupled.components) read_observed(c);
    const size_t passes = options.zero_initial_inputs ? 0 : coupled.components.size();
    for (size_t pass = 0; pass < passes; ++pass) {
      for (const size_t ci : coupled.order) {
        send_current_inputs(coupled.components[ci]);
        read_observed(coupled.components[ci]);
      }
    }
    for (Component& c : coupled.components) c.instance->exit_initialization_mode();
    for (Component& c : coupled.components) read_observed(c);
    for (size_t ci = 0; ci < coupled.components.size(); ++ci) store_outputs(coupled, ci, 0);
  }

  void run(const volatile std::sig_atomic_t* interrupt) {
    try {
      ProgressBar progress(start, stop, options.progress);
      RealtimePacer pacer(options.realtime_factor.value_or(1.0));
      initialise();
      pacer.start();
      emit_row(0);
      if (options.zero_initial_inputs) zero_first_inputs();
      for (long k = 0; k < steps; ++k) {
        if (interrupt && *interrupt) {
          summary.interrupted = true;
          break;
        }
        table.apply(start + static_cast<double>(k) * step);
        scheme->step(coupled, k, start + static_cast<double>(k) * step, step);
        summary.steps_done = k + 1;
        if (options.realtime_factor) pacer.wait_for(static_cast<double>(k + 1) * step, interrupt);
        emit_row(k + 1);
        progress.update(start + static_cast<double>(k + 1) * step);
      }
      for (Component& c : coupled.components) c.instance->terminate();
      close_outputs();
    } catch (...) {
      close_outputs_after_failure();
      throw;
    }
  }

  // Throws when an output did not reach its file whole.
  void close_outputs() {
    csv->close();
    summary.last_time = csv->last_time_on_disk().value_or(start);
    if (lcm) lcm->close();
  }

  // While another error propagates: an output that fails too is a warning.
  void close_outputs_after_failure() {
    const auto closing = [this](auto& output) {
      try {
        output.close();
      } catch (const std::exception& e) {
        warn(e.what());
      }
    };
    closing(*csv);
    summary.last_time = csv->last_time_on_disk().value_or(start);
    if (lcm) closing(*lcm);
  }
};

CoSimulation::CoSimulation(const MasterOptions& options,
                           std::function<void(const std::string&)> warn)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.warn = std::move(warn);
  s.options = options;
  const LoadedSystem loaded = load_system(options.system_file);
  s.resolve_time(loaded.system);
  s.load(loaded.system);
  s.resolve_start_values(loaded.system);
  s.resolve_order();
  s.resolve_links(loaded.system);
  if (options.input_file) s.table = TableInputs(read_input_table(*options.input_file), s.coupled);
  s.resolve_columns();
  s.observe_extensions();
  s.scheme = make_stepping_scheme(s.algorithm);
  s.seal_system();
  s.check_outputs(loaded.system);
  s.make_outputs();
}

CoSimulation::~CoSimulation() = default;

void CoSimulation::run(const volatile std::sig_atomic_t* interrupt) { impl_->run(interrupt); }
const std::vector<std::string>& CoSimulation::columns() const { return impl_->column_names; }
const RunSummary& CoSimulation::summary() const { return impl_->summary; }
double CoSimulation::start_time() const { return impl_->start; }
double CoSimulation::stop_time() const { return impl_->stop; }
double CoSimulation::step_size() const { return impl_->step; }
long CoSimulation::step_count() const { return impl_->steps; }
Algorithm CoSimulation::algorithm() const { return impl_->algorithm; }

}  // namespace aerowrench::cosim
