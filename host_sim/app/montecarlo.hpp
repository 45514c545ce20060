// Monte Carlo campaigns: run i of a campaign uses run_seed(campaign seed, i) for its
// dispersions and device noise, so any sharding of the index range yields the same runs.
// Each run writes DIR/runs/run_NNNNN/summary.json; aggregate() reads whatever runs the given
// folders hold (shards merge by pointing it at all of them) and writes stats.json /
// stats.csv: mean, std (n − 1), min, p50, p95, max (linear interpolation, as numpy) and a
// 10-bin histogram of every numeric metric. wall_time_s, speed_factor, cpu_time_s are timing:
// they go to a separate "timing" block so the statistics of a campaign are reproducible.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace adcs::sim {

struct CampaignOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::uint64_t seed = 0;   //!< campaign seed
  bool seed_set = false;    //!< else the scenario's sim.seed
  int runs = 10;
  int jobs = 1;
  int shard = 0, shards = 1;  //!< runs with index % shards == shard
  std::string out_dir;
  bool keep_logs = false;
  bool progress = true;
};

/// Runs this shard's runs; returns the number of failed runs (each failure printed).
int run_campaign(const CampaignOptions& options);

/// Run index → summary, from DIR/runs/run_*/summary.json of every folder (later folders
/// win on duplicates; duplicates must be identical apart from timing, else throws).
std::map<int, nlohmann::ordered_json> collect_runs(const std::vector<std::string>& dirs);

/// Statistics and histograms of the runs (see above).
nlohmann::ordered_json aggregate(const std::map<int, nlohmann::ordered_json>& runs);

/// Writes stats.json and stats.csv into dir.
void write_stats(const std::string& dir, const nlohmann::ordered_json& stats);

}  // namespace adcs::sim
