#include "host_sim/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/scenario/dispersion.hpp"
#include "host_sim/scenario/toml_reader.hpp"

namespace adcs::sim {
namespace {

toml::table parse_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw ScenarioError((src.path ? *src.path : path) + ":" + std::to_string(src.begin.line) + ":" +
                        std::to_string(src.begin.column) + ": " + std::string(e.description()));
  }
}

void read_run(TomlReader& r, Scenario& s) {
  s.name = r.string("scenario.name", s.name);
  s.description = r.string("scenario.description", "");
  s.duration_s = r.positive("sim.duration_s", s.duration_s);
  s.seed = static_cast<std::uint64_t>(r.integer("sim.seed", 1));
  s.realtime_factor = r.number("sim.realtime", 0.0);
  if (s.realtime_factor < 0.0) r.fail("sim.realtime", "must be >= 0 (0 = as fast as possible)");
  s.boards = r.strings("sim.boards", {});
  for (std::size_t i = 0; i < s.boards.size(); ++i) {
    if (s.boards[i] != "adcs1" && s.boards[i] != "adcs2") r.fail("sim.boards", "boards are \"adcs1\" and \"adcs2\"");
    for (std::size_t j = 0; j < i; ++j)
      if (s.boards[j] == s.boards[i]) r.fail("sim.boards", "board listed twice");
  }
  s.integrator.max_angle_per_substep = r.positive("sim.max_angle_per_substep_rad", 0.1);
  s.integrator.max_substeps = r.integer("sim.max_substeps", 2000);
}

void read_orbit(TomlReader& r, Scenario& s) {
  const std::string model = r.string("orbit.model", "sgp4");
  if (model == "sgp4") s.env.orbit = OrbitKind::kSgp4;
  else if (model == "j2") s.env.orbit = OrbitKind::kJ2;
  else r.fail("orbit.model", "expected \"sgp4\" or \"j2\"");
  const std::vector<std::string> tle = r.strings("orbit.tle", {});
  if (tle.size() != 2) {
    if (r.has("orbit.tle")) r.fail("orbit.tle", "expected [line1, line2]");
    throw ScenarioError(r.file() + ": key 'orbit.tle': required (two TLE lines)");
  }
  s.env.tle_line1 = tle[0];
  s.env.tle_line2 = tle[1];
  try {
    (void)parse_tle_or_throw(tle[0], tle[1]);
  } catch (const std::invalid_argument& e) {
    r.fail("orbit.tle", e.what());
  }
  s.env.start_utc = r.string("orbit.start_utc", "");
}

void read_environment(TomlReader& r, Scenario& s) {
  EnvConfig& e = s.env;
  e.sun_period_s = r.positive("environment.sun_period_s", e.sun_period_s);
  e.albedo_period_s = r.number("environment.albedo_period_s", e.albedo_period_s);
  const std::string alb = r.string("environment.albedo", "grid");
  if (alb == "grid") e.albedo_model = AlbedoKind::kGrid;
  else if (alb == "face") e.albedo_model = AlbedoKind::kFace;
  else r.fail("environment.albedo", "expected \"grid\" or \"face\"");
  const std::vector<double> cap = r.numbers("environment.albedo_cap_grid", 2, {24, 48});
  e.albedo_rings = static_cast<int>(cap[0]);
  e.albedo_sectors = static_cast<int>(cap[1]);
  if (e.albedo_rings < 1 || e.albedo_sectors < 3) r.fail("environment.albedo_cap_grid", "needs >= [1, 3] cells");
  ReflectivityConfig& rc = e.reflectivity;
  rc.variation = r.number("environment.albedo_variation", rc.variation);
  if (!(rc.variation >= 0 && rc.variation <= 0.5)) r.fail("environment.albedo_variation", "must be in [0, 0.5]");
  rc.patches = static_cast<int>(r.integer("environment.albedo_patches", rc.patches));
  if (rc.patches < 0 || rc.patches > 1000) r.fail("environment.albedo_patches", "must be in [0, 1000]");
  rc.patch_radius_deg = r.positive("environment.albedo_patch_radius_deg", rc.patch_radius_deg);
  rc.uniform = r.number("environment.albedo_uniform", rc.uniform);
  if (rc.uniform > 1.0) r.fail("environment.albedo_uniform", "must be <= 1 (< 0: the map)");
  const std::vector<double> g = r.numbers("environment.albedo_grid", 2, {36, 72});
  e.albedo_lat_cells = static_cast<int>(g[0]);
  e.albedo_lon_cells = static_cast<int>(g[1]);
  if (e.albedo_lat_cells < 2 || e.albedo_lon_cells < 3) r.fail("environment.albedo_grid", "needs >= [2, 3] cells");
  e.albedo_reflectivity = r.number("environment.albedo_reflectivity", e.albedo_reflectivity);
  if (!(e.albedo_reflectivity >= 0 && e.albedo_reflectivity <= 1)) r.fail("environment.albedo_reflectivity", "must be in [0, 1]");
  e.density_ref = r.number("environment.density_ref_kg_m3", e.density_ref);
  if (e.density_ref < 0) r.fail("environment.density_ref_kg_m3", "must be >= 0");
  e.density_ref_alt = 1e3 * r.number("environment.density_ref_alt_km", e.density_ref_alt * 1e-3);
  e.density_scale_height = 1e3 * r.positive("environment.density_scale_height_km", e.density_scale_height * 1e-3);
  e.field_scale = r.number("environment.field_scale", 1.0);
}

