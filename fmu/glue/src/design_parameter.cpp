#include "aerowrench/fmu/design_parameter.hpp"

namespace aerowrench::fmu {

std::string design_path(const std::string& parameter, const std::string& resource_dir) {
  if (parameter.empty()) return resource_dir + "/design.json";
  if (parameter.front() == '/') return parameter;
  return resource_dir + "/" + parameter;
}

Design load_design(const std::string& parameter, const std::string& resource_dir) {
  return read_design(design_path(parameter, resource_dir));
}

const Design& DesignCache::load(const std::string& parameter, const std::string& resource_dir) {
  const std::string path = design_path(parameter, resource_dir);
  std::error_code size_error, time_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const std::filesystem::file_time_type modified = std::filesystem::last_write_time(path, time_error);
  if (size_error || time_error || !design_ || path != path_ || size != size_ || modified != modified_) {
    design_.reset();
    design_.emplace(load_design(parameter, resource_dir));
    path_ = path;
    size_ = size;
    modified_ = modified;
  }
  return *design_;
}

std::string design_summary(const std::string& parameter, const std::string& resource_dir,
                           const Design& design) {
  return "design '" + design_path(parameter, resource_dir) + "' (" + design.name + ", " +
         std::to_string(design.rotor_count()) + " rotors)";
}

}  // namespace aerowrench::fmu
