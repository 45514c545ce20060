// Invariants in flight code: ADCS_ASSERT(cond) routes a violated invariant to the installed
// fault handler (the board records the fault and resets; the host aborts with a message).
// Use it for programming errors only: recoverable conditions return a Status.
#pragma once
#include <cstdint>

namespace adcs {

/// Called with the source location of a failed assertion. Must not return
/// (if it does, fault_assert() halts in a bounded spin).
using FaultHandler = void (*)(const char* file, int line);

/// Install a handler; returns the previous one. nullptr restores the default.
FaultHandler set_fault_handler(FaultHandler handler);

/// Number of assertion failures seen since boot (readable from telemetry).
std::uint32_t assert_count();

[[noreturn]] void fault_assert(const char* file, int line);

}  // namespace adcs

#define ADCS_ASSERT(cond)                           \
  do {                                              \
    if (!(cond)) {                                  \
      ::adcs::fault_assert(__FILE__, __LINE__);     \
    }                                               \
  } while (false)
