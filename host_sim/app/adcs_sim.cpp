// adcs_sim — runs one scenario: physics + firmware nodes in lockstep, writes log.csv,
// summary.json, plots and report.md into the output folder (docs/SCENARIOS.md).
//   adcs_sim SCENARIO.toml [--set k=v]... [--seed N] [--duration S] [--out DIR] [--json]
//            [--realtime [FACTOR]] [--bus udp:PORT [--key FILE] [--root-key FILE]] [--run I]
//            [--no-log] [--no-plots] [--quiet]
// Exit status: 0 done, 2 scenario or usage error, 1 model/run-time error.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "host_sim/app/sim_common.hpp"
#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/random.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/toml_reader.hpp"

int main(int argc, char** argv) {
  using namespace adcs::sim;
  CLI::App app{"adcs_sim: run one simulation scenario (docs/SCENARIOS.md)"};
  std::string path, out;
  std::vector<std::string> sets;
  std::int64_t seed = -1, run_index = -1;
  double duration = 0.0, realtime = 0.0;
  bool json = false, no_log = false, no_plots = false, quiet = false;
  app.add_option("scenario", path, "scenario TOML file")->required();
  app.add_option("--set", sets, "override a key: path.key=value (value parsed as TOML), repeatable");
  app.add_option("--seed", seed, "random seed (overrides sim.seed)");
  app.add_option("--duration", duration, "simulated duration [s] (overrides sim.duration_s)");
  app.add_option("--out", out, "output folder (overrides outputs.dir)");
  app.add_flag("--json", json, "print summary.json to stdout");
  app.add_option("--realtime", realtime, "sleep to wall clock: FACTOR simulated s per wall s (default 1)")
      ->expected(0, 1)
      ->default_str("1");
  std::string bus, bus_key, bus_root_key;
  app.add_option("--bus", bus,
                 "CAN bus (udp:PORT, socketcan:IFACE): every board of the scenario becomes a CSP node at its "
                 "dictionary address for ./adcs ground; implies --realtime 1 unless given");
  app.add_option("--key", bus_key, "with --bus: session key file provisioned into the boards' EEPROM");
  app.add_option("--root-key", bus_root_key, "with --bus: the boards' root key file (REKEY)");
  app.add_option("--run", run_index, "Monte Carlo run index: apply the dispersions with run_seed(seed, I)");
  app.add_flag("--no-log", no_log, "no log.csv");
  app.add_flag("--no-plots", no_plots, "no plots/report.md");
  app.add_flag("--quiet", quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (app.count("--realtime") > 0 && !(realtime > 0.0)) realtime = 1.0;
  try {
    LoadOptions lo;
    lo.overrides = sets;
    if (seed >= 0) lo.overrides.push_back("sim.seed=" + std::to_string(seed));
    if (duration > 0.0) lo.overrides.push_back("sim.duration_s=" + std::to_string(duration));
    if (!out.empty()) lo.overrides.push_back("outputs.dir=\"" + out + "\"");
    Scenario probe = load_scenario(path, lo);
    if (run_index >= 0) {
      lo.disperse = true;
      lo.dispersion_seed = run_seed(probe.seed, static_cast<std::uint64_t>(run_index));
      probe = load_scenario(path, lo);
      probe.seed = lo.dispersion_seed;
    }
    const Scenario& sc = probe;
    make_dirs(sc.out_dir);
    RunOptions ro;
    ro.out_dir = sc.out_dir;
    ro.write_log = sc.write_log && !no_log;
    ro.progress = !quiet;
    ro.realtime_factor = realtime;
    ro.bus = bus;
    ro.bus_key = bus_key;
    ro.bus_root_key = bus_root_key;
    const nlohmann::ordered_json summary = run_simulation(sc, ro);
    if (sc.plots && !no_plots && ro.write_log) run_python("plot_sim.py", "'" + sc.out_dir + "'");
    if (json) {
      std::cout << summary.dump(2) << std::endl;
    } else {
      std::printf("%s: %.0f s simulated (%.2f orbits) in %.2f s wall, %.0fx real time\n",
                  sc.name.c_str(), summary["sim_time_s"].get<double>(), summary["orbits"].get<double>(),
                  summary["wall_time_s"].get<double>(), summary["speed_factor"].get<double>());
      std::printf("final rate %.4f deg/s, avg coil power %.3f mW, board %.1f mW, mode %s\n",
                  summary["final_rate_deg_s"].get<double>(), summary["avg_power_mW"].get<double>(),
                  summary["avg_board_power_mW"].get<double>(),
                  summary["final_mode"].get<std::string>().c_str());
      std::printf("outputs: %s\n", sc.out_dir.c_str());
    }
    return 0;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "adcs_sim: scenario error:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adcs_sim: %s\n", e.what());
    return 1;
  }
}
