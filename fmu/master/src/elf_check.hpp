// Checks of an FMU's shared library before dlopen maps it: the loader touches the ELF
// header, the program headers and every loaded segment, and a part beyond the end of a
// truncated file would end the master with SIGBUS instead of an error.
#pragma once

#include <filesystem>

namespace aerowrench::cosim {

// Throws std::runtime_error naming the file and the first fault: not an ELF shared object of
// this machine (class, byte order, type, machine), or a header table, segment or section that
// lies (partly) beyond the end of the file.
void check_shared_library(const std::filesystem::path& library);

}  // namespace aerowrench::cosim