void read_spacecraft(TomlReader& r, Scenario& s) {
  s.spacecraft_preset = r.string("spacecraft.preset", "aausat3");
  if (s.spacecraft_preset == "aausat3") s.spacecraft = aausat3_config();
  else if (s.spacecraft_preset == "seed_e4") s.spacecraft = seed_e4_config();
  else r.fail("spacecraft.preset", "expected \"aausat3\" or \"seed_e4\"");
  SpacecraftConfig& c = s.spacecraft;
  c.mass = r.positive("spacecraft.mass_kg", c.mass);
  if (r.has("spacecraft.inertia_kg_m2")) {
    const std::vector<double> j = r.numbers("spacecraft.inertia_kg_m2", 6, {});
    c.inertia_B << j[0], j[3], j[4], j[3], j[1], j[5], j[4], j[5], j[2];
  }
  s.inertia_error = r.vec3("spacecraft.inertia_error", s.inertia_error);
  c.residual_dipole_B = r.vec3("spacecraft.residual_dipole_Am2", c.residual_dipole_B);
  c.permanent_magnet_B = r.vec3("spacecraft.permanent_magnet_Am2", c.permanent_magnet_B);
  c.drag_coefficient = r.number("spacecraft.drag_coefficient", c.drag_coefficient);
  const std::string srp = r.string("spacecraft.srp_model", c.srp_model == SrpModel::kOptical ? "optical" : "crk");
  if (srp == "optical") c.srp_model = SrpModel::kOptical;
  else if (srp == "crk") c.srp_model = SrpModel::kSeedCrk;
  else r.fail("spacecraft.srp_model", "expected \"optical\" or \"crk\"");
  c.srp_crk = r.number("spacecraft.srp_crk", c.srp_crk);
  c.atmosphere_corotates = r.boolean("spacecraft.atmosphere_corotates", c.atmosphere_corotates);
  try {
    validate(c);
    SpacecraftConfig truth = c;
    truth.inertia_B = truth_inertia(s);
    validate(truth);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.file() + ": [spacecraft]: " + e.what());
  }
}

void read_initial(TomlReader& r, Scenario& s) {
  const std::vector<double> q = r.numbers("initial.q_BN", 4, {1, 0, 0, 0});
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0.5 && n < 1.5)) r.fail("initial.q_BN", "expected a unit quaternion [w, x, y, z]");
  s.q_BN = math::Quatd(q[0] / n, q[1] / n, q[2] / n, q[3] / n);
  s.omega_BN_B = r.vec3("initial.omega_BN_B_deg_s", math::Vec3d::Zero()) * (M_PI / 180.0);
}

