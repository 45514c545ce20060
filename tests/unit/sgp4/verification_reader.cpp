#include "tests/unit/sgp4/verification_reader.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace adcs::est::test {

std::vector<VerificationTle> read_verification_tle(const std::string& path) {
  std::vector<VerificationTle> out;
  std::ifstream in(path);
  std::string line;
  std::string first;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '1') {
      first = line;
      continue;
    }
    if (line[0] != '2' || first.empty() || line.size() < 69) continue;
    VerificationTle c{};
    std::strncpy(c.line1, first.c_str(), 69);
    std::strncpy(c.line2, line.c_str(), 69);  // cols 1-69 only; the rest are driver times
    std::istringstream times(line.substr(69));
    times >> c.start_min >> c.stop_min >> c.step_min;
    if (times.fail()) continue;
    out.push_back(c);
    first.clear();
  }
  return out;
}

std::vector<ReferenceBlock> read_reference_output(const std::string& path) {
  std::vector<ReferenceBlock> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (line.find("xx") != std::string::npos) {
      ReferenceBlock b{};
      s >> b.catalog_number;
      out.push_back(b);
      continue;
    }
    ReferenceRow r{};
    s >> r.t_min >> r.r_km[0] >> r.r_km[1] >> r.r_km[2] >> r.v_km_s[0] >> r.v_km_s[1] >>
        r.v_km_s[2];
    if (!s.fail() && !out.empty()) out.back().rows.push_back(r);
  }
  return out;
}

std::vector<double> driver_times(double start_min, double stop_min, double step_min) {
  std::vector<double> t{0.0};
  double ts = start_min;
  if (std::fabs(ts) > 1.0e-8) ts -= step_min;  // so the first step lands on start
  while (ts < stop_min) {
    ts += step_min;
    if (ts > stop_min) ts = stop_min;
    t.push_back(ts);
  }
  return t;
}

}  // namespace adcs::est::test
