// A trial dlopen of an FMU's shared library in a forked child, before the master loads it: a
// library that crashes the dynamic loader (a bus error on a page the ELF checks could not see
// to be missing, a constructor that faults) ends the child, not the master, so the master's
// temporary folders are still removed.
#pragma once

#include <filesystem>

namespace aerowrench::cosim {

// Throws std::runtime_error "cannot load <library>: the FMU's shared library crashed the
// loader (SIGBUS)" (the child's signal) when the child dies by a signal, and names the exit code
// when the child exits otherwise than by its own dlopen's result (a constructor calling exit).
// A child whose dlopen merely fails returns normally: the master's own dlopen then reports
// dlerror().
void probe_load(const std::filesystem::path& library);

}  // namespace aerowrench::cosim
