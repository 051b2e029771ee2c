#include "tools/sim/runner/sensor_config_writer.hpp"

#include "tools/sim/runner/text_output.hpp"

namespace lrodom::sim {
namespace {

void print_extrinsic(TextOutput& out, const Eigen::Isometry3d& sensor_to_body) {
  const Eigen::Vector3d t = sensor_to_body.translation();
  const Eigen::Quaterniond q(sensor_to_body.linear());
  out.print("    extrinsic:  # sensor -> body (IMU) frame: p_body = q * p_sensor + translation\n");
  // Every digit a double holds: the file is the simulated mount itself, so that the daemon and
  // the benches process a run with the mount it was made with (a quaternion rounded to 9
  // decimals, 1e-9 rad off, moved the fusion on `tunnel` seed 1 from 0.343 to 2.558 m).
  out.print("      translation: [%.17g, %.17g, %.17g]\n", t.x(), t.y(), t.z());
  out.print("      rotation_wxyz: [%.17g, %.17g, %.17g, %.17g]\n", q.w(), q.x(), q.y(), q.z());
}

std::string ip_text(const Ipv4Address& ip) {
  return std::to_string(ip[0]) + "." + std::to_string(ip[1]) + "." + std::to_string(ip[2]) + "." +
         std::to_string(ip[3]);
}

}  // namespace

void write_sensor_config(const Scenario& scenario, const std::string& path) {
  TextOutput out(path);
  out.print("# lrodomd sensors for the simulated run '%s' (seed %llu), written by lrodom-sim.\n",
            scenario.name.c_str(), static_cast<unsigned long long>(scenario.seed));
  out.print("sensors:\n");

  const LidarSetup& lidar = scenario.lidar;
  out.print("  lidar:\n");
  out.print("    model: vlp16\n");
  out.print("    return_mode: strongest\n");
  out.print("    source_address: %s\n", ip_text(lidar.source.ip).c_str());
  out.print("    data_port: %u\n", lidar.data_destination.port);
  out.print("    position_port: %u\n", lidar.position_destination.port);
  out.print("    rpm: %.1f\n", lidar.sim.rpm);
  out.print("    cut_azimuth_deg: 0\n");
  // A sensor fed PPS and GPRMC keeps UTC; otherwise its clock runs free and is mapped.
  out.print("    clock: %s\n", lidar.gps ? "pps" : "free");
  print_extrinsic(out, lidar.body_from_lidar);

  out.print("  can:\n");
  out.print("    - interface: %s\n", scenario.can_interface.c_str());
  out.print("      bit_rate: %u\n", scenario.can_bit_rate_bps);

  const RadarConfig& radar = scenario.radar.config;
  out.print("  radar:\n");
  out.print("    type: smartmicro\n");
  out.print("    interface: %s\n", scenario.can_interface.c_str());
  out.print("    layout: v5\n");
  out.print("    base_id: 0x%03X\n", radar.base_id);
  out.print("    cycle_rate_hz: %.3f\n", radar.cycle_rate_hz);
  out.print("    # measurement to its list being queued on the bus; bus waits come on top\n");
  out.print("    latency_ms: %.3f\n", static_cast<double>(radar.frame_ready_delay_ns) * 1e-6);
  print_extrinsic(out, radar.radar_in_body);

  const ImuSetup& imu = scenario.imu;
  out.print("  imu:\n");
  out.print("    type: xsens-mti\n");
  out.print("    interface: %s\n", scenario.can_interface.c_str());
  out.print("    rate_hz: %.1f\n", imu.config.rate_hz);
  out.print("    sends_sample_time: true\n");
  out.print(
      "    ids: {sample_time: 0x%03X, group_counter: 0x%03X, status_word: 0x%03X, "
      "quaternion: 0x%03X, rate_of_turn: 0x%03X, acceleration: 0x%03X}\n",
      imu.sample_time_id, imu.group_counter_id, imu.status_word_id, imu.quaternion_id,
      imu.rate_of_turn_id, imu.acceleration_id);
  out.print("    # sample instant to its group being queued on the bus\n");
  out.print("    latency_ms: %.3f\n", static_cast<double>(imu.frame_ready_delay_ns) * 1e-6);
  print_extrinsic(out, Eigen::Isometry3d::Identity());
  out.close();
}

}  // namespace lrodom::sim
