// Safe output files for the design tool: a file is written to a temporary file in the target's
// folder, every write and the close checked, then renamed over the target, so that a full disk
// leaves the old file (or none) and no temporary file behind.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench {

// A file that cannot or must not be written; the message names the file and the cause.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputError unless `path` may be written: it must not exist, or be a regular file or a
// symlink to one, and must not be the same file as any of `inputs` (a device, a FIFO, a socket,
// a folder or a dangling symlink is refused).
void check_output_path(const std::string& path, const std::vector<std::string>& inputs = {});

// check_output_path, then writes `text` by temporary file + rename(2) into the file `path` names
// (through a symlink: its target). Throws OutputError naming `path`; no temporary file remains.
void write_output_file(const std::string& path, const std::string& text,
                       const std::vector<std::string>& inputs = {});

}  // namespace aerowrench
