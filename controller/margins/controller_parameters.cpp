#include "controller_parameters.hpp"

#include "aerowrench/controller/error.hpp"

#include <pugixml.hpp>

#include <cmath>
#include <regex>
#include <stdexcept>

namespace aerowrench::margins {
namespace {

Eigen::Vector3d* pose_gain(controller::PoseGains& g, const std::string& field) {
  if (field == "kp_position") return &g.kp_position;
  if (field == "kd_position") return &g.kd_position;
  if (field == "ki_position") return &g.ki_position;
  if (field == "kp_attitude") return &g.kp_attitude;
  if (field == "kd_attitude") return &g.kd_attitude;
  if (field == "ki_attitude") return &g.ki_attitude;
  return nullptr;
}

double number(const std::string& name, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(name + ": '" + text + "' is not a finite number");
  return v;
}

// An element's name without its namespace prefix (ssv:Parameter -> Parameter).
std::string local(const pugi::xml_node& n) {
  const std::string name = n.name();
  return name.substr(name.find(':') + 1);
}

pugi::xml_node child(const pugi::xml_node& n, const std::string& name) {
  for (pugi::xml_node c : n.children())
    if (local(c) == name) return c;
  return {};
}

}  // namespace

void set_parameter(controller::FlightControllerParams& params, const std::string& name,
                   const std::string& value) {
  try {
    if (name == "controller") {
      params.controller = controller::parse_controller_kind(value);
      return;
    }
    if (name == "allocator") {
      params.allocator = controller::parse_allocator_kind(value);
      return;
    }
  } catch (const controller::ControllerError& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
  static const std::regex indexed(R"(pose_(\w+)\[([123])\])");
  std::smatch m;
  Eigen::Vector3d* gain = nullptr;
  if (std::regex_match(name, m, indexed)) gain = pose_gain(params.pose_gains, m[1].str());
  if (gain == nullptr) {
    throw std::invalid_argument(
        "'" + name +
        "' is not a parameter the margin tool reads (controller, allocator, "
        "pose_k{p,d,i}_{position,attitude}[1..3])");
  }
  (*gain)(std::stoi(m[2].str()) - 1) = number(name, value);
}

void read_parameter_set(controller::FlightControllerParams& params, const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) throw std::invalid_argument(path + ": " + parsed.description());
  const pugi::xml_node set = doc.document_element();
  if (local(set) != "ParameterSet")
    throw std::invalid_argument(path + ": the root element is not an ssv:ParameterSet");
  for (pugi::xml_node p : child(set, "Parameters").children()) {
    if (local(p) != "Parameter") continue;
    const std::string name = p.attribute("name").as_string();
    const pugi::xml_node v =
        p.find_child([](const pugi::xml_node& c) { return c.type() == pugi::node_element; });
    if (!v || !v.attribute("value"))
      throw std::invalid_argument(path + ": parameter '" + name + "' has no value");
    try {
      set_parameter(params, name, v.attribute("value").as_string());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
}

}  // namespace aerowrench::margins
