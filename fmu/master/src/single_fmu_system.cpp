#include "single_fmu_system.hpp"

#include "fmu_description.hpp"

#include <algorithm>
#include <cctype>

namespace aerowrench::cosim {

SspSystem single_fmu_system(const std::filesystem::path& fmu_file) {
  const TempDir unzipped("aerowrench-fmu-");
  const ModelDescription model = unzip_model_description(fmu_file, unzipped.path());
  SspSystem system;
  system.name = model.co_simulation.model_identifier;
  system.components.push_back({system.name, std::filesystem::absolute(fmu_file), {}});
  system.start_time = model.default_experiment.start_time;
  system.stop_time = model.default_experiment.stop_time;
  system.step_size = model.default_experiment.step_size;
  system.single_fmu = true;
  return system;
}

bool is_fmu_file(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".fmu";
}

}  // namespace aerowrench::cosim
