// adcs_model — command-line access to the onboard environment models (issue B, ./adcs model):
// SGP4, IGRF-14, Sun and eclipse, the same flight code the boards run, answering in JSON.
//
// Exit status: 0 ok, 2 bad input (unknown option, malformed TLE, bad number, date out of
// range; reason on stderr), 3 the model refuses well-formed input (deep-space TLE, SGP4
// initialisation error). Host tool: exceptions carry the errors to main().
#include <iostream>
#include <string>

#include "host_sim/cli/cli_common.hpp"
#include "host_sim/cli/commands.hpp"

namespace {

constexpr const char* kFooter =
    "Output is always JSON on stdout (one line; --pretty indents it); errors go to stderr.\n"
    "  --json is accepted and changes nothing.\n"
    "Exit status: 0 ok; 2 bad input (unknown option, malformed TLE - the message names the\n"
    "  TLE field -, bad number, date or year out of range); 3 model cannot handle the input\n"
    "  (deep-space TLE, SGP4 initialisation error).\n"
    "Frames: N = TEME (docs/FRAMES.md). Run './adcs model SUBCOMMAND --help' for each shape.\n"
    "Examples:\n"
    "  ./adcs model sgp4 --line1 \"1 32788U ...\" --line2 \"2 32788 ...\" --tsince 0,10,97\n"
    "  ./adcs model igrf --year 2020 --colat-deg 15 --lon-deg 90 --radius-km 6700\n"
    "  ./adcs model igrf --year 2026.5 --lat-deg 57 --lon-deg 10 --alt-km 630 --max-degree 10\n"
    "  ./adcs model sun --utc 2026-03-20T12:00:00Z\n"
    "  ./adcs model eclipse --utc 2026-03-20T12:00:00Z --r-km=-7000,0,0";

}  // namespace

int main(int argc, char** argv) {
  using namespace adcs::cli;
  CLI::App app("adcs model: onboard environment models (SGP4, IGRF-14, Sun, eclipse) as JSON",
               "adcs model");
  app.footer(kFooter);
  app.require_subcommand(1);
  app.fallthrough();
  bool pretty = false;
  app.add_flag("--pretty", pretty, "indent the JSON output");
  app.add_flag("--json", "JSON output (the default and only format)");

  Sgp4Options sgp4;
  IgrfOptions igrf;
  SunOptions sun;
  EclipseOptions eclipse;
  CLI::App* c_sgp4 = add_sgp4_command(app, sgp4);
  CLI::App* c_igrf = add_igrf_command(app, igrf);
  CLI::App* c_sun = add_sun_command(app, sun);
  CLI::App* c_eclipse = add_eclipse_command(app, eclipse);

  // CLI11 reports a misspelt subcommand only as "A subcommand is required": name it.
  const auto is_sub = [&](const std::string& a) {
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->check_name(a)) return true;
    }
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_sub(argv[1])) {
    std::cerr << "adcs model: unknown subcommand '" << argv[1]
              << "' (sgp4, igrf, sun, eclipse)\n  run './adcs model --help'\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "adcs model: " << e.what() << "\n  run './adcs model --help'\n";
    return kExitBadInput;
  }

  try {
    nlohmann::ordered_json out;
    if (c_sgp4->parsed()) {
      out = run_sgp4(sgp4);
    } else if (c_igrf->parsed()) {
      out = run_igrf(igrf);
    } else if (c_sun->parsed()) {
      out = run_sun(sun);
    } else if (c_eclipse->parsed()) {
      out = run_eclipse(eclipse);
    }
    std::cout << out.dump(pretty ? 2 : -1) << "\n";
  } catch (const UsageError& e) {
    std::cerr << "adcs model: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "adcs model: " << e.what() << "\n";
    return kExitModel;
  }
  return kExitOk;
}
