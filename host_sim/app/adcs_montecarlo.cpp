// adcs_montecarlo — Monte Carlo campaigns over a scenario's [[dispersions]].
//   adcs_montecarlo SCENARIO.toml --runs N [--jobs J] [--shard i/K] [--seed S]
//                   [--set k=v]... [--duration S] [--out DIR] [--keep-logs] [--no-plots]
//   adcs_montecarlo --merge DIR... [--out DIR] [--no-plots]
// A shard runs the indices i, i+K, i+2K, ... (0 <= i < K) and then aggregates every run
// present in its output folder, so K shards writing into one folder end with the full
// statistics; shards in separate folders merge with --merge. docs/SCENARIOS.md.
// Exit status: 0 ok, 1 some run failed, 2 usage or scenario error.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "host_sim/app/montecarlo.hpp"
#include "host_sim/app/sim_common.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/toml_reader.hpp"

namespace {

bool parse_shard(const std::string& s, int& i, int& k) {
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    i = std::stoi(s.substr(0, slash));
    k = std::stoi(s.substr(slash + 1));
  } catch (const std::exception&) {
    return false;
  }
  return k >= 1 && i >= 0 && i < k;
}

int finish(const std::vector<std::string>& dirs, const std::string& out, bool plots, int expected) {
  const auto runs = adcs::sim::collect_runs(dirs);
  const auto stats = adcs::sim::aggregate(runs);
  adcs::sim::make_dirs(out);
  adcs::sim::write_stats(out, stats);
  std::printf("%zu runs aggregated%s -> %s/stats.json, stats.csv\n", runs.size(),
              expected > 0 && static_cast<int>(runs.size()) < expected
                  ? (" (of " + std::to_string(expected) + "; other shards still missing)").c_str()
                  : "",
              out.c_str());
  if (plots && !runs.empty()) adcs::sim::run_python("plot_montecarlo.py", "'" + out + "'");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace adcs::sim;
  CLI::App app{"adcs_montecarlo: Monte Carlo campaigns (docs/SCENARIOS.md)"};
  CampaignOptions o;
  std::string shard = "0/1";
  std::vector<std::string> merge;
  std::int64_t seed = -1;
  double duration = 0.0;
  bool no_plots = false, quiet = false;
  app.add_option("scenario", o.scenario, "scenario TOML file");
  app.add_option("--runs", o.runs, "number of runs in the campaign")->check(CLI::PositiveNumber);
  app.add_option("--jobs", o.jobs, "parallel runs (threads)")->check(CLI::PositiveNumber);
  app.add_option("--shard", shard, "i/K: run the indices with index % K == i (0 <= i < K)");
  app.add_option("--seed", seed, "campaign seed (default: the scenario's sim.seed)");
  app.add_option("--set", o.overrides, "override a scenario key (path.key=value), repeatable");
  app.add_option("--duration", duration, "simulated duration of every run [s]");
  app.add_option("--out", o.out_dir, "output folder (default out/montecarlo/<scenario>)");
  app.add_option("--merge", merge, "aggregate the runs of these campaign folders")->expected(1, -1);
  app.add_flag("--keep-logs", o.keep_logs, "write log.csv of every run");
  app.add_flag("--no-plots", no_plots, "no histograms.png / report.md");
  app.add_flag("--quiet", quiet, "no progress lines");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (!merge.empty()) {
      return finish(merge, o.out_dir.empty() ? merge.front() : o.out_dir, !no_plots, 0);
    }
    if (o.scenario.empty()) {
      std::fprintf(stderr, "adcs_montecarlo: need SCENARIO.toml or --merge DIR...\n");
      return 2;
    }
    if (!parse_shard(shard, o.shard, o.shards)) {
      std::fprintf(stderr, "adcs_montecarlo: --shard expects i/K with 0 <= i < K, got '%s'\n", shard.c_str());
      return 2;
    }
    if (seed >= 0) {
      o.seed = static_cast<std::uint64_t>(seed);
      o.seed_set = true;
    }
    if (duration > 0.0) o.overrides.push_back("sim.duration_s=" + std::to_string(duration));
    if (o.out_dir.empty()) o.out_dir = "out/montecarlo/" + load_scenario(o.scenario, {o.overrides}).name;
    o.progress = !quiet;
    const int failed = run_campaign(o);
    finish({o.out_dir}, o.out_dir, !no_plots, o.runs);
    return failed > 0 ? 1 : 0;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "adcs_montecarlo: scenario error:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adcs_montecarlo: %s\n", e.what());
    return 1;
  }
}