void read_devices(TomlReader& r, Scenario& s) {
  SensorErrors& m = s.sensors;
  m.mag_bias_nT = r.vec3("sensors.magnetometer_bias_nT", m.mag_bias_nT);
  m.mag_noise_deg = r.number("sensors.magnetometer_noise_deg", m.mag_noise_deg);
  m.mag_noise_nT = r.number("sensors.magnetometer_noise_nT", m.mag_noise_nT);
  m.mag_misalignment_deg = r.vec3("sensors.magnetometer_misalignment_deg", m.mag_misalignment_deg);
  m.gyro_bias_deg_s = r.vec3("sensors.gyro_bias_deg_s", m.gyro_bias_deg_s);
  m.gyro_noise_deg_s = r.number("sensors.gyro_noise_deg_s", m.gyro_noise_deg_s);
  s.actuators.coil_temp_C = r.number("actuators.coil_temperature_C", s.actuators.coil_temp_C);
  if (!(s.actuators.coil_temp_C >= -60.0 && s.actuators.coil_temp_C <= 150.0))
    r.fail("actuators.coil_temperature_C", "must be in [-60, 150] degC");
  s.actuators.dipole_scale = r.vec3("actuators.dipole_scale", s.actuators.dipole_scale);
  for (const std::string& a : r.strings("actuators.coil_axes_lost", {})) {
    if (a != "x" && a != "y" && a != "z") r.fail("actuators.coil_axes_lost", "axes are \"x\", \"y\", \"z\"");
    s.actuators.axis_lost[a[0] - 'x'] = true;
  }
  s.detumble_enabled = r.boolean("firmware.detumble_enabled", s.detumble_enabled);
  s.start_mode = r.string("firmware.start_mode", s.start_mode);
  if (s.start_mode != "detumble" && s.start_mode != "boot") r.fail("firmware.start_mode", "expected \"detumble\" or \"boot\"");
  const std::string ctrl = r.string("firmware.bdot", "designed");
  if (ctrl == "designed") s.bdot_preset = BdotPreset::kDesigned;
  else if (ctrl == "seed") s.bdot_preset = BdotPreset::kSeed;
  else r.fail("firmware.bdot", "expected \"designed\" or \"seed\"");
  s.bdot_wc_rad_s = r.number("firmware.bdot_wc_rad_s", 0.0);
  s.pointing_kp = r.number("firmware.pointing_kp", 0.0);
  s.pointing_kd = r.number("firmware.pointing_kd", 0.0);
  if (r.has("firmware.pointing_ki_B")) {
    s.pointing_ki_B = r.vec3("firmware.pointing_ki_B", math::Vec3d::Zero());
    if (!(s.pointing_ki_B->minCoeff() >= 0.0 && s.pointing_ki_B->maxCoeff() <= 1e-6))
      r.fail("firmware.pointing_ki_B", "each in [0, 1e-6] N m/(rad s)");
  }
  if (!(s.pointing_kp >= 0.0 && s.pointing_kp <= 1e-3)) r.fail("firmware.pointing_kp", "must be in [0, 1e-3] N m/rad (0: the designed gain)");
  if (!(s.pointing_kd >= 0.0 && s.pointing_kd <= 1e-1)) r.fail("firmware.pointing_kd", "must be in [0, 0.1] N m s/rad (0: the designed gain)");
  s.pointing_law = r.string("firmware.pointing_law", s.pointing_law);
  if (s.pointing_law != "lqr" && s.pointing_law != "pd") r.fail("firmware.pointing_law", "expected \"lqr\" or \"pd\"");
  s.residual_dipole_estimation = r.boolean("firmware.residual_dipole_estimation", s.residual_dipole_estimation);
  s.albedo_compensation = r.string("firmware.albedo_compensation", s.albedo_compensation);
  if (s.albedo_compensation != "zonal" && s.albedo_compensation != "uniform" && s.albedo_compensation != "off")
    r.fail("firmware.albedo_compensation", "expected \"zonal\", \"uniform\" or \"off\"");
  s.mag_alignment = r.boolean("firmware.mag_alignment", s.mag_alignment);
  s.trust_sigma_deg = r.positive("firmware.trust_sigma_deg", s.trust_sigma_deg);
  if (!(s.bdot_wc_rad_s >= 0.0 && s.bdot_wc_rad_s <= 20000.0))
    r.fail("firmware.bdot_wc_rad_s", "must be in [0, 20000] rad/s (0: the preset's w_c)");
  s.detumble.threshold_deg_s = r.positive("detumble.threshold_deg_s", s.detumble.threshold_deg_s);
  s.detumble.hold_orbits = r.number("detumble.hold_orbits", s.detumble.hold_orbits);
  if (!(s.detumble.hold_orbits >= 0.0)) r.fail("detumble.hold_orbits", "must be >= 0");
  s.adcs1_board_mW = r.number("power.adcs1_board_mW", s.adcs1_board_mW);
  s.adcs2_board_mW = r.number("power.adcs2_board_mW", s.adcs2_board_mW);
}

