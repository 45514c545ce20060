# ./adcs montecarlo SCENARIO.toml --runs N [--jobs J] [--shard i/K] [--seed S] [--out DIR]
# ./adcs montecarlo --merge DIR... [--out DIR]
# Monte Carlo campaign over the scenario's [[dispersions]]: per-run summaries, aggregated
# statistics (stats.json, stats.csv) and histograms. docs/SCENARIOS.md "Monte Carlo".
adcs_montecarlo() {
  local bin="$ROOT/build/host-release/host_sim/app/adcs_montecarlo"
  # shellcheck source=scripts/cmd_sim.sh
  source "$ROOT/scripts/cmd_sim.sh"
  adcs_build_sim_target adcs_montecarlo
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  "$bin" "$@"
}
