// The multirotor design: rotors, mass, inertia (ARCHITECTURE.md "The design file").
// Body frame at the centre of mass, z up, SI units.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench {

// The FMUs expose 12 rotor channels; a design may use 1..12 of them.
constexpr int kMaxRotors = 12;

// Thrown for every unreadable or invalid design; the message names the file and the key.
class DesignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Rotor {
  Eigen::Vector3d position_B_m =
      Eigen::Vector3d::Zero();  // r_i (Park & Kim eq. 4), d_i (Tognon eq. 3)
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitZ();  // unit thrust direction v_i
  int spin = 1;  // sigma_i / c_i: -1 when the propeller's angular velocity points along v_i
  double drag_ratio_m = 0.0;  // k_i = c_d / c_f: drag torque per newton of thrust
  double thrust_min_N = 0.0;
  double thrust_max_N = 0.0;
  double thrust_coefficient = 0.0;  // c_f in T = c_f * omega^2, omega in rad/s
  std::string extra_json = "{}";    // keys this version does not know, kept on round trip
};

struct Design {
  std::string name;
  double mass_kg = 0.0;
  double gravity_mps2 = 9.81;
  Eigen::Matrix3d inertia_B_kgm2 = Eigen::Matrix3d::Identity();
  std::vector<Rotor> rotors;
  Eigen::VectorXd hover_thrust_N;      // empty when the file has none
  std::string provenance_json = "{}";  // a JSON object: how the design was made
  std::string analysis_json = "{}";    // a JSON object: cond F, margins, efficiencies
  std::string extra_json = "{}";       // unknown top-level keys, kept on round trip

  int rotor_count() const { return static_cast<int>(rotors.size()); }
  Eigen::VectorXd thrust_min_N() const;
  Eigen::VectorXd thrust_max_N() const;
  // The wrench gravity asks for at hover with R_WB = I: [0, 0, m g, 0, 0, 0] (Park & Kim eq. 15).
  Eigen::Matrix<double, 6, 1> hover_wrench_B() const;
};

// Parses the JSON text of a design; `source` (a file name) is used in error messages.
Design parse_design(const std::string& json_text, const std::string& source);
// The text of a design file; throws DesignError naming the file when it cannot be read, is
// not a regular file or is larger than 16 MiB.
std::string read_design_text(const std::string& path);
// Reads and validates a design file: parse_design(read_design_text(path), path).
Design read_design(const std::string& path);
// Serialises to the schema "aerowrench-design/1" (pretty-printed, unknown keys included).
std::string design_to_json(const Design& design);
// Writes by write_output_file (output_file.hpp): temporary file, then rename; refuses a device, a
// FIFO, a folder or one of `inputs` as `path`. Throws OutputError naming `path`.
void write_design(const Design& design, const std::string& path,
                  const std::vector<std::string>& inputs = {});
// Throws DesignError naming `source` and the offending key when the design breaks a rule
// of ARCHITECTURE.md: 1..12 rotors, unit-normalisable directions, spin +-1, 0 <= thrust_min <
// thrust_max, symmetric positive definite inertia, finite numbers, positive mass and gravity.
void validate_design(const Design& design, const std::string& source);

}  // namespace aerowrench
