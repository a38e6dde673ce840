// Names and values of an Enumeration's items (the generated vr::items tables).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "aerowrench/fmu/variable_table.hpp"

namespace aerowrench::fmu {

// "1 pose, 2 hybrid": the items as an error message lists them.
template <std::size_t N>
std::string item_list(const EnumerationItem (&items)[N]) {
  std::string out;
  for (const EnumerationItem& item : items) {
    if (!out.empty()) out += ", ";
    out += std::to_string(item.value) + " " + item.name;
  }
  return out;
}

// The name of the item with this value; throws std::invalid_argument naming the variable and
// listing the items when there is none.
template <std::size_t N>
const char* item_name(const EnumerationItem (&items)[N], int value, const char* variable) {
  for (const EnumerationItem& item : items)
    if (item.value == value) return item.name;
  throw std::invalid_argument(std::string(variable) + ": " + std::to_string(value) +
                              " is not one of its items (" + item_list(items) + ")");
}

// The value of the item with this name; throws std::invalid_argument like item_name.
template <std::size_t N>
int item_value(const EnumerationItem (&items)[N], const std::string& name, const char* variable) {
  for (const EnumerationItem& item : items)
    if (name == item.name) return item.value;
  throw std::invalid_argument(std::string(variable) + ": '" + name + "' is not one of its items (" +
                              item_list(items) + ")");
}

}  // namespace aerowrench::fmu
