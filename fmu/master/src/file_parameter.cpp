#include "file_parameter.hpp"

#include <filesystem>

#include "plugin_registry.hpp"

namespace aerowrench::cosim {

bool register_file_parameter(FileParameterPlugin plugin) {
  plugin_registry<FileParameterPlugin>().push_back(std::move(plugin));
  return true;
}

const std::vector<FileParameterPlugin>& registered_file_parameters() {
  return plugin_registry<FileParameterPlugin>();
}

std::string user_path(const std::string& value) {
  if (value.empty()) return value;
  return std::filesystem::absolute(std::filesystem::path(value)).lexically_normal().string();
}

}  // namespace aerowrench::cosim
