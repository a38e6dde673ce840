#include "aerowrench/design/rotor_subset.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace aerowrench {

Design without_rotors(const Design& design, const std::vector<int>& failed) {
  std::vector<bool> drop(design.rotors.size(), false);
  for (const int i : failed) {
    if (i < 0 || i >= design.rotor_count())
      throw std::invalid_argument("without_rotors: no rotor " + std::to_string(i) + " in a " +
                                  std::to_string(design.rotor_count()) + "-rotor design");
    if (drop[static_cast<std::size_t>(i)])
      throw std::invalid_argument("without_rotors: rotor " + std::to_string(i) + " given twice");
    drop[static_cast<std::size_t>(i)] = true;
  }
  Design remaining = design;
  remaining.rotors.clear();
  for (std::size_t i = 0; i < design.rotors.size(); ++i)
    if (!drop[i]) remaining.rotors.push_back(design.rotors[i]);
  remaining.hover_thrust_N.resize(0);
  return remaining;
}

}  // namespace aerowrench
