// Dictionary parameters <-> ConfigParams; see tc_config.hpp.
#include "modes/tc_config.hpp"

namespace adcs::modes {

bool config_get(const ConfigParams& c, std::uint8_t id, std::int64_t& v) {
  switch (id) {
    case dict::param::kDefaultAdcs: v = c.default_adcs; return true;
    case dict::param::kDiagnostics: v = c.diagnostics; return true;
    case dict::param::kMagnetorquerSet: v = c.magnetorquer_set; return true;
    case dict::param::kDriversEnabled: v = c.drivers_enabled; return true;
    case dict::param::kOmegaHys1: v = c.omega_hys1_mdps; return true;
    case dict::param::kOmegaHys2: v = c.omega_hys2_mdps; return true;
    case dict::param::kOmegaHys3: v = c.omega_hys3_mdps; return true;
    case dict::param::kDetumbleGain: v = c.detumble_gain; return true;
    case dict::param::kPointRef: v = c.point_ref; return true;
    case dict::param::kStartDelayS: v = c.start_delay_s; return true;
    default: return false;
  }
}

bool config_set(ConfigParams& c, std::uint8_t id, std::int64_t v) {
  switch (id) {
    case dict::param::kDefaultAdcs: c.default_adcs = static_cast<std::uint8_t>(v); return true;
    case dict::param::kDiagnostics: c.diagnostics = static_cast<std::uint8_t>(v); return true;
    case dict::param::kMagnetorquerSet: c.magnetorquer_set = static_cast<std::uint8_t>(v); return true;
    case dict::param::kDriversEnabled: c.drivers_enabled = static_cast<std::uint16_t>(v); return true;
    case dict::param::kOmegaHys1: c.omega_hys1_mdps = static_cast<std::int32_t>(v); return true;
    case dict::param::kOmegaHys2: c.omega_hys2_mdps = static_cast<std::int32_t>(v); return true;
    case dict::param::kOmegaHys3: c.omega_hys3_mdps = static_cast<std::int32_t>(v); return true;
    case dict::param::kDetumbleGain: c.detumble_gain = static_cast<std::int32_t>(v); return true;
    case dict::param::kPointRef: c.point_ref = static_cast<std::uint8_t>(v); return true;
    case dict::param::kStartDelayS: c.start_delay_s = static_cast<std::uint16_t>(v); return true;
    default: return false;
  }
}

bool config_range_is_dynamic(std::uint8_t id) {
  return id == dict::param::kOmegaHys1 || id == dict::param::kOmegaHys2 ||
         id == dict::param::kOmegaHys3;
}

void config_range(const ConfigParams& c, const dict::ParamSpec& spec, std::int64_t& lo,
                  std::int64_t& hi) {
  lo = spec.range.imin;
  hi = spec.range.imax;
  if (spec.id == dict::param::kOmegaHys1) {
    // DETUMBLE -> POINTING must lie below both "back to DETUMBLE" thresholds.
    const std::int64_t below = (c.omega_hys2_mdps < c.omega_hys3_mdps ? c.omega_hys2_mdps : c.omega_hys3_mdps) - 1;
    hi = below < hi ? below : hi;
  } else if (spec.id == dict::param::kOmegaHys2 || spec.id == dict::param::kOmegaHys3) {
    const std::int64_t above = static_cast<std::int64_t>(c.omega_hys1_mdps) + 1;
    lo = above > lo ? above : lo;
  }
}

}  // namespace adcs::modes
