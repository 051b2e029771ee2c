#pragma once
// A synthetic street for the selector's tests and benchmark: a walled yard (floor = ground)
// with a few boxes in it, seen by a VLP-16-like LiDAR on the roof and a 4D radar on the front
// bumper. Rays are cast exactly against the surfaces, so every LiDAR point and every static
// radar point lies on a known surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "core/common/lidar_scan.hpp"
#include "core/common/radar_scan.hpp"
#include "core/radar/ego_velocity.hpp"

namespace lrodom::test {

struct Box {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

// Entry distance of a ray into a solid box (slab method), if it enters ahead of the origin.
inline std::optional<double> enter_box(const Box& b, const Eigen::Vector3d& o,
                                       const Eigen::Vector3d& d) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::nullopt;
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a];
    double tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  if (t0 <= 1e-9) return std::nullopt;
  return t0;
}

// Exit distance of a ray from inside a box (the yard's walls, floor and ceiling).
inline double exit_box(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-12) t = std::min(t, (b.hi[a] - o[a]) / d[a]);
    if (d[a] < -1e-12) t = std::min(t, (b.lo[a] - o[a]) / d[a]);
  }
  return t;
}

// Body frame: x forward, y left, z up, origin at the IMU, 0.5 m above the ground.
struct Scene {
  Box yard{{-40.0, -30.0, -0.5}, {60.0, 30.0, 12.0}};
  std::vector<Box> boxes{
      {{8.0, -6.0, -0.5}, {12.0, -2.0, 2.0}},   // a van ahead right
      {{15.0, 3.0, -0.5}, {18.0, 9.0, 3.5}},    // a kiosk ahead left
      {{-12.0, -4.0, -0.5}, {-9.0, 4.0, 2.5}},  // behind
      {{25.0, -12.0, -0.5}, {30.0, -7.0, 6.0}},
  };

  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double t = exit_box(yard, o, d);
    for (const Box& b : boxes) {
      if (auto e = enter_box(b, o, d)) t = std::min(t, *e);
    }
    return t;
  }
};

inline Eigen::Isometry3d body_from_lidar() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d{0.3, 0.0, 1.3};
  return t;
}

inline Eigen::Isometry3d body_from_radar() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d{2.2, 0.1, -0.1};
  t.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// A VLP-16 turn: 16 beams from -15 to +15 deg, `steps` azimuths, 100 ms.
inline void vlp16_scan(const Scene& scene, std::size_t steps, core::LidarScan& scan) {
  scan.clear();
  const Eigen::Isometry3d bl = body_from_lidar();
  for (std::size_t s = 0; s < steps; ++s) {
    const double az = 2.0 * std::numbers::pi * static_cast<double>(s) / static_cast<double>(steps);
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * std::numbers::pi / 180.0;
      const Eigen::Vector3d d_l{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el)};
      const Eigen::Vector3d d_b = bl.linear() * d_l;
      const double t = scene.cast(bl.translation(), d_b);
      if (!(t < 100.0)) continue;
      const Eigen::Vector3d p = d_l * t;
      auto pts = scan.grow(1);
      if (pts.empty()) return;
      core::LidarPoint& lp = pts[0];
      lp.x = static_cast<float>(p.x());
      lp.y = static_cast<float>(p.y());
      lp.z = static_cast<float>(p.z());
      lp.intensity = 40.0f;
      lp.time_offset_ns = static_cast<std::uint32_t>(100'000'000ull * s / steps);
      // Velodyne azimuth: clockwise from x seen from above, so 360 deg minus az.
      lp.azimuth_cdeg = static_cast<std::uint16_t>((36000 - s * 36000 / steps) % 36000);
      lp.ring = static_cast<std::uint8_t>(ring);
      lp.echo = core::EchoKind::kStrongest;
    }
  }
  scan.start_ns = 1'000'000'000;
  scan.end_ns = scan.start_ns + 100'000'000;
}

// Smoke over the radar's rightmost sector (azimuth -50 to -37.5 deg in the radar frame) and a
// little past its borders, from -70 to -35 deg: the LiDAR gets no return from there. (A plume
// only as wide as the sector leaves LiDAR points just across its border within d_th1 of the
// radar points near it.)
inline bool hidden_by_smoke(const core::LidarPoint& p) {
  const Eigen::Isometry3d radar_from_lidar = body_from_radar().inverse() * body_from_lidar();
  const Eigen::Vector3d q = radar_from_lidar * Eigen::Vector3d{p.x, p.y, p.z};
  const double az = std::atan2(q.y(), q.x()) * 180.0 / std::numbers::pi;
  return q.x() > 0.0 && az >= -70.0 && az < -35.0;
}

// `count` radar targets cast onto the scene; 3 in 10 moving (a Doppler speed 1.5 m/s off the
// static line, as a person walking beside a wall), the rest static. The split is the truth.
inline void radar_targets(const Scene& scene, std::size_t count, std::uint32_t seed,
                          core::RadarScan& radar, core::RadarSplit& split, core::EgoVelocity& ego) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> az(-0.87, 0.87);  // +-49.8 deg: all 8 sectors
  std::uniform_real_distribution<double> el(-0.12, 0.15);
  const Eigen::Isometry3d br = body_from_radar();
  const Eigen::Vector3d v_radar{8.0, 0.0, 0.0};
  radar = core::RadarScan{};
  radar.time_ns = 1'000'000'000 + 60'000'000;
  split.clear();
  count = std::min(count, core::RadarScan::kCapacity);
  for (std::size_t i = 0; i < count; ++i) {
    const bool moving = i % 10 < 3;
    const double a = az(rng);
    const double e = el(rng);
    const Eigen::Vector3d dir{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
    const double t = std::min(scene.cast(br.translation(), br.linear() * dir), 90.0);
    const Eigen::Vector3d p = dir * t;
    core::RadarPoint& rp = radar.points[i];
    rp.x = static_cast<float>(p.x());
    rp.y = static_cast<float>(p.y());
    rp.z = static_cast<float>(p.z());
    rp.range_m = static_cast<float>(p.norm());
    rp.azimuth_rad = static_cast<float>(a);
    rp.elevation_rad = static_cast<float>(e);
    rp.radial_speed_mps = static_cast<float>(-dir.dot(v_radar) + (moving ? 1.5 : 0.0));
    rp.rcs_dbsm = 5.0f;
    rp.snr_db = 20.0f;
    if (moving) {
      split.dynamic_targets[split.dynamic_count++] = static_cast<std::uint16_t>(i);
    } else {
      split.static_targets[split.static_count++] = static_cast<std::uint16_t>(i);
    }
  }
  radar.count = static_cast<std::uint16_t>(count);
  radar.announced_targets = radar.count;
  ego = core::EgoVelocity{};
  ego.status = core::EgoVelocityStatus::kValid;
  ego.velocity = v_radar;
  ego.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  ego.inliers = split.static_count;
}

}  // namespace lrodom::test
