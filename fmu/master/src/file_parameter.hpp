// String parameters that name a file, plugged into the generic master: a plug-in names the
// variable (e.g. `design`) and an option (e.g. `--design FILE`) that sets it on every component
// of the system that has a String parameter of that name. The master knows no such variable
// itself; an executable that links a plug-in registers it before main() runs.
//
// Which path is which: a value given on the command line (the plug-in's option, or
// `--set comp.<variable>=PATH`) is the user's path, resolved against the working folder and
// handed to the FMU as an absolute path; a value from the system file (a parameter binding)
// goes to the FMU unchanged, so a relative one keeps the FMU's meaning (for the drone FMUs: a
// file in the FMU's resources/). An empty value is passed unchanged.
#pragma once

#include <string>
#include <vector>

namespace aerowrench::cosim {

struct FileParameterPlugin {
  std::string option;      // e.g. "--design"
  std::string variable;    // e.g. "design"
  std::string value_name;  // e.g. "FILE", shown in the usage
  std::string help;        // the usage text after the option, lines joined by '\n'
};

// A plug-in's option as given: set `variable` to `path` (absolute) on every component with it.
struct FileSetting {
  std::string option, variable, path;
};

// Adds a plug-in; returns true so that a plug-in can register from a namespace-scope
// initialiser.
bool register_file_parameter(FileParameterPlugin plugin);
const std::vector<FileParameterPlugin>& registered_file_parameters();

// The absolute, lexically normal path of a command-line `value` (relative to the working
// folder); `value` itself when empty. Whether the file is there is the FMU's to check: the
// path it reports then is the full one.
std::string user_path(const std::string& value);

}  // namespace aerowrench::cosim
