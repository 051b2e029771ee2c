#pragma once
// One simulation run, fully built: the world, the vehicle's motion, the dynamic scene and every
// sensor's configuration, ready for the ScenarioRunner. Built from a scenario YAML file by
// load_scenario (scenario_loader.hpp); tests may also fill one in code.
//
// Times are on the true time base, which is also the host clock of the recording computer: the
// capture and candump timestamps, the ground truth and the labels all use it. Each sensor's own
// clock (SensorClock) differs from it by an offset and a drift.
//
// A Scenario is not movable: the simulators keep references to its world and trajectory.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/lidar/lidar_simulator.hpp"
#include "tools/sim/motion/imu_model.hpp"
#include "tools/sim/motion/sensor_clock.hpp"
#include "tools/sim/motion/trajectory.hpp"
#include "tools/sim/radar/radar_config.hpp"
#include "tools/sim/scene/moving_objects.hpp"
#include "tools/sim/scene/smoke_field.hpp"
#include "tools/sim/wire/pcap_writer.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

// The LiDAR packets whose first firing lies in [begin_ns, end_ns) are left out of the capture:
// the paper's protocol for simulating a blinded LiDAR.
struct TimeWindow {
  core::TimeNs begin_ns = 0;
  core::TimeNs end_ns = 0;
  bool contains(core::TimeNs t) const noexcept { return t >= begin_ns && t < end_ns; }
};

struct LidarSetup {
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();  // sensor -> body
  LidarSimConfig sim;  // sim.start_ns, sim.clock and sim.seed are set by the loader
  UdpEndpoint source{{192, 168, 1, 201}, 2368};
  UdpEndpoint data_destination{{255, 255, 255, 255}, 2368};
  UdpEndpoint position_destination{{255, 255, 255, 255}, 8308};
  MacAddress mac{0x60, 0x76, 0x88, 0x00, 0x00, 0x01};  // Velodyne's OUI 60:76:88
  // Capture time = send time + latency_ns + |N(0, jitter_ns)|, kept in send order.
  core::TimeNs latency_ns = 150'000;
  core::TimeNs jitter_ns = 40'000;
  bool position_packets = true;  // one per second of the sensor clock, on position_destination
  bool gps = false;              // position packets carry PPS lock and a GPRMC sentence
  double reference_latitude_deg = 0.0;  // world origin, for the GPRMC sentence
  double reference_longitude_deg = 0.0;
  std::vector<TimeWindow> deleted;  // packets left out, see TimeWindow
};

struct RadarSetup {
  RadarConfig config;  // config.seed is set by the loader
  SensorClock clock;   // paces the cycles: one every 1 / cycle_rate_hz of the radar's time
};

struct ImuSetup {
  ImuConfig config;   // config.seed is set by the loader
  SensorClock clock;  // paces the samples and gives the sample-time field
  // Ids of the MTi's output frames (its defaults).
  std::uint32_t sample_time_id = 0x005;
  std::uint32_t group_counter_id = 0x006;
  std::uint32_t status_word_id = 0x011;
  std::uint32_t quaternion_id = 0x021;
  std::uint32_t rate_of_turn_id = 0x032;
  std::uint32_t acceleration_id = 0x034;
  // From the sample instant to its group being queued on the bus.
  core::TimeNs frame_ready_delay_ns = 800'000;
};

struct Scenario {
  std::string name;
  std::uint64_t seed = 1;
  core::TimeNs start_ns = 0;  // true time at which the run (and the trajectory) starts
  core::TimeNs end_ns = 0;    // the run stops here (start + duration)

  World world;
  Trajectory trajectory;
  MovingObjects objects;
  SmokeField smoke;

  LidarSetup lidar;
  RadarSetup radar;
  ImuSetup imu;

  std::string can_interface = "can0";
  std::uint32_t can_bit_rate_bps = 1'000'000;
  double groundtruth_rate_hz = 200.0;
  double object_label_rate_hz = 100.0;

  // The fully resolved scenario as YAML text (seed and duration included), written out as
  // scenario.yaml so that the run can be repeated from it alone.
  std::string resolved_yaml;

  Scenario(World world_in, Trajectory trajectory_in)
      : world(std::move(world_in)), trajectory(std::move(trajectory_in)) {}
  Scenario(const Scenario&) = delete;
  Scenario& operator=(const Scenario&) = delete;
};

}  // namespace lrodom::sim
