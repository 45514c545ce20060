// Every estimate and controller output in flight code carries a validity flag and the time
// it refers to (monotonic board time, microseconds).
#pragma once
#include <cstdint>

namespace adcs {

using TimeUs = std::uint64_t;  //!< [us] monotonic board time since boot

template <class T>
struct Stamped {
  T value{};
  TimeUs t_us = 0;     //!< [us] time of validity
  bool valid = false;  //!< false until the producer has a trustworthy value
};

}  // namespace adcs
