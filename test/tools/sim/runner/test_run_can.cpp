// The CAN log of a run, read back with the project's candump reader and its radar and IMU
// decoders: IMU samples equal the trajectory's true rate and specific force within the CAN
// scaling, integrating them reproduces the ground truth, and the radar's static targets carry
// the Doppler of the sensor's own true velocity.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drivers/capture/candump_reader.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: this directory's fixture

struct Decoded {
  std::vector<core::ImuSample> imu;
  std::vector<core::RadarScan> radar;
  std::size_t frames = 0;
  core::TimeNs last_frame_ns = 0;
  bool in_order = true;
};

Decoded read_log(const std::string& path, const Scenario& s) {
  drivers::io::CanBusConfig config;
  config.radar = drivers::smartmicro::RadarCycleConfig{};
  config.radar->latency_ns = s.radar.config.frame_ready_delay_ns;
  config.imu = drivers::xsens::ImuSampleAssemblerConfig{};
  config.imu->latency_ns = s.imu.frame_ready_delay_ns;
  drivers::io::CanDispatcher dispatcher(config);
  const std::array<drivers::capture::CandumpBus, 1> buses = {{{"can0", 0}}};
  std::string error;
  auto reader = drivers::capture::CandumpReader::open(path, buses, error);
  EXPECT_TRUE(reader) << error;
  Decoded d;
  if (!reader) return d;
  drivers::can::CanFrame frame;
  while (reader->next(frame) == drivers::capture::CandumpReadStatus::kFrame) {
    ++d.frames;
    d.in_order = d.in_order && frame.time_ns >= d.last_frame_ns;
    d.last_frame_ns = frame.time_ns;
    switch (dispatcher.dispatch(frame)) {
      case drivers::io::DispatchOutcome::kImuSample:
        d.imu.push_back(dispatcher.imu_sample());
        break;
      case drivers::io::DispatchOutcome::kRadarScan:
        d.radar.push_back(dispatcher.radar_scan());
        break;
      case drivers::io::DispatchOutcome::kNothing:
        break;
    }
  }
  return d;
}

// The IMU's k-th sample instant on its own clock: the first 5 ms multiple of the sensor clock at
// or after the start, then every 5 ms.
core::TimeNs imu_sensor_time(const Scenario& s, std::size_t k) {
  constexpr core::TimeNs kPeriod = 5'000'000;
  const core::TimeNs first_sensor = s.imu.clock.to_sensor(s.start_ns);
  const core::TimeNs first = (first_sensor + kPeriod - 1) / kPeriod * kPeriod;
  return first + static_cast<core::TimeNs>(k) * kPeriod;
}

class RunCan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = make_check_scenario(11).release();
    run_ = new RunDir(*scenario_);
    decoded_ = new Decoded(read_log(run_->file("can.log"), *scenario_));
  }
  static void TearDownTestSuite() {
    delete decoded_;
    delete run_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static RunDir* run_;
  static Decoded* decoded_;
};
Scenario* RunCan::scenario_ = nullptr;
RunDir* RunCan::run_ = nullptr;
Decoded* RunCan::decoded_ = nullptr;

TEST_F(RunCan, TheLogIsInTimeOrderAndCarriesEveryFrame) {
  EXPECT_TRUE(decoded_->in_order);
  EXPECT_EQ(decoded_->frames, run_->summary().can.frames);
  // The IMU's clock is 3.1 ms behind and 18 ppm slow: its samples fall 3.1 ms after each 5 ms
  // of true time, 600 of them before the end. The radar's is 25 ppm fast from the start: its
  // 61st cycle falls at 3 s / 1.000025, just inside the run.
  EXPECT_EQ(decoded_->imu.size(), 600u);
  EXPECT_EQ(decoded_->radar.size(), 61u);
}

