#include "fmu_description.hpp"

#include "zip_archive.hpp"

#include <stdexcept>

namespace aerowrench::cosim {

ModelDescription unzip_model_description(const std::filesystem::path& fmu_file,
                                         const std::filesystem::path& destination) {
  if (!std::filesystem::is_regular_file(fmu_file)) {
    throw std::runtime_error("FMU " + fmu_file.string() + " does not exist");
  }
  extract_zip(fmu_file, destination);
  const auto xml = destination / "modelDescription.xml";
  if (!std::filesystem::is_regular_file(xml)) {
    throw std::runtime_error("FMU " + fmu_file.string() + " has no modelDescription.xml");
  }
  return read_model_description(xml);
}

}  // namespace aerowrench::cosim
