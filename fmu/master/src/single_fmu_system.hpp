// One FMU run on its own, as fmusim does: a system of one component named after the FMU's
// modelIdentifier, with no connections, timed by the modelDescription's DefaultExperiment.
#pragma once

#include "ssp_system.hpp"

#include <filesystem>

namespace aerowrench::cosim {

// Reads the modelDescription.xml of `fmu_file` (without loading its binary). Throws
// std::runtime_error naming the FMU (see unzip_model_description).
SspSystem single_fmu_system(const std::filesystem::path& fmu_file);

// True when `file` names an FMU (its extension is .fmu, in any case).
bool is_fmu_file(const std::filesystem::path& file);

}  // namespace aerowrench::cosim
