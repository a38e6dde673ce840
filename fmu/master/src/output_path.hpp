// Output files of the master (the CSV, an LCM log): refused when writing them would destroy an
// input or could block or never reach a disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// Throws std::invalid_argument naming `what` and the path when `path` (symlinks followed) is
// a directory, a device, a FIFO or a socket, or is the same file as one of `inputs`. A path
// that does not exist yet passes.
void check_output_path(const std::filesystem::path& path, const std::string& what,
                       const std::vector<std::filesystem::path>& inputs);

// Creates or truncates `path` for writing and returns the descriptor. The open does not block
// (O_NONBLOCK: a FIFO put there after the check fails with ENXIO instead of waiting for a
// reader) and the result must be a regular file. Throws std::runtime_error naming the file.
int open_output_file(const std::filesystem::path& path, const std::string& what);

// Writes `size` bytes of `data` to `fd`, again after EINTR and short writes. Returns how many
// were written: fewer than `size` when a write failed, with the cause in `cause`.
size_t write_fully(int fd, const char* data, size_t size, std::string& cause);

}  // namespace aerowrench::cosim
