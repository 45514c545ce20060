// Host console: standard output.
#pragma once
#include "hal/console.hpp"

namespace adcs::hal {

class HostConsole final : public Console {
 public:
  void write(const char* text) override;
};

}  // namespace adcs::hal
