// Reading and writing the design file (ARCHITECTURE.md "The design file").
#include "aerowrench/design/design.hpp"

#include "aerowrench/design/json_text.hpp"
#include "aerowrench/design/output_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

namespace aerowrench {
namespace {

using nlohmann::json;
constexpr const char* kSchema = "aerowrench-design/1";

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw DesignError(source + ": " + key + ": " + what);
}

const json& require(const json& object, const char* key, const std::string& source,
                    const std::string& path) {
  auto it = object.find(key);
  if (it == object.end()) fail(source, path + key, "missing key");
  return *it;
}

double number(const json& value, const std::string& source, const std::string& key) {
  if (!value.is_number()) fail(source, key, "must be a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(source, key, "must be finite");
  return x;
}

Eigen::Vector3d vector3(const json& value, const std::string& source, const std::string& key) {
  if (!value.is_array() || value.size() != 3) fail(source, key, "must be an array of 3 numbers");
  return {number(value[0], source, key + "[0]"), number(value[1], source, key + "[1]"),
          number(value[2], source, key + "[2]")};
}

Eigen::Matrix3d matrix3(const json& value, const std::string& source, const std::string& key) {
  if (!value.is_array() || value.size() != 3) fail(source, key, "must be a 3x3 array of numbers");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    m.row(r) = vector3(value[r], source, key + "[" + std::to_string(r) + "]");
  return m;
}

// Keeps the keys a reader does not know, as a JSON object text.
std::string unknown_keys(const json& object, const std::set<std::string>& known) {
  json extra = json::object();
  for (auto it = object.begin(); it != object.end(); ++it)
    if (!known.count(it.key())) extra[it.key()] = it.value();
  return extra.dump();
}

Rotor parse_rotor(const json& value, const std::string& source, const std::string& path) {
  if (!value.is_object()) fail(source, path, "must be an object");
  Rotor rotor;
  rotor.position_B_m =
      vector3(require(value, "position", source, path + "."), source, path + ".position");
  const Eigen::Vector3d direction =
      vector3(require(value, "direction", source, path + "."), source, path + ".direction");
  if (!(direction.norm() > 1e-12)) fail(source, path + ".direction", "has zero length");
  // Printed directions are normalised; a vector already unit to rounding is kept bit for bit.
  const double length = direction.norm();
  rotor.direction_B =
      std::abs(length - 1.0) <= 1e-14 ? direction : Eigen::Vector3d(direction / length);
  const json& spin = require(value, "spin", source, path + ".");
  if (!spin.is_number_integer()) fail(source, path + ".spin", "must be the integer -1 or +1");
  rotor.spin = spin.get<int>();
  rotor.drag_ratio_m =
      number(require(value, "drag_ratio", source, path + "."), source, path + ".drag_ratio");
  rotor.thrust_min_N =
      number(require(value, "thrust_min", source, path + "."), source, path + ".thrust_min");
  rotor.thrust_max_N =
      number(require(value, "thrust_max", source, path + "."), source, path + ".thrust_max");
  rotor.thrust_coefficient = number(require(value, "thrust_coefficient", source, path + "."),
                                    source, path + ".thrust_coefficient");
  rotor.extra_json = unknown_keys(value, {"position", "direction", "spin", "drag_ratio",
                                          "thrust_min", "thrust_max", "thrust_coefficient"});
  return rotor;
}

json object_or_empty(const std::string& text) {
  json value = json::parse(text);
  return value.is_object() ? value : json::object();
}

json to_array(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

Eigen::VectorXd Design::thrust_min_N() const {
  Eigen::VectorXd u(rotor_count());
  for (int i = 0; i < rotor_count(); ++i) u[i] = rotors[i].thrust_min_N;
  return u;
}

Eigen::VectorXd Design::thrust_max_N() const {
  Eigen::VectorXd u(rotor_count());
  for (int i = 0; i < rotor_count(); ++i) u[i] = rotors[i].thrust_max_N;
  return u;
}

Eigen::Matrix<double, 6, 1> Design::hover_wrench_B() const {
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  w[2] = mass_kg * gravity_mps2;
  return w;
}

Design parse_design(const std::string& json_text, const std::string& source) {
  const json root = parse_json_text<DesignError>(json_text, source);
  if (!root.is_object()) fail(source, "(top level)", "must be a JSON object");
  const json& schema = require(root, "schema", source, "");
  if (!schema.is_string() || schema.get<std::string>() != kSchema)
    fail(source, "schema", "unknown schema " + schema.dump() + ", expected \"" + kSchema + "\"");

  Design design;
  const json& name = require(root, "name", source, "");
  if (!name.is_string()) fail(source, "name", "must be a string");
  design.name = name.get<std::string>();
  design.mass_kg = number(require(root, "mass", source, ""), source, "mass");
  design.gravity_mps2 = number(require(root, "gravity", source, ""), source, "gravity");
  design.inertia_B_kgm2 = matrix3(require(root, "inertia", source, ""), source, "inertia");

  const json& rotors = require(root, "rotors", source, "");
  if (!rotors.is_array()) fail(source, "rotors", "must be an array");
  if (rotors.empty() || rotors.size() > static_cast<size_t>(kMaxRotors))
    fail(source, "rotors",
         "has " + std::to_string(rotors.size()) + " rotors, expected 1.." +
             std::to_string(kMaxRotors));
  for (size_t i = 0; i < rotors.size(); ++i)
    design.rotors.push_back(parse_rotor(rotors[i], source, "rotors[" + std::to_string(i) + "]"));

  if (auto it = root.find("hover_thrust"); it != root.end()) {
    if (!it->is_array() || it->size() != rotors.size())
      fail(source, "hover_thrust", "must be an array with one number per rotor");
    design.hover_thrust_N.resize(static_cast<Eigen::Index>(it->size()));
    for (size_t i = 0; i < it->size(); ++i)
      design.hover_thrust_N[static_cast<Eigen::Index>(i)] =
          number((*it)[i], source, "hover_thrust[" + std::to_string(i) + "]");
  }
  for (const char* key : {"provenance", "analysis"}) {
    auto it = root.find(key);
    if (it == root.end()) continue;
    if (!it->is_object()) fail(source, key, "must be an object");
    (std::string(key) == "provenance" ? design.provenance_json : design.analysis_json) = it->dump();
  }
  design.extra_json = unknown_keys(root, {"schema", "name", "mass", "gravity", "inertia", "rotors",
                                          "hover_thrust", "provenance", "analysis"});
  validate_design(design, source);
  return design;
}

std::string read_design_text(const std::string& path) {
  return read_json_file_text<DesignError>(path, "design");
}

Design read_design(const std::string& path) { return parse_design(read_design_text(path), path); }

std::string design_to_json(const Design& design) {
  json root = json::object();
  root["schema"] = kSchema;
  root["name"] = design.name;
  root["mass"] = design.mass_kg;
  root["gravity"] = design.gravity_mps2;
  json inertia = json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(to_array(design.inertia_B_kgm2.row(r).transpose()));
  root["inertia"] = inertia;
  json rotors = json::array();
  for (const Rotor& rotor : design.rotors) {
    json r = object_or_empty(rotor.extra_json);
    r["position"] = to_array(rotor.position_B_m);
    r["direction"] = to_array(rotor.direction_B);
    r["spin"] = rotor.spin;
    r["drag_ratio"] = rotor.drag_ratio_m;
    r["thrust_min"] = rotor.thrust_min_N;
    r["thrust_max"] = rotor.thrust_max_N;
    r["thrust_coefficient"] = rotor.thrust_coefficient;
    rotors.push_back(r);
  }
  root["rotors"] = rotors;
  if (design.hover_thrust_N.size() > 0) {
    json hover = json::array();
    for (Eigen::Index i = 0; i < design.hover_thrust_N.size(); ++i)
      hover.push_back(design.hover_thrust_N[i]);
    root["hover_thrust"] = hover;
  }
  root["provenance"] = object_or_empty(design.provenance_json);
  root["analysis"] = object_or_empty(design.analysis_json);
  const json extra = object_or_empty(design.extra_json);
  for (const auto& [key, value] : extra.items()) root[key] = value;
  return root.dump(2) + "\n";
}

void write_design(const Design& design, const std::string& path,
                  const std::vector<std::string>& inputs) {
  validate_design(design, path);
  write_output_file(path, design_to_json(design), inputs);
}

}  // namespace aerowrench
