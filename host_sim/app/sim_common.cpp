#include "host_sim/app/sim_common.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace adcs::sim {

void make_dirs(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
}

bool run_python(const std::string& script, const std::string& args) {
  const char* py = std::getenv("ADCS_PYTHON");
  const std::string cmd = std::string(py != nullptr ? py : "/usr/bin/python3") + " '" +
                          ADCS_SOURCE_DIR + "/scripts/" + script + "' " + args + " 1>&2";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "adcs_sim: warning: %s failed (exit %d); outputs without plots\n", script.c_str(), rc);
    return false;
  }
  return true;
}

}  // namespace adcs::sim
