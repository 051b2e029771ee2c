#include "tools/sim/runner/can_log_pass.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "tools/sim/radar/radar_geometry.hpp"
#include "tools/sim/radar/radar_simulator.hpp"
#include "tools/sim/runner/can_bus_arbiter.hpp"
#include "tools/sim/runner/imu_frames.hpp"
#include "tools/sim/runner/paced_clock.hpp"
#include "tools/sim/runner/text_output.hpp"
#include "tools/sim/wire/candump_writer.hpp"

namespace lrodom::sim {
namespace {

enum Node : std::size_t { kImuNode, kRadarNode, kNodes };

const char* kind_name(RadarTargetKind kind) noexcept {
  switch (kind) {
    case RadarTargetKind::kSurface:
      return "surface";
    case RadarTargetKind::kGhost:
      return "ghost";
    case RadarTargetKind::kClutter:
      return "clutter";
  }
  return "?";
}

class RadarLabels {
 public:
  explicit RadarLabels(const std::string& dir)
      : cycles_(dir + "/radar_cycles.csv"), targets_(dir + "/radar_targets.csv") {
    cycles_.print(
        "cycle,measurement_ns,targets,surface,on_moving,ghosts,clutter,radar_vx,radar_vy,"
        "radar_vz\n");
    targets_.print(
        "cycle,target,kind,moving,primitive_id,x,y,z,range_m,azimuth_rad,elevation_rad,"
        "radial_speed_mps\n");
  }

  // Writes the cycle's lines and adds its ghosts and clutter to the summary.
  void add(std::uint32_t cycle, core::TimeNs t, const Eigen::Vector3d& radar_velocity,
           const std::vector<RadarTargetTruth>& truth, CanPassSummary& summary) {
    std::size_t surface = 0, moving = 0, ghosts = 0, clutter = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const RadarTargetTruth& r = truth[i];
      surface += r.kind == RadarTargetKind::kSurface;
      moving += r.kind == RadarTargetKind::kSurface && r.moving;
      ghosts += r.kind == RadarTargetKind::kGhost;
      clutter += r.kind == RadarTargetKind::kClutter;
      targets_.print("%u,%zu,%s,%d,%u,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%.4f\n", cycle, i,
                     kind_name(r.kind), r.moving ? 1 : 0, r.primitive_id, r.position.x(),
                     r.position.y(), r.position.z(), r.range_m, r.azimuth_rad, r.elevation_rad,
                     r.radial_speed_mps);
    }
    summary.radar_ghosts += ghosts;
    summary.radar_clutter += clutter;
    cycles_.print("%u,%lld,%zu,%zu,%zu,%zu,%zu,%.5f,%.5f,%.5f\n", cycle, static_cast<long long>(t),
                  truth.size(), surface, moving, ghosts, clutter, radar_velocity.x(),
                  radar_velocity.y(), radar_velocity.z());
  }

  void close() {
    cycles_.close();
    targets_.close();
  }

 private:
  TextOutput cycles_;
  TextOutput targets_;
};

}  // namespace

CanPassSummary write_can_log(const Scenario& scenario, const std::string& can_log_path,
                             const std::string& labels_dir) {
  std::string error;
  std::optional<CandumpWriter> log =
      CandumpWriter::open(can_log_path, error, scenario.can_interface);
  if (!log) throw std::runtime_error(error);
  bool write_ok = true;
  CanBusArbiter bus(kNodes, scenario.can_bit_rate_bps,
                    [&](const drivers::can::CanFrame& f) { write_ok = write_ok && log->write(f); });
  RadarLabels labels(labels_dir);

  const ImuSetup& imu_setup = scenario.imu;
  ImuModel imu(imu_setup.config);
  PacedClock imu_clock(imu_setup.clock, imu.period_ns(), scenario.start_ns);

  const RadarConfig& radar_config = scenario.radar.config;
  RadarSimulator radar(radar_config, scenario.trajectory, scenario.world, &scenario.objects);
  PacedClock radar_clock(scenario.radar.clock, std::llround(1e9 / radar_config.cycle_rate_hz),
                         scenario.start_ns);

  CanPassSummary summary;
  std::vector<drivers::can::CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  const auto ready_of = [&](const PacedClock& c, core::TimeNs delay) {
    const core::TimeNs t = c.true_time();
    return t < scenario.end_ns ? t + delay : INT64_MAX;
  };
  for (;;) {
    const core::TimeNs imu_ready = ready_of(imu_clock, imu_setup.frame_ready_delay_ns);
    const core::TimeNs radar_ready = ready_of(radar_clock, radar_config.frame_ready_delay_ns);
    if (imu_ready == INT64_MAX && radar_ready == INT64_MAX) break;
    // Frames that start before the next frame can be queued are final.
    bus.send_until(std::min(imu_ready, radar_ready) - 1);
    if (imu_ready <= radar_ready) {
      const ImuMeasurement m = imu.measure(scenario.trajectory.state(imu_clock.true_time()));
      const auto group = encode_imu_group(m, imu_clock.sensor_time(),
                                          static_cast<std::uint16_t>(imu_clock.index()), imu_setup);
      for (const auto& f : group) bus.queue(kImuNode, imu_ready, f);
      ++summary.imu_samples;
      imu_clock.advance();
    } else {
      const core::TimeNs t = radar_clock.true_time();
      const std::uint32_t cycle = radar.cycles();
      radar.simulate_cycle(t, frames, truth);
      for (const auto& f : frames) bus.queue(kRadarNode, f.time_ns, f);
      const RadarMotion motion =
          radar_motion(scenario.trajectory.state(t), radar_config.radar_in_body);
      labels.add(cycle, t, motion.velocity, truth, summary);
      ++summary.radar_cycles;
      summary.radar_targets += truth.size();
      radar_clock.advance();
    }
  }
  bus.flush();
  if (!write_ok) throw std::runtime_error(std::string(log->error()));
  if (!log->close()) throw std::runtime_error(std::string(log->error()));
  labels.close();

  summary.frames = bus.frames_sent();
  summary.max_wait_ns = bus.max_wait_ns();
  const double span_s = core::to_seconds(scenario.end_ns - scenario.start_ns);
  if (span_s > 0) {
    summary.bus_load = static_cast<double>(bus.bits_sent()) /
                       static_cast<double>(scenario.can_bit_rate_bps) / span_s;
  }
  return summary;
}

}  // namespace lrodom::sim
