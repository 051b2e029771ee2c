#include "tools/sim/lidar/lidar_simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::sim {
namespace {

constexpr double kNsPerMinute = 60.0 * 1e9;

void validate(const LidarSimConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("lidar sim: " + what); };
  if (!(c.rpm >= 300.0 && c.rpm <= 1200.0)) {
    fail("rpm " + std::to_string(c.rpm) + " is outside the VLP-16's 300..1200");
  }
  if (!std::isfinite(c.azimuth_at_start_deg)) fail("azimuth_at_start_deg is not finite");
  if (!(c.range_noise_sigma_m >= 0.0)) fail("range_noise_sigma_m must be >= 0");
  // 131.07 m is the largest distance the 16-bit, 2 mm field carries.
  if (!(c.max_range_m > 0.0f && c.max_range_m <= 131.0f)) fail("max_range_m must be in (0, 131]");
  if (!(c.returns.dropout_scale > 0.0)) fail("returns.dropout_scale must be > 0");
  if (!(c.returns.incidence_falloff >= 0.0 && c.returns.incidence_falloff <= 1.0)) {
    fail("returns.incidence_falloff must be in [0, 1]");
  }
}

// Floor division and modulo, so that a sensor clock before the epoch still counts up through
// the hour.
std::int64_t floor_mod(std::int64_t a, std::int64_t m) {
  const std::int64_t r = a % m;
  return r < 0 ? r + m : r;
}

}  // namespace

LidarSimulator::LidarSimulator(const World& world, const Trajectory& trajectory,
                               const Eigen::Isometry3d& body_from_lidar,
                               const LidarSimConfig& config)
    : world_(world),
      trajectory_(trajectory),
      body_from_lidar_(body_from_lidar),
      config_(config),
      rng_(config.seed) {
  validate(config_);
}

core::TimeNs LidarSimulator::next_packet_time() const noexcept {
  return config_.start_ns + static_cast<core::TimeNs>(next_packet_) * kVlp16PacketNs;
}

double LidarSimulator::azimuth_deg(core::TimeNs t) const noexcept {
  const double turned =
      360.0 * config_.rpm * static_cast<double>(t - config_.start_ns) / kNsPerMinute;
  const double az = std::fmod(config_.azimuth_at_start_deg + turned, 360.0);
  return az < 0.0 ? az + 360.0 : az;
}

Eigen::Isometry3d LidarSimulator::world_from_lidar(core::TimeNs t) const noexcept {
  const BodyState body = trajectory_.state(t);
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  world_from_body.linear() = body.orientation.toRotationMatrix();
  world_from_body.translation() = body.position;
  return world_from_body * body_from_lidar_;
}

LidarPacketInfo LidarSimulator::next_packet(Vlp16DataPacket& packet, core::TimeNs& send_time,
                                            std::span<RayTruth> truth) noexcept {
  const core::TimeNs t0 = next_packet_time();
  const bool want_truth = truth.size() >= kVlp16RecordsPerPacket;
  RayTruth scratch;
  for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
    Vlp16Block& block = blocks_[b];
    block.azimuth_deg = azimuth_deg(t0 + vlp16_firing_offset_ns(b, 0, 0));
    for (std::size_t f = 0; f < kVlp16SequencesPerBlock; ++f) {
      for (std::size_t k = 0; k < kVlp16Lasers; ++k) {
        const std::size_t record = f * kVlp16Lasers + k;
        const core::TimeNs t = t0 + vlp16_firing_offset_ns(b, f, k);
        RayTruth& out = want_truth ? truth[b * kVlp16RecordsPerBlock + record] : scratch;
        block.records[record] = fire(t, azimuth_deg(t), k, out);
      }
    }
  }
  const core::TimeNs sensor_ns = t0 + config_.clock_offset_ns;
  const auto timestamp_us =
      static_cast<std::uint32_t>(floor_mod(sensor_ns, core::kNsPerHour) / core::kNsPerUs);
  encode_vlp16_data_packet(blocks_, timestamp_us, packet);
  send_time = t0 + kVlp16PacketNs;
  ++next_packet_;
  ++stats_.packets;
  return {t0, timestamp_us};
}

Vlp16Record LidarSimulator::fire(core::TimeNs t, double azimuth, std::size_t laser,
                                 RayTruth& truth) noexcept {
  const Eigen::Isometry3d pose = world_from_lidar(t);
  const Eigen::Vector3d direction =
      pose.linear() * vlp16_beam_direction(kVlp16ElevationDeg[laser], azimuth);
  const Ray ray{pose.translation().cast<float>(), direction.cast<float>()};

  const std::size_t count = world_.cast_all(ray, config_.max_range_m, hits_);
  const Hit* surface = nullptr;
  for (std::size_t i = 0; i < count && surface == nullptr; ++i) {
    const Hit& h = hits_[i];
    if (h.material.opaque() || uniform_(rng_) >= h.material.lidar_pass_probability) {
      surface = &h;
    } else {
      ++stats_.passed_crossings;
    }
  }
  if (surface == nullptr) {
    truth = {RayOutcome::kNoSurface, 0.0f, 0};
    ++stats_.no_surface;
    return {};
  }
  truth = {RayOutcome::kReturned, surface->distance, surface->primitive_id};

  const double cos_incidence = std::abs(static_cast<double>(ray.direction.dot(surface->normal)));
  const std::uint8_t reflectivity = surface->material.lidar_reflectivity;
  const double p_drop = dropout_probability(config_.returns, reflectivity, cos_incidence);
  if (p_drop > 0.0 && uniform_(rng_) < p_drop) {
    truth.outcome = RayOutcome::kDropped;
    ++stats_.dropped;
    return {};
  }
  double range = surface->distance;
  if (config_.range_noise && config_.range_noise_sigma_m > 0.0) {
    range += config_.range_noise_sigma_m * normal_(rng_);
  }
  if (!(range > 0.0 && range <= config_.max_range_m)) {
    truth.outcome = RayOutcome::kOutOfRange;
    ++stats_.out_of_range;
    return {};
  }
  ++stats_.returned;
  return {range, reported_reflectivity(config_.returns, reflectivity, cos_incidence)};
}

}  // namespace lrodom::sim
