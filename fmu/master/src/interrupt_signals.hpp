// The signals that stop a run cleanly: SIGINT, SIGTERM, SIGHUP (terminal closed) and SIGPIPE
// (a reader went away). Each sets a flag the master checks once per step; the run then ends
// like a finished one (FMUs terminated, rows kept, temporary folders removed). The handlers
// are installed without SA_RESTART, so a blocking system call returns EINTR.
#pragma once

#include <csignal>

namespace aerowrench::cosim {

// Installs the handlers; returns the flag: 0, or the number of the last signal received.
const volatile std::sig_atomic_t* install_interrupt_handlers();

}  // namespace aerowrench::cosim
