// An SSP 1.0 system (SystemStructure.ssd, bare or inside an .ssp archive): components,
// connections, parameter bindings (inline ssv:ParameterSet or an .ssv source) and the
// DefaultExperiment. aerowrench-specific settings travel in ssc:Annotation elements of
// type "org.aerowrench.cosim" (step size, algorithm, per-connection delay).
#pragma once

#include "temp_dir.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aerowrench::cosim {

inline constexpr const char* kAnnotationType = "org.aerowrench.cosim";
// Largest .ssd / .ssv file read; a ParameterBinding source must also be a regular file.
inline constexpr std::uintmax_t kMaxTextBytes = std::uintmax_t{64} << 20;

struct SspConnector {
  std::string name;
  std::string kind;  // input, output, parameter, calculatedParameter, inout
};

struct SspComponent {
  std::string name;
  std::filesystem::path source;  // resolved against the SSD's folder
  std::vector<SspConnector> connectors;
};

struct SspConnection {
  std::string start_element, start_connector;  // source (an output)
  std::string end_element, end_connector;      // destination (an input)
  std::optional<double> delay_s;               // <aw:Connection delay="..."/>
};

// One parameter value, already resolved to a component; `type` is the ssv element name.
struct SspParameter {
  std::string component;
  std::string variable;
  std::string type;  // Real, Integer, Boolean, String, Enumeration
  std::string value;
};

struct SspSystem {
  std::string name;
  std::vector<SspComponent> components;
  std::vector<SspConnection> connections;
  // In order of increasing precedence: component-level bindings, then system-level ones
  // (SSP 1.0: bindings at a higher level win; later bindings at one level win).
  std::vector<SspParameter> parameters;
  std::vector<std::string> warnings;            // names that matched no component
  std::optional<double> start_time, stop_time;  // ssd:DefaultExperiment
  std::optional<double> step_size;              // <aw:Master stepSize="..."/>
  std::optional<std::string> algorithm;         // <aw:Master algorithm="jacobi|gauss-seidel"/>
  bool single_fmu = false;  // an .fmu run on its own: the times are its DefaultExperiment's
};

// The system plus, for an .ssp archive, the folder it was unzipped into (removed with it).
struct LoadedSystem {
  std::unique_ptr<TempDir> unzipped;
  SspSystem system;
};

// Loads an .ssp (zip with SystemStructure.ssd at its root), a bare .ssd, or an .fmu as a
// system of that one FMU (single_fmu_system.hpp). Throws
// std::runtime_error naming the file and the cause; unsupported SSP features (nested
// systems, connections to system connectors, parameter mappings, non-FMU components) are
// reported as errors rather than ignored. Numbers must be finite.
LoadedSystem load_system(const std::filesystem::path& file);
SspSystem parse_ssd(const std::string& xml_text, const std::filesystem::path& ssd_folder,
                    const std::string& origin);

}  // namespace aerowrench::cosim
