// `adcs ground calibrate-mag DUMP.csv [--raw PREFIX] [--ref PREFIX] [--field nT]` (no bus):
// ground/mag_calibration.hpp fit on a SAMPLE/log dump or a simulator log.csv; prints the
// parameters to upload (hard-iron offset, soft-iron matrix W: b = W (m − o)).
#include <cstdio>

#include "ground/errors.hpp"
#include "ground/mag_calibration.hpp"
#include "ground/session.hpp"

namespace adcs::ground {

int verb_calibrate_mag(Session& s, const std::string& file, const std::string& raw_prefix,
                       const std::string& ref_prefix, double field) {
  MagCsvColumns cols{raw_prefix, ref_prefix};
  std::vector<math::Vec3d> m;
  std::vector<double> b;
  std::string err;
  if (!read_mag_csv(file, cols, field, m, b, err)) throw UsageError("calibrate-mag: " + err);
  const MagCalibration c = fit_mag_calibration(m, b);
  if (!c.ok) throw UsageError("calibrate-mag: " + c.error);
  nlohmann::json w = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) w.push_back({c.soft_iron(i, 0), c.soft_iron(i, 1), c.soft_iron(i, 2)});
  const nlohmann::json j = {{"file", file},
                            {"raw_columns", cols.raw_prefix},
                            {"reference", cols.ref_prefix.empty() ? nlohmann::json(field) : nlohmann::json(cols.ref_prefix)},
                            {"samples", c.n},
                            {"offset", {c.offset.x(), c.offset.y(), c.offset.z()}},
                            {"soft_iron", w},
                            {"rms_norm_error_before", c.rms_before},
                            {"rms_norm_error_after", c.rms_after},
                            {"model", "b = soft_iron * (raw - offset), units of the raw columns"}};
  char text[512];
  std::snprintf(text, sizeof text,
                "%d samples of %s: offset (%.1f, %.1f, %.1f)\nsoft iron [%.5f %.5f %.5f; %.5f %.5f %.5f; %.5f %.5f %.5f]\n"
                "rms | |b| - |ref| |: %.1f before, %.1f after",
                c.n, cols.raw_prefix.c_str(), c.offset.x(), c.offset.y(), c.offset.z(), c.soft_iron(0, 0), c.soft_iron(0, 1),
                c.soft_iron(0, 2), c.soft_iron(1, 0), c.soft_iron(1, 1), c.soft_iron(1, 2), c.soft_iron(2, 0),
                c.soft_iron(2, 1), c.soft_iron(2, 2), c.rms_before, c.rms_after);
  s.emit(j, text);
  return kExitOk;
}

}  // namespace adcs::ground
