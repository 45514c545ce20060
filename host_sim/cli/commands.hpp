// Subcommands of `adcs_model` (./adcs model): each adds its options to a CLI11 sub-app and,
// once parsed, computes a JSON object. Errors: UsageError / ModelError (cli_common.hpp).
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace adcs::cli {

struct Sgp4Options {
  std::string line1, line2;
  std::vector<double> tsince_min;
};
CLI::App* add_sgp4_command(CLI::App& app, Sgp4Options& o);
nlohmann::ordered_json run_sgp4(const Sgp4Options& o);

struct IgrfOptions {
  double year = 0.0;
  double colat_deg = 0.0, lon_deg = 0.0, radius_km = 0.0;  // geocentric input
  double lat_deg = 0.0, alt_km = 0.0;                       // geodetic input (with lon_deg)
  int max_degree = 13;
  std::string precision = "double";
  // set after parsing (which input form was given)
  CLI::Option *colat = nullptr, *radius = nullptr, *lat = nullptr, *alt = nullptr, *lon = nullptr;
};
CLI::App* add_igrf_command(CLI::App& app, IgrfOptions& o);
nlohmann::ordered_json run_igrf(const IgrfOptions& o);

struct SunOptions {
  std::string utc;
};
CLI::App* add_sun_command(CLI::App& app, SunOptions& o);
nlohmann::ordered_json run_sun(const SunOptions& o);

struct EclipseOptions {
  std::string utc;
  std::vector<double> r_km;
};
CLI::App* add_eclipse_command(CLI::App& app, EclipseOptions& o);
nlohmann::ordered_json run_eclipse(const EclipseOptions& o);

}  // namespace adcs::cli
