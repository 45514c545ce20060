#include "host_sim/scenario/dispersion.hpp"

#include <cmath>
#include <cstdio>

#include "host_sim/scenario/random.hpp"

namespace adcs::sim {
namespace {

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s(buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::vector<double> nominal_values(const toml::table& root, const Dispersion& d, const std::string& file) {
  const toml::node* n = root.at_path(d.key).node();
  if (n == nullptr) {
    if (d.dist == "attitude") return {1.0, 0.0, 0.0, 0.0};
    throw ScenarioError(file + ": dispersion key '" + d.key + "' is not set in the scenario");
  }
  if (n->is_number()) return {n->value<double>().value_or(0.0)};
  std::vector<double> v;
  if (const toml::array* a = n->as_array()) {
    for (const toml::node& e : *a) {
      if (!e.is_number()) throw_at(n, file, d.key, "dispersion target must be numbers");
      v.push_back(e.value<double>().value_or(0.0));
    }
    return v;
  }
  throw_at(n, file, d.key, "dispersion target must be a number or an array of numbers");
}

}  // namespace

std::vector<Dispersion> read_dispersions(TomlReader& r, const toml::table& root) {
  std::vector<Dispersion> out;
  if (!r.has("dispersions")) return out;
  const toml::array* arr = root.at_path("dispersions").as_array();
  if (arr == nullptr || !arr->is_array_of_tables()) {
    r.fail("dispersions", "expected an array of tables ([[dispersions]])");
  }
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string p = "dispersions[" + std::to_string(i) + "].";
    Dispersion d;
    d.key = r.string(p + "key", "");
    d.dist = r.string(p + "dist", "");
    if (d.key.empty()) r.fail("dispersions[" + std::to_string(i) + "]", "needs key = \"table.key\"");
    if (d.dist == "uniform") {
      d.min = r.number(p + "min", 0.0);
      d.max = r.number(p + "max", 0.0);
      if (!(d.max >= d.min)) r.fail(p + "max", "must be >= min");
    } else if (d.dist == "normal") {
      d.sigma = r.number(p + "sigma", 0.0);
      if (!(d.sigma >= 0.0)) r.fail(p + "sigma", "must be >= 0");
    } else if (d.dist != "attitude") {
      r.fail(p + "dist", "expected \"uniform\", \"normal\" or \"attitude\"");
    }
    out.push_back(d);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> apply_dispersions(
    toml::table& root, const std::vector<Dispersion>& dispersions, std::uint64_t seed,
    const std::string& file) {
  Random rng(seed);
  std::vector<std::pair<std::string, std::string>> applied;
  for (const Dispersion& d : dispersions) {
    std::vector<double> v = nominal_values(root, d, file);
    const bool scalar = root.at_path(d.key).is_number();
    if (d.dist == "attitude") {
      // uniformly distributed rotation (Shoemake 1992, "Uniform random rotations")
      const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
      const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
      v = {b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
           b * std::sin(2 * M_PI * u3)};
    } else {
      for (double& x : v) x = d.dist == "uniform" ? rng.uniform(d.min, d.max) : x + d.sigma * rng.gauss();
    }
    std::string text;
    if (scalar && v.size() == 1) {
      text = fmt(v[0]);
      set_path(root, d.key, toml::value<double>(v[0]), file);
    } else {
      toml::array a;
      for (double x : v) a.push_back(x);
      text = "[";
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + fmt(v[i]);
      text += "]";
      set_path(root, d.key, std::move(a), file);
    }
    applied.emplace_back(d.key, text);
  }
  return applied;
}

}  // namespace adcs::sim