TEST_F(RunCan, ImuSamplesAreTheTrueMotionWithinTheCanScaling) {
  const Scenario& s = *scenario_;
  // Half a count of the MTi's CAN scaling: 2^-9 rad/s and 2^-8 m/s^2.
  constexpr double kGyroTol = 0.5 / 512 + 1e-9, kAccelTol = 0.5 / 256 + 1e-9;
  ASSERT_FALSE(decoded_->imu.empty());
  for (std::size_t k = 0; k < decoded_->imu.size(); ++k) {
    const core::ImuSample& m = decoded_->imu[k];
    const core::TimeNs sensor = imu_sensor_time(s, k);
    ASSERT_EQ(m.sensor_time, static_cast<std::uint32_t>((sensor / 100'000) & 0xFFFFFFFF)) << k;
    ASSERT_EQ(m.sequence, static_cast<std::uint16_t>(k));
    const core::TimeNs t = s.imu.clock.to_true(sensor);
    const BodyState b = s.trajectory.state(t);
    const Eigen::Vector3d f =
        b.orientation.conjugate() * (b.acceleration + Eigen::Vector3d(0, 0, kStandardGravity));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m.gyro_radps[i], b.angular_velocity[i], kGyroTol) << k;
      EXPECT_NEAR(m.accel_mps2[i], f[i], kAccelTol) << k;
    }
    // The clock mapper puts the sample near its true instant: the bus adds at most a few
    // frames' time (well under a millisecond) on top of the configured latency.
    EXPECT_NEAR(static_cast<double>(m.time_ns - t), 0.0, 1.0e6) << k;
  }
}

TEST_F(RunCan, IntegratingTheDecodedImuReproducesTheGroundTruth) {
  // Strapdown integration of the decoded samples (mid-point rule) from the true initial state.
  // The scaling's rounding acts like a small bias: 2^-9 / 2 m/s^2 at most, about 9 mm over 3 s
  // if it never averaged out, so 2 cm and 0.05 deg bound it with room.
  const Scenario& s = *scenario_;
  const auto& imu = decoded_->imu;
  const core::TimeNs t0 = s.imu.clock.to_true(imu_sensor_time(s, 0));
  const BodyState start = s.trajectory.state(t0);
  Eigen::Quaterniond q = start.orientation;
  Eigen::Vector3d v = start.velocity, p = start.position;
  const Eigen::Vector3d g(0, 0, -kStandardGravity);
  core::TimeNs t = t0;
  for (std::size_t k = 1; k < imu.size(); ++k) {
    const core::TimeNs t1 = s.imu.clock.to_true(imu_sensor_time(s, k));
    const double dt = core::to_seconds(t1 - t);
    const Eigen::Vector3d w0(imu[k - 1].gyro_radps.data()), w1(imu[k].gyro_radps.data());
    const Eigen::Vector3d f0(imu[k - 1].accel_mps2.data()), f1(imu[k].accel_mps2.data());
    const Eigen::Vector3d w = 0.5 * (w0 + w1);
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(w.norm() * dt, w.normalized()));
    const Eigen::Quaterniond q1 = w.norm() > 0 ? (q * dq).normalized() : q;
    const Eigen::Vector3d a = 0.5 * (q * f0 + q1 * f1) + g;
    p += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
    q = q1;
    t = t1;
  }
  const BodyState end = s.trajectory.state(t);
  EXPECT_LT((p - end.position).norm(), 0.02) << p.transpose() << " vs " << end.position.transpose();
  EXPECT_LT((v - end.velocity).norm(), 0.02);
  EXPECT_LT(q.angularDistance(end.orientation), 0.05 * kDegToRad);
  // The vehicle did move: 0.5 s standing, then a 1 s ramp to 1 m/s and 1 s or so at cruise.
  EXPECT_GT((end.position - start.position).norm(), 1.0);
}

TEST_F(RunCan, StaticRadarTargetsCarryTheProjectionOfTheSensorsTrueVelocity) {
  const Scenario& s = *scenario_;
  const Csv cycles(run_->file("labels/radar_cycles.csv"));
  const Csv targets(run_->file("labels/radar_targets.csv"));
  ASSERT_EQ(cycles.size(), decoded_->radar.size());
  const Eigen::Isometry3d& radar_in_body = s.radar.config.radar_in_body;
  std::size_t row = 0, static_checked = 0, moving = 0;
  for (std::size_t c = 0; c < decoded_->radar.size(); ++c) {
    const core::RadarScan& scan = decoded_->radar[c];
    ASSERT_EQ(scan.cycle_count, static_cast<std::uint32_t>(cycles.integer(c, "cycle")));
    ASSERT_EQ(scan.count, cycles.integer(c, "targets"));
    // The radar's velocity in its own frame, from the body's true motion and the lever arm:
    // v_r = R_br^T (R_wb^T v + w x t_br).
    const BodyState b = s.trajectory.state(cycles.integer(c, "measurement_ns"));
    const Eigen::Vector3d v_body = b.orientation.conjugate() * b.velocity +
                                   b.angular_velocity.cross(radar_in_body.translation());
    const Eigen::Vector3d v_radar = radar_in_body.linear().transpose() * v_body;
    for (std::size_t i = 0; i < scan.count; ++i, ++row) {
      ASSERT_EQ(targets.integer(row, "cycle"), cycles.integer(c, "cycle"));
      const core::RadarPoint& p = scan.points[i];
      // The wire's steps: range 0.04 m, azimuth 0.16 deg, elevation 0.04 deg, speed 0.04 m/s.
      EXPECT_NEAR(p.range_m, targets.number(row, "range_m"), 0.02 + 1e-4);
      EXPECT_NEAR(p.azimuth_rad, targets.number(row, "azimuth_rad"), 0.08 * kDegToRad + 1e-5);
      EXPECT_NEAR(p.elevation_rad, targets.number(row, "elevation_rad"), 0.02 * kDegToRad + 1e-5);
      EXPECT_NEAR(p.radial_speed_mps, targets.number(row, "radial_speed_mps"), 0.02 + 1e-4);
      if (targets.at(row, "kind") == "surface" && targets.integer(row, "moving") == 0) {
        const Eigen::Vector3d u = Eigen::Vector3d(p.x, p.y, p.z).normalized();
        // The direction's own quantisation adds |v| sin(0.08 deg) < 2 mm/s.
        EXPECT_NEAR(p.radial_speed_mps, -u.dot(v_radar), 0.025) << c << " " << i;
        ++static_checked;
      }
      moving += targets.integer(row, "moving") == 1;
    }
  }
  EXPECT_EQ(row, targets.size());
  EXPECT_GT(static_checked, 1000u);
  EXPECT_GT(moving, 0u);  // the walker is in the radar's view
}

}  // namespace
}  // namespace lrodom::sim
