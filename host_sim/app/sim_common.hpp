// Shared by adcs_sim and adcs_montecarlo: output folders and the Python plot scripts.
#pragma once
#include <string>

namespace adcs::sim {

/// mkdir -p; throws std::runtime_error.
void make_dirs(const std::string& dir);
/// Runs scripts/<script> with the given arguments under $ADCS_PYTHON (default
/// /usr/bin/python3), its output to stderr. Returns false (and warns) if it failed.
bool run_python(const std::string& script, const std::string& args);

}  // namespace adcs::sim
