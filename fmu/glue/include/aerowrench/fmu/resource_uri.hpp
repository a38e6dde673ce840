// fmuResourceLocation (FMI 2.0 Sec. 2.1.5) to a local directory path. Accepts file:///abs,
// file:/abs and file://localhost/abs, percent-encoding (%20, ...), with or without a trailing
// slash. Throws std::invalid_argument naming the URI for anything else.
#pragma once

#include <string>

namespace aerowrench::fmu {

// Returns the directory path without a trailing slash.
std::string resource_directory(const char* uri);

}  // namespace aerowrench::fmu
