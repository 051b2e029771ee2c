#include "tools/sim/scenario/sensor_builder.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/sim/scenario/sensor_seeds.hpp"
#include "tools/sim/wire/can_bus_clock.hpp"
#include "tools/sim/wire/xsens_encoder.hpp"

namespace lrodom::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

core::TimeNs to_ns(double value, double ns_per_unit) {
  return static_cast<core::TimeNs>(std::llround(value * ns_per_unit));
}

// Sensor -> body. rpy_deg: roll about x, pitch about y, yaw about z, applied as Rz * Ry * Rx; a
// positive pitch turns the sensor's x axis down (right-handed about y).
Eigen::Isometry3d read_extrinsic(YamlMap e, const std::vector<double>& translation,
                                 const std::vector<double>& rpy_deg) {
  const auto t = e.numbers("translation", translation, {3}, between(-100.0, 100.0, "m"),
                           "a translation [x, y, z]");
  const auto r = e.numbers("rpy_deg", rpy_deg, {3}, between(-360.0, 360.0, "deg"),
                           "angles [roll, pitch, yaw]");
  e.finish();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(r[2] * kRad, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(r[1] * kRad, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(r[0] * kRad, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return pose;
}

SensorClock read_clock(YamlMap c, double offset_ms, double drift_ppm, core::TimeNs start_ns) {
  SensorClock clock;
  clock.offset_ns = to_ns(c.number("offset_ms", offset_ms, between(-3.6e6, 3.6e6, "ms")), 1e6);
  clock.drift_ppm = c.number("drift_ppm", drift_ppm, between(-1000.0, 1000.0, "ppm"));
  clock.reference_ns = start_ns;
  c.finish();
  return clock;
}

void read_lidar(YamlMap l, Scenario& s) {
  LidarSetup& lidar = s.lidar;
  lidar.body_from_lidar = read_extrinsic(l.map("extrinsic"), {0.0, 0.0, 1.8}, {0.0, 0.0, 0.0});
  LidarSimConfig& sim = lidar.sim;
  sim.start_ns = s.start_ns;
  sim.seed = derive_seed(s.seed, SeedStream::kLidar);
  sim.rpm = l.number("rpm", 600.0, between(300.0, 1200.0, "rpm"));
  sim.azimuth_at_start_deg =
      l.number("azimuth_at_start_deg", 0.0, Range{0.0, 360.0, false, true, "deg"});
  sim.range_noise = l.boolean("range_noise", true);
  sim.range_noise_sigma_m = l.number("range_noise_sigma_m", 0.03, between(0.0, 1.0, "m"));
  sim.max_range_m = static_cast<float>(
      l.number("max_range_m", 100.0, Range{0.0, 131.0, true, false, "m (the 2 mm field's span)"}));
  sim.returns.dropouts = l.boolean("dropouts", true);
  sim.returns.dropout_scale = l.number("dropout_scale", 0.02, Range{0.0, 1.0, true, false});
  sim.returns.incidence_falloff = l.number("incidence_falloff", 0.3, between(0.0, 1.0));
  YamlMap clock = l.map("clock");
  sim.clock = read_clock(clock, 1.7, 12.0, s.start_ns);
  lidar.latency_ns = to_ns(l.number("latency_us", 150.0, between(0.0, 1e6, "us")), 1e3);
  lidar.jitter_ns = to_ns(l.number("jitter_us", 40.0, between(0.0, 1e6, "us")), 1e3);
  lidar.position_packets = l.boolean("position_packets", true);
  lidar.gps = l.boolean("gps", false);
  // A VLP-16 fed PPS and GPRMC sets its clock to UTC: a locked sensor has neither offset nor drift.
  if (lidar.gps && (sim.clock.offset_ns != 0 || sim.clock.drift_ppm != 0.0)) {
    clock.fail(clock.path(),
               "offset_ms and drift_ppm must be 0 with gps: true (PPS disciplines "
               "the sensor's clock)");
  }
  lidar.reference_latitude_deg =
      l.number("reference_latitude_deg", 0.0, between(-90.0, 90.0, "deg"));
  lidar.reference_longitude_deg =
      l.number("reference_longitude_deg", 0.0, between(-180.0, 180.0, "deg"));
  lidar.deleted.clear();
  for (YamlMap w : l.maps("deleted")) {
    const double begin = w.number("start_s", at_least(0.0, "s"));
    const double end = w.number("end_s", above(begin, "s (after start_s)"));
    lidar.deleted.push_back(
        TimeWindow{s.start_ns + to_ns(begin, 1e9), s.start_ns + to_ns(end, 1e9)});
    w.finish();
  }
  l.finish();
}

void read_radar(YamlMap r, Scenario& s) {
  RadarConfig& c = s.radar.config;
  c.seed = derive_seed(s.seed, SeedStream::kRadar);
  // Front bumper, tilted up a little so that the flat ground returns less.
  c.radar_in_body = read_extrinsic(r.map("extrinsic"), {0.9, 0.0, 0.2}, {0.0, -2.0, 0.0});
  c.cycle_rate_hz = r.number("cycle_rate_hz", 20.0, Range{0.0, 1000.0, true, false, "Hz"});
  c.azimuth_half_fov_rad =
      kRad * r.number("azimuth_half_fov_deg", 50.0, Range{0.0, 81.0, true, true, "deg"});
  c.elevation_half_fov_rad =
      kRad * r.number("elevation_half_fov_deg", 15.0, Range{0.0, 20.0, true, true, "deg"});
  c.min_range_m = r.number("min_range_m", 0.5, between(0.0, 327.0, "m"));
  c.max_range_m = r.number("max_range_m", 150.0,
                           Range{c.min_range_m, 327.0, true, false, "m (above min_range_m)"});
  c.azimuth_rays = static_cast<int>(r.integer("azimuth_rays", 96, 1, 4096));
  c.elevation_rays = static_cast<int>(r.integer("elevation_rays", 24, 1, 4096));
  c.max_targets = r.integer("max_targets", 128, 1, 255);
  c.range_resolution_m = r.number("range_resolution_m", 0.3, Range{0.0, 10.0, true, false, "m"});
  c.doppler_resolution_mps =
      r.number("doppler_resolution_mps", 0.1, Range{0.0, 10.0, true, false, "m/s"});
  c.max_targets_per_cell = r.integer("max_targets_per_cell", 3, 0, 255);
  c.bus_share = r.number("bus_share", 0.75, Range{0.0, 1.0, true, false});
  c.base_id = static_cast<std::uint32_t>(r.integer("base_id", 0x400, 0, 0x7FF - 255, true));
  c.power_at_1m_db = r.number("power_at_1m_db", 160.0, between(0.0, 400.0, "dB"));
  c.noise_floor_db = r.number("noise_floor_db", 60.0, between(0.0, 400.0, "dB"));
  c.min_snr_db = r.number("min_snr_db", 6.0, between(-50.0, 100.0, "dB"));
  c.noise_enabled = r.boolean("noise", true);
  c.range_sigma_per_m =
      r.number("range_sigma_per_m", 0.00215, between(0.0, 0.1, "m per m of range"));
  c.azimuth_sigma_rad = kRad * r.number("azimuth_sigma_deg", 0.5, between(0.0, 10.0, "deg"));
  c.elevation_sigma_rad = kRad * r.number("elevation_sigma_deg", 1.0, between(0.0, 10.0, "deg"));
  c.radial_speed_sigma_mps = r.number("radial_speed_sigma_mps", 0.05, between(0.0, 10.0, "m/s"));
  c.rcs_sigma_db = r.number("rcs_sigma_db", 2.0, between(0.0, 20.0, "dB"));
  c.clutter_fraction = r.number("clutter_fraction", 0.03, between(0.0, 0.5));
  c.clutter_max_speed_mps = r.number("clutter_max_speed_mps", 5.0, between(0.0, 100.0, "m/s"));
  c.ghost_fraction = r.number("ghost_fraction", 0.03, between(0.0, 0.5));
  c.min_ghost_wall_area_m2 = r.number("min_ghost_wall_area_m2", 20.0, at_least(0.0, "m^2"));
  c.ghost_loss_db = r.number("ghost_loss_db", 6.0, between(0.0, 100.0, "dB"));
  c.frame_ready_delay_ns =
      to_ns(r.number("frame_ready_delay_ms", 5.0, between(0.0, 1000.0, "ms")), 1e6);
  s.radar.clock = read_clock(r.map("clock"), 0.0, 25.0, s.start_ns);
  r.finish();
}

void read_imu(YamlMap m, Scenario& s) {
  ImuConfig& c = s.imu.config;
  c.seed = derive_seed(s.seed, SeedStream::kImu);
  // The vehicle's units run at 200 or 400 Hz. The period must be whole ticks of the MTi's 100 us
  // sample-time counter, as the sensor's own output rates are.
  c.rate_hz = m.number("rate_hz", 200.0, Range{0.0, 2000.0, true, false, "Hz"});
  const double ticks = 1e4 / c.rate_hz;
  if (std::abs(ticks - std::round(ticks)) > 1e-9) {
    m.fail(m.path_of("rate_hz"), m.text("rate_hz", "") +
                                     " is not allowed (10 kHz divided by a whole number of "
                                     "100 us ticks: 2000, 1000, 500, 400, 250, 200, 100 ...)");
  }
  c.noise = m.boolean("noise", true);
  c.gravity = m.number("gravity_mps2", kStandardGravity, between(9.7, 9.9, "m/s^2"));
  // Datasheet units; the bias walk is the in-run stability reached after 100 s (imu_model.hpp).
  const double g = kStandardGravity;
  ImuNoiseConfig& n = c.noise_config;
  const Range non_negative = at_least(0.0);
  n.gyro_noise_density = kRad * m.number("gyro_noise_density_dps_rthz", 0.007, non_negative);
  n.accel_noise_density = 1e-6 * g * m.number("accel_noise_density_ug_rthz", 60.0, non_negative);
  n.gyro_bias_random_walk =
      kRad / 3600.0 / 10.0 * m.number("gyro_bias_stability_dph", 8.0, non_negative);
  n.accel_bias_random_walk =
      1e-6 * g / 10.0 * m.number("accel_bias_stability_ug", 10.0, non_negative);
  n.gyro_initial_bias_sigma = kRad * m.number("gyro_initial_bias_sigma_dps", 0.05, non_negative);
  n.accel_initial_bias_sigma =
      1e-3 * g * m.number("accel_initial_bias_sigma_mg", 1.0, non_negative);
  s.imu.clock = read_clock(m.map("clock"), -3.1, -18.0, s.start_ns);
  s.imu.frame_ready_delay_ns =
      to_ns(m.number("frame_ready_delay_us", 800.0, between(0.0, 1e6, "us")), 1e3);

  YamlMap ids = m.map("ids");
  std::set<std::uint32_t> seen;
  const std::uint32_t radar_lo = s.radar.config.base_id;
  const std::uint32_t radar_hi = radar_lo + 255;
  const auto id = [&](const char* key, std::uint32_t fallback, std::uint32_t& out) {
    out = static_cast<std::uint32_t>(ids.integer(key, fallback, 0, 0x7FF, true));
    if (!seen.insert(out).second) {
      ids.fail(ids.path_of(key), ids.text(key, "") + " is not allowed (each IMU id distinct)");
    }
    if (out >= radar_lo && out <= radar_hi) {
      ids.fail(ids.path_of(key),
               ids.text(key, "") +
                   " is not allowed (outside the radar's ids, base_id .. base_id + 255)");
    }
  };
  id("sample_time", 0x005, s.imu.sample_time_id);
  id("group_counter", 0x006, s.imu.group_counter_id);
  id("status_word", 0x011, s.imu.status_word_id);
  id("quaternion", 0x021, s.imu.quaternion_id);
  id("rate_of_turn", 0x032, s.imu.rate_of_turn_id);
  id("acceleration", 0x034, s.imu.acceleration_id);
  ids.finish();
  m.finish();
}

// The radar's full list and the IMU's groups, at their worst-case frame lengths, must fit the bus:
// otherwise the nodes' queues would grow for the whole run and latency with them.
void check_bus_load(YamlMap& sensors, const Scenario& s) {
  const RadarConfig& r = s.radar.config;
  const double radar_bits =
      static_cast<double>(3 + 2 * r.max_targets) * worst_case_frame_bits(8) * r.cycle_rate_hz;
  unsigned group_bits = 0;
  const drivers::can::CanFrame group[] = {
      encode_xsens_sample_time(0),          encode_xsens_group_counter(0),
      encode_xsens_status_word(0),          encode_xsens_quaternion({1, 0, 0, 0}),
      encode_xsens_rate_of_turn({0, 0, 0}), encode_xsens_acceleration({0, 0, 0})};
  for (const drivers::can::CanFrame& f : group) {
    group_bits += worst_case_frame_bits(f.len);
  }
  const double imu_bits = group_bits * s.imu.config.rate_hz;
  const double load = (radar_bits + imu_bits) / s.can_bit_rate_bps;
  if (load >= 1.0) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "the radar (%.0f bit/s) and the IMU (%.0f bit/s) need %.0f %% of the bus at "
                  "worst: lower sensors.radar.max_targets or sensors.imu.rate_hz",
                  radar_bits, imu_bits, 100.0 * load);
    sensors.fail(sensors.path(), why);
  }
}

void read_can(YamlMap c, Scenario& s) {
  s.can_interface = c.text("interface", "can0");
  // Linux interface names hold at most 15 characters (IFNAMSIZ - 1).
  if (s.can_interface.empty() || s.can_interface.size() > 15) {
    c.fail(c.path_of("interface"),
           s.can_interface + " is not allowed (a name of 1..15 characters)");
  }
  s.can_bit_rate_bps =
      static_cast<std::uint32_t>(c.integer("bit_rate_bps", 1'000'000, 10'000, 1'000'000));
  c.finish();
}

}  // namespace

void read_sensors(YamlMap sensors, Scenario& s) {
  read_lidar(sensors.map("lidar"), s);
  YamlMap radar = sensors.map("radar");
  read_radar(radar, s);
  read_imu(sensors.map("imu"), s);
  read_can(sensors.map("can"), s);
  sensors.finish();
  s.radar.config.bus_bit_rate_bps = s.can_bit_rate_bps;
  try {
    validate(s.radar.config);
  } catch (const std::invalid_argument& e) {
    // validate() names its fields "radar.<field>"; the scenario's path adds the section.
    radar.fail(sensors.path(), e.what());
  }
  check_bus_load(sensors, s);
}

}  // namespace lrodom::sim
