/* A libFuzzer target for the tests of scripts/fuzz-target. Inputs that start with "SLOW":
 * TOY_MODE=slow sleeps TOY_SLEEP_MS every time (the seed itself times out); TOY_MODE=stall
 * sleeps once, on the first such input libFuzzer makes after 1000 executions, and creates the
 * file TOY_MARKER then, like a machine that stalled once in the middle of a run; TOY_MODE=crash
 * aborts. Every other input returns at once. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Sleeps the whole time: libFuzzer's SIGALRM interrupts nanosleep, which then returns early. */
static void sleep_ms(long ms) {
  struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
  while (nanosleep(&t, &t) != 0) {
  }
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static long executions = 0;
  ++executions;
  if (size < 4 || memcmp(data, "SLOW", 4) != 0) return 0;
  const char* mode = getenv("TOY_MODE");
  const long ms = atol(getenv("TOY_SLEEP_MS") ? getenv("TOY_SLEEP_MS") : "0");
  if (mode && strcmp(mode, "crash") == 0) abort();
  if (mode && strcmp(mode, "slow") == 0) sleep_ms(ms);
  if (mode && strcmp(mode, "stall") == 0) {
    const char* marker = getenv("TOY_MARKER");
    if (executions > 1000 && marker && access(marker, F_OK) != 0) {
      FILE* f = fopen(marker, "w");
      if (f) fclose(f);
      sleep_ms(ms);
    }
  }
  return 0;
}
