// Helpers of the scenario tests: run adcs_sim / adcs_montecarlo as programs (what a user
// runs) and read what they wrote. ADCS_SIM_BIN / ADCS_MC_BIN come from tests/sim/CMakeLists.txt.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace adcs::test::sim {

using Json = nlohmann::json;

inline const std::string kRoot = ADCS_SOURCE_DIR;

struct Output {
  int status = -1;
  std::string text;  // stdout + stderr
};

inline Output run(const std::string& cmd) {
  Output o;
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return o;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) o.text.append(buf, n);
  const int st = pclose(p);
  o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return o;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline Json read_json(const std::string& path) { return Json::parse(slurp(path)); }

/// A fresh folder under the temp dir, unique per test process.
inline std::string tmpdir(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("adcs_sim_test_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

/// adcs_sim command line with the given arguments, quiet and without plots.
inline std::string sim(const std::string& args) { return std::string(ADCS_SIM_BIN) + " " + args + " --quiet --no-plots"; }

}  // namespace adcs::test::sim