void read_faults(TomlReader& r, const toml::table& root, Scenario& s) {
  if (!r.has("faults")) return;
  const toml::array* arr = root.at_path("faults").as_array();
  if (arr == nullptr || (!arr->empty() && !arr->is_array_of_tables())) r.fail("faults", "expected [[faults]] tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string p = "faults[" + std::to_string(i) + "].";
    Fault f;
    f.t_s = r.number(p + "t_s", 0.0);
    f.kind = r.string(p + "kind", "");
    f.target = r.string(p + "target", "");
    f.value = r.number(p + "value", 0.0);
    s.faults.push_back(f);
  }
}

void read_commands(TomlReader& r, const toml::table& root, Scenario& s) {
  if (!r.has("commands")) return;
  const toml::array* arr = root.at_path("commands").as_array();
  if (arr == nullptr || (!arr->empty() && !arr->is_array_of_tables())) r.fail("commands", "expected [[commands]] tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string p = "commands[" + std::to_string(i) + "].";
    Command c;
    c.t_s = r.number(p + "t_s", 0.0);
    c.name = r.string(p + "name", "");
    c.args = r.string(p + "args", "");
    c.value = r.number(p + "value", 0.0);
    c.board = r.string(p + "board", "");
    c.retry_until_s = r.number(p + "retry_until_s", c.t_s);
    if (c.name == "mode") {
      if (c.args != "pointing" && c.args != "detumble" && c.args != "standby" && c.args != "idle")
        r.fail(p + "args", "expected pointing, detumble, standby or idle");
    } else if (c.name == "point_ref") {
      if (!(c.value >= 1.0 && c.value <= 7.0)) r.fail(p + "value", "expected 1..7");
    } else {
      r.fail(p + "name", "expected \"mode\" or \"point_ref\"");
    }
    if (!(c.t_s >= 0.0)) r.fail(p + "t_s", "must be >= 0");
    s.commands.push_back(c);
  }
  std::stable_sort(s.commands.begin(), s.commands.end(), [](const Command& a, const Command& b) { return a.t_s < b.t_s; });
}

void read_outputs(TomlReader& r, Scenario& s) {
  s.out_dir = r.string("outputs.dir", s.out_dir);
  s.write_log = r.boolean("outputs.log", true);
  s.log_period_s = r.positive("outputs.log_period_s", 1.0);
  const double k = s.log_period_s / s.control_period_s;
  if (std::fabs(k - std::round(k)) > 1e-9) r.fail("outputs.log_period_s", "must be a multiple of 0.1 s");
  s.plots = r.boolean("outputs.plots", true);
}

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string f = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = f.rfind('.');
  return dot == std::string::npos ? f : f.substr(0, dot);
}

}  // namespace

math::Mat3d truth_inertia(const Scenario& s) {
  math::Mat3d j = s.spacecraft.inertia_B;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) j(a, b) *= std::sqrt((1.0 + s.inertia_error[a]) * (1.0 + s.inertia_error[b]));
  return j;
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
  toml::table root = parse_file(path);
  for (const std::string& o : options.overrides) apply_override(root, o);
  Scenario s;
  s.file = path;
  s.name = stem(path);
  {
    TomlReader pre(root, path);
    s.dispersions = read_dispersions(pre, root);
  }
  if (options.disperse) s.dispersed = apply_dispersions(root, s.dispersions, options.dispersion_seed, path);
  TomlReader r(root, path);
  (void)read_dispersions(r, root);  // marks the keys as known
  read_run(r, s);
  read_orbit(r, s);
  read_environment(r, s);
  read_spacecraft(r, s);
  read_initial(r, s);
  read_devices(r, s);
  read_faults(r, root, s);
  read_commands(r, root, s);
  read_outputs(r, s);
  r.check_unknown();
  return s;
}

}  // namespace adcs::sim
