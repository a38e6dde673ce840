// The model description of an .fmu archive, read without loading its binary.
#pragma once

#include "model_description.hpp"

#include <filesystem>

namespace aerowrench::cosim {

// Unzips `fmu_file` into `destination` and parses its modelDescription.xml. Throws
// std::runtime_error naming the FMU when it is not there, not a zip, or has no
// modelDescription.xml (and whatever read_model_description throws).
ModelDescription unzip_model_description(const std::filesystem::path& fmu_file,
                                         const std::filesystem::path& destination);

}  // namespace aerowrench::cosim
