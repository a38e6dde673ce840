// The Park & Kim config the optimiser tests run: design/configs/park_kim_table1.json.
#pragma once

#include "aerowrench/optimise/config.hpp"
#include "reference_designs.hpp"

inline aerowrench::optimise::ParkKimConfig table1_config() {
  const std::string path = source_path("design/configs/park_kim_table1.json");
  return aerowrench::optimise::parse_park_kim_config(aerowrench::optimise::read_config_file(path),
                                                     path);
}
