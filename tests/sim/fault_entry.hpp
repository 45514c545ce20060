// One [[faults]] entry built in code (host_sim/scenario/scenario.hpp Fault), for the in-process
// simulator tests that inject resets, sensor and coil faults (sim_boot_test, sim_fdi_test).
#pragma once
#include <string>

#include "host_sim/scenario/scenario.hpp"

namespace adcs::test {

inline sim::Fault fault(double t_s, const char* kind, const std::string& target, double value) {
  sim::Fault f;
  f.t_s = t_s;
  f.kind = kind;
  f.target = target;
  f.value = value;
  return f;
}

}  // namespace adcs::test
