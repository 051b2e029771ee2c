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
                               const LidarSimConfig& config, LidarScene scene)
    : world_(world),
      trajectory_(trajectory),
      body_from_lidar_(body_from_lidar),
      config_(config),
      scene_(scene),
      start_sensor_ns_(config.clock.to_sensor(config.start_ns)),
      rng_(config.seed) {
  validate(config_);
}

core::TimeNs LidarSimulator::next_packet_time() const noexcept {
  return config_.clock.to_true(start_sensor_ns_ +
                               static_cast<core::TimeNs>(next_packet_) * kVlp16PacketNs);
}

core::TimeNs LidarSimulator::next_send_time() const noexcept {
  return config_.clock.to_true(start_sensor_ns_ +
                               static_cast<core::TimeNs>(next_packet_ + 1) * kVlp16PacketNs);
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
  const SensorClock& clock = config_.clock;
  const core::TimeNs s0 =
      start_sensor_ns_ + static_cast<core::TimeNs>(next_packet_) * kVlp16PacketNs;
  const core::TimeNs t0 = clock.to_true(s0);
  const core::TimeNs t_end = clock.to_true(s0 + kVlp16PacketNs);
  const Eigen::Isometry3d pose0 = world_from_lidar(t0);
  const Eigen::Isometry3d pose1 = world_from_lidar(t_end);
  const Eigen::Quaterniond q0(pose0.linear()), q1(pose1.linear());
  const double span = static_cast<double>(t_end - t0);
  if (scene_.objects != nullptr) objects_now_.update(*scene_.objects, t0);
  const bool want_truth = truth.size() >= kVlp16RecordsPerPacket;
  RayTruth scratch;
  for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
    Vlp16Block& block = blocks_[b];
    block.azimuth_deg = azimuth_deg(clock.to_true(s0 + vlp16_firing_offset_ns(b, 0, 0)));
    for (std::size_t f = 0; f < kVlp16SequencesPerBlock; ++f) {
      for (std::size_t k = 0; k < kVlp16Lasers; ++k) {
        const std::size_t record = f * kVlp16Lasers + k;
        const core::TimeNs t = clock.to_true(s0 + vlp16_firing_offset_ns(b, f, k));
        RayTruth& out = want_truth ? truth[b * kVlp16RecordsPerBlock + record] : scratch;
        const double a = static_cast<double>(t - t0) / span;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = q0.slerp(a, q1).toRotationMatrix();
        pose.translation() = (1.0 - a) * pose0.translation() + a * pose1.translation();
        block.records[record] = fire(pose, t, azimuth_deg(t), k, out);
      }
    }
  }
  // The sensor's own time of the first firing is s0 itself; going through true time and back
  // could land a nanosecond short of a whole microsecond.
  const auto timestamp_us =
      static_cast<std::uint32_t>(floor_mod(s0, core::kNsPerHour) / core::kNsPerUs);
  encode_vlp16_data_packet(blocks_, timestamp_us, packet);
  send_time = t_end;
  ++next_packet_;
  ++stats_.packets;
  return {t0, timestamp_us};
}

const Hit* LidarSimulator::find_surface(const Ray& ray, core::TimeNs t) noexcept {
  float limit = config_.max_range_m;
  const Hit* moving = nullptr;
  if (scene_.objects != nullptr) {
    if (const std::optional<MovingHit> m = objects_now_.cast(ray, limit, t)) {
      moving_hit_ = m->hit;
      moving = &moving_hit_;
      limit = m->hit.distance;
    }
  }
  // Only crossings before the box are considered, so no pass is drawn or counted behind it.
  const std::size_t count = world_.cast_all(ray, limit, hits_);
  for (std::size_t i = 0; i < count; ++i) {
    const Hit& h = hits_[i];
    if (h.material.opaque() || uniform_(rng_) >= h.material.lidar_pass_probability) return &h;
    ++stats_.passed_crossings;
  }
  return moving;
}

Vlp16Record LidarSimulator::fire(const Eigen::Isometry3d& pose, core::TimeNs t, double azimuth,
                                 std::size_t laser, RayTruth& truth) noexcept {
  const Eigen::Vector3d direction =
      pose.linear() * vlp16_beam_direction(kVlp16ElevationDeg[laser], azimuth);
  const Ray ray{pose.translation().cast<float>(), direction.cast<float>()};

  const Hit* surface = find_surface(ray, t);
  truth = surface != nullptr ? RayTruth{t, RayOutcome::kReturned, surface->distance,
                                        surface->primitive_id, SmokeFate::kClear}
                             : RayTruth{t, RayOutcome::kNoSurface, 0.0f, 0, SmokeFate::kClear};
  if (surface != nullptr && MovingObjects::is_moving_id(surface->primitive_id)) {
    ++stats_.moving_hits;
  }

  if (scene_.smoke != nullptr) {
    const float reach = surface != nullptr ? surface->distance : config_.max_range_m;
    const SmokeOutcome smoke = scene_.smoke->decide(ray, reach, t, rng_);
    truth.smoke = smoke.fate;
    if (smoke.fate == SmokeFate::kLost) {
      truth.outcome = RayOutcome::kSmokeLost;
      ++stats_.smoke_lost;
      return {};
    }
    if (smoke.fate == SmokeFate::kEarlyReturn) {
      const std::optional<double> range = measured_range(smoke.distance);
      if (!range) {
        truth.outcome = RayOutcome::kOutOfRange;
        ++stats_.out_of_range;
        return {};
      }
      truth.outcome = RayOutcome::kSmokeReturn;
      ++stats_.smoke_returns;
      return {*range, smoke.reflectivity};
    }
  }

  if (surface == nullptr) {
    ++stats_.no_surface;
    return {};
  }
  return surface_return(ray, *surface, truth);
}

Vlp16Record LidarSimulator::surface_return(const Ray& ray, const Hit& surface,
                                           RayTruth& truth) noexcept {
  const double cos_incidence = std::abs(static_cast<double>(ray.direction.dot(surface.normal)));
  const std::uint8_t reflectivity = surface.material.lidar_reflectivity;
  const double p_drop = dropout_probability(config_.returns, reflectivity, cos_incidence);
  if (p_drop > 0.0 && uniform_(rng_) < p_drop) {
    truth.outcome = RayOutcome::kDropped;
    ++stats_.dropped;
    return {};
  }
  const std::optional<double> range = measured_range(surface.distance);
  if (!range) {
    truth.outcome = RayOutcome::kOutOfRange;
    ++stats_.out_of_range;
    return {};
  }
  ++stats_.returned;
  return {*range, reported_reflectivity(config_.returns, reflectivity, cos_incidence)};
}

std::optional<double> LidarSimulator::measured_range(double distance) noexcept {
  double range = distance;
  if (config_.range_noise && config_.range_noise_sigma_m > 0.0) {
    range += config_.range_noise_sigma_m * normal_(rng_);
  }
  // Under half a distance step the encoder would send "no return": counted here, so the truth
  // never claims a range the record does not carry (smoke returns can start at the lens).
  if (!(range >= 0.5 * kVlp16DistanceStepM && range <= config_.max_range_m)) return std::nullopt;
  return range;
}

}  // namespace lrodom::sim
