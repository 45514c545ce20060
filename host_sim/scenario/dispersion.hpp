// Monte Carlo dispersions: [[dispersions]] entries of a scenario perturb scenario keys before
// the scenario is read, with a run's own seed (random.hpp run_seed()).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/toml_reader.hpp"

namespace adcs::sim {

/// Reads and checks the [[dispersions]] array (keys must exist unless dist = "attitude").
std::vector<Dispersion> read_dispersions(TomlReader& reader, const toml::table& root);

/// Draws every dispersion in declaration order and writes the values into root. Returns
/// (key, value as TOML text) for the summary.
std::vector<std::pair<std::string, std::string>> apply_dispersions(
    toml::table& root, const std::vector<Dispersion>& dispersions, std::uint64_t seed,
    const std::string& file);

}  // namespace adcs::sim
