#include "host_sim/app/montecarlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "host_sim/app/sim_common.hpp"
#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/random.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {
namespace {

using Json = nlohmann::ordered_json;
constexpr int kBins = 10;

std::string run_dir(const std::string& out, int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run_%05d", i);
  return out + "/runs/" + buf;
}

bool is_timing(const std::string& k) { return k == "wall_time_s" || k == "speed_factor" || k == "cpu_time_s"; }

/// Numeric metrics of one summary: arrays flattened to name[i], objects to name.key (nested
/// blocks such as attitude_error_deg.sunlit.p95 or pointing_error_deg.eclipse.two_sigma).
void add_metric(const std::string& name, const Json& v, int depth, std::map<std::string, double>& out,
                std::vector<std::string>& order) {
  if (v.is_number()) {
    if (out.count(name) == 0) order.push_back(name);
    out[name] = v.get<double>();
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].is_number()) add_metric(name + "[" + std::to_string(i) + "]", v[i], depth, out, order);
  } else if (v.is_object() && depth < 3) {
    for (const auto& [k, x] : v.items()) add_metric(name + "." + k, x, depth + 1, out, order);
  }
}

void numeric_metrics(const Json& s, std::map<std::string, double>& out, std::vector<std::string>& order) {
  for (const auto& [k, v] : s.items()) {
    if (k != "run") add_metric(k, v, 0, out, order);
  }
}

double percentile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Json describe(const std::vector<double>& v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  Json j;
  j["n"] = v.size();
  j["mean"] = mean;
  j["std"] = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  j["min"] = s.front();
  j["p50"] = percentile(s, 0.50);
  j["p95"] = percentile(s, 0.95);
  j["max"] = s.back();
  return j;
}

Json histogram(const std::vector<double>& v) {
  const double lo = *std::min_element(v.begin(), v.end());
  const double hi = *std::max_element(v.begin(), v.end());
  const double w = hi > lo ? (hi - lo) / kBins : 1.0;
  std::vector<int> counts(kBins, 0);
  for (double x : v) {
    int b = static_cast<int>(std::floor((x - lo) / w));
    counts[static_cast<std::size_t>(std::clamp(b, 0, kBins - 1))]++;
  }
  std::vector<double> edges;
  for (int i = 0; i <= kBins; ++i) edges.push_back(lo + i * w);
  return Json{{"edges", edges}, {"counts", counts}};
}

Json strip_timing(Json s) {
  s.erase("wall_time_s");
  s.erase("speed_factor");
  s.erase("cpu_time_s");
  return s;
}

}  // namespace

int run_campaign(const CampaignOptions& o) {
  LoadOptions base;
  base.overrides = o.overrides;
  const Scenario nominal = load_scenario(o.scenario, base);
  const std::uint64_t campaign_seed = o.seed_set ? o.seed : nominal.seed;
  make_dirs(o.out_dir + "/runs");
  {
    Json c;
    c["scenario"] = o.scenario;
    c["campaign_seed"] = campaign_seed;
    c["runs"] = o.runs;
    c["overrides"] = o.overrides;
    c["dispersions"] = Json::array();
    for (const Dispersion& d : nominal.dispersions)
      c["dispersions"].push_back({{"key", d.key}, {"dist", d.dist}, {"min", d.min}, {"max", d.max}, {"sigma", d.sigma}});
    const std::string tmp = o.out_dir + "/campaign.json.tmp" + std::to_string(o.shard);
    write_json(tmp, c);
    std::filesystem::rename(tmp, o.out_dir + "/campaign.json");
  }
  std::vector<int> mine;
  for (int i = 0; i < o.runs; ++i)
    if (i % o.shards == o.shard) mine.push_back(i);
  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0}, done{0};
  std::mutex io;
  auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size()) return;
      const int i = mine[k];
      try {
        LoadOptions lo = base;
        lo.disperse = true;
        lo.dispersion_seed = run_seed(campaign_seed, static_cast<std::uint64_t>(i));
        Scenario s = load_scenario(o.scenario, lo);
        s.seed = lo.dispersion_seed;
        RunOptions ro;
        ro.out_dir = run_dir(o.out_dir, i);
        ro.write_log = o.keep_logs;
        ro.progress = false;
        make_dirs(ro.out_dir);
        Json summary = run_simulation(s, ro);
        summary["run"]["index"] = i;
        write_json(ro.out_dir + "/summary.json", summary);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "adcs_montecarlo: run %d failed: %s\n", i, e.what());
        ++failed;
      }
      const int d = ++done;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "  run %d/%zu done\n", d, mine.size());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return failed.load();
}

std::map<int, Json> collect_runs(const std::vector<std::string>& dirs) {
  std::map<int, Json> runs;
  for (const std::string& d : dirs) {
    const std::filesystem::path p = std::filesystem::path(d) / "runs";
    if (!std::filesystem::is_directory(p)) throw std::runtime_error("no runs/ folder in " + d);
    std::vector<std::filesystem::path> entries;
    for (const auto& e : std::filesystem::directory_iterator(p)) entries.push_back(e.path());
    std::sort(entries.begin(), entries.end());
    for (const auto& e : entries) {
      std::ifstream f(e / "summary.json");
      if (!f) continue;  // run still going or failed
      Json s = Json::parse(f);
      const int i = s["run"]["index"].get<int>();
      auto it = runs.find(i);
      if (it != runs.end() && strip_timing(it->second) != strip_timing(s)) {
        throw std::runtime_error("run " + std::to_string(i) + " differs between folders (" + e.string() + ")");
      }
      runs[i] = s;
    }
  }
  return runs;
}

Json aggregate(const std::map<int, Json>& runs) {
  std::map<std::string, std::vector<double>> values;
  std::vector<std::string> order;
  for (const auto& [i, s] : runs) {
    std::map<std::string, double> m;
    std::vector<std::string> ord;
    numeric_metrics(s, m, ord);
    for (const std::string& k : ord) {
      if (values.count(k) == 0) order.push_back(k);
      values[k].push_back(m[k]);
    }
  }
  Json out;
  out["runs"] = runs.size();
  std::vector<int> idx;
  for (const auto& kv : runs) idx.push_back(kv.first);
  out["run_indices"] = idx;
  Json stats = Json::object(), hist = Json::object(), timing = Json::object();
  for (const std::string& k : order) {
    if (is_timing(k)) {
      timing[k] = describe(values[k]);
      continue;
    }
    stats[k] = describe(values[k]);
    hist[k] = histogram(values[k]);
  }
  out["stats"] = stats;
  out["histograms"] = hist;
  out["timing"] = timing;
  return out;
}

void write_stats(const std::string& dir, const Json& st) {
  write_json(dir + "/stats.json", st);
  std::ofstream f(dir + "/stats.csv");
  f << "metric,n,mean,std,min,p50,p95,max\n";
  char buf[256];
  for (const auto& block : {"stats", "timing"}) {
    for (const auto& [k, v] : st[block].items()) {
      std::snprintf(buf, sizeof buf, "%s,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", k.c_str(), v["n"].get<int>(),
                    v["mean"].get<double>(), v["std"].get<double>(), v["min"].get<double>(),
                    v["p50"].get<double>(), v["p95"].get<double>(), v["max"].get<double>());
      f << buf;
    }
  }
  if (!f) throw std::runtime_error("cannot write " + dir + "/stats.csv");
}

}  // namespace adcs::sim
