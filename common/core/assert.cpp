#include "common/core/assert.hpp"

#include "common/core/board_halt.hpp"

namespace adcs {
namespace {
FaultHandler g_handler = nullptr;
std::uint32_t g_assert_count = 0;
}  // namespace

FaultHandler set_fault_handler(FaultHandler handler) {
  FaultHandler previous = g_handler;
  g_handler = handler;
  return previous;
}

std::uint32_t assert_count() { return g_assert_count; }

void fault_assert(const char* file, int line) {
  ++g_assert_count;
  if (g_handler != nullptr) {
    g_handler(file, line);
  }
  board_halt(file, line);  // default behaviour, and the fallback if a handler returned
}

}  // namespace adcs
