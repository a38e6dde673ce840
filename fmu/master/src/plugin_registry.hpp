// The list of the plug-ins of one kind linked into an executable: a function-local static, so
// that plug-ins can register during static initialisation, in any order.
#pragma once

#include <vector>

namespace aerowrench::cosim {

template <class Plugin>
std::vector<Plugin>& plugin_registry() {
  static std::vector<Plugin> list;
  return list;
}

}  // namespace aerowrench::cosim
