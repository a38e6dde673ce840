#include "interrupt_signals.hpp"

#include <initializer_list>

namespace aerowrench::cosim {
namespace {

volatile std::sig_atomic_t received = 0;

void on_signal(int signal_number) { received = signal_number; }

}  // namespace

const volatile std::sig_atomic_t* install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaction(s, &action, nullptr);
  return &received;
}

}  // namespace aerowrench::cosim
