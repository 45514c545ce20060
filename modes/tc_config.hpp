// Dictionary parameters <-> ConfigParams (seed 001 Table H.2; docs/DICTIONARY.md), with the
// ranges that depend on other values (omega_hys1 < omega_hys2, omega_hys1 < omega_hys3).
// Flight code, integer only.
#pragma once
#include <cstdint>

#include "can_protocol/dictionary/decoder.hpp"
#include "modes/adcs_params.hpp"

namespace adcs::modes {

/// Value of dictionary parameter `id` in c; false if it is not a ConfigParams field.
bool config_get(const ConfigParams& c, std::uint8_t id, std::int64_t& v);
/// Set dictionary parameter `id` (value already range-checked); false if not a field.
bool config_set(ConfigParams& c, std::uint8_t id, std::int64_t v);
/// Allowed interval of `spec` given the other values of c: the dictionary range, narrowed by
/// the hysteresis ordering (validate(ConfigParams) in adcs_params.hpp).
void config_range(const ConfigParams& c, const dict::ParamSpec& spec, std::int64_t& lo,
                  std::int64_t& hi);
/// True if config_range narrows the dictionary range of this parameter (hysteresis values).
bool config_range_is_dynamic(std::uint8_t id);

}  // namespace adcs::modes
