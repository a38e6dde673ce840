#include "aerowrench/drone/design_parameter.hpp"

namespace aerowrench::fmu {

std::string design_path(const std::string& parameter, const std::string& resource_dir) {
  if (parameter.empty()) return resource_dir + "/design.json";
  if (parameter.front() == '/') return parameter;
  return resource_dir + "/" + parameter;
}

std::string selected_design(const std::string& design, const char* packaged_name) {
  if (!design.empty() || std::string(packaged_name) == "default") return design;
  return "designs/" + std::string(packaged_name) + ".json";
}

Design load_design(const std::string& parameter, const std::string& resource_dir) {
  return read_design(design_path(parameter, resource_dir));
}

const Design& DesignCache::load(const std::string& parameter, const std::string& resource_dir) {
  const std::string path = design_path(parameter, resource_dir);
  std::string text = read_design_text(path);
  if (!design_ || text != text_) {
    design_.reset();
    ++parses_;
    design_.emplace(parse_design(text, path));
    text_ = std::move(text);
  }
  return *design_;
}

std::string design_summary(const std::string& parameter, const std::string& resource_dir,
                           const Design& design) {
  return "design '" + design_path(parameter, resource_dir) + "' (" + design.name + ", " +
         std::to_string(design.rotor_count()) + " rotors)";
}

}  // namespace aerowrench::fmu
