/* Test-only shared library: a valid ELF shared object (the master's checks accept it) that
   ends the process loading it with SIGBUS from its constructor, inside dlopen, as a library
   damaged in a way the checks cannot see does. */
#include <signal.h>

__attribute__((constructor)) static void crash_while_loading(void) { raise(SIGBUS); }
