// Host: a failed flight assertion aborts the process with its location.
#include <cstdio>
#include <cstdlib>

#include "common/core/board_halt.hpp"

namespace adcs {

void board_halt(const char* file, int line) {
  std::fprintf(stderr, "ADCS_ASSERT failed at %s:%d\n", file, line);
  std::abort();
}

}  // namespace adcs
