#include "framework/test_hooks.hpp"

#include <csignal>
#include <cstdlib>

namespace tidesurf {

void test_kill_after_units(unsigned long units_done) {
  if (const char* n = std::getenv("TIDESURF_TEST_KILL_AFTER_UNITS"))
    if (units_done >= std::strtoul(n, nullptr, 10)) std::raise(SIGKILL);
}

void test_kill_at_checkpoint(const std::string& checkpoint) {
  if (const char* name = std::getenv("TIDESURF_TEST_KILL_AT_CHECKPOINT"))
    if (checkpoint == name) std::raise(SIGKILL);
}

}  // namespace tidesurf
