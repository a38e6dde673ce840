/* Test-only shared library: a valid ELF shared object whose constructor ends the process loading
   it with exit code 7, inside dlopen. */
#include <unistd.h>

__attribute__((constructor)) static void exit_while_loading(void) { _exit(7); }
