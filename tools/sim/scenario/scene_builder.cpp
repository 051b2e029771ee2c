#include "tools/sim/scenario/scene_builder.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/sim/scenario/rounded_polyline.hpp"

namespace lrodom::sim {
namespace {

const Range kCoordinate = between(-1e5, 1e5, "m");
// Rounded corners are sampled this finely, so that the spline through the samples keeps to the
// arcs and straights (its deviation between samples is far below a lane's width).
constexpr double kRoundedSpacingM = 1.0;

core::TimeNs seconds_to_ns(double s) { return static_cast<core::TimeNs>(std::llround(s * 1e9)); }

// A list of [x, y] or [x, y, z] points; 2-D points get z = ground + lift. `flat_only` rejects
// 3-D points (corner rounding follows the ground itself).
std::vector<Eigen::Vector3d> read_points(YamlMap& owner, const char* key, const HeightField& ground,
                                         double lift, bool flat_only) {
  YAML::Node list = owner.sequence(key);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = owner.path_of(key) + "[" + std::to_string(i) + "]";
    const std::vector<std::size_t> sizes =
        flat_only ? std::vector<std::size_t>{2} : std::vector<std::size_t>{2, 3};
    const auto v =
        read_numbers(owner, list[i], path, sizes, kCoordinate, "a point [x, y] or [x, y, z]");
    const double z = v.size() == 3
                         ? v[2]
                         : ground.height(static_cast<float>(v[0]), static_cast<float>(v[1])) + lift;
    points.emplace_back(v[0], v[1], z);
  }
  if (points.size() < 2)
    owner.fail(owner.path_of(key), "has " + std::to_string(points.size()) + " points (at least 2)");
  return points;
}

void close_path(std::vector<Eigen::Vector3d>& points) {
  if (!points.back().isApprox(points.front())) points.push_back(points.front());
}

}  // namespace

Trajectory read_trajectory(YamlMap t, const HeightField& ground, core::TimeNs start_ns) {
  const double lift = t.number("height_above_ground_m", 0.35, between(0.0, 10.0, "m"));
  const double corner_radius = t.number("corner_radius_m", 0.0, between(0.0, 1000.0, "m"));
  std::vector<Eigen::Vector3d> points =
      read_points(t, "waypoints", ground, lift, corner_radius > 0.0);
  if (t.boolean("closed", false)) close_path(points);
  if (corner_radius > 0.0) {
    std::vector<Eigen::Vector2d> flat;
    for (const Eigen::Vector3d& p : points) flat.push_back(p.head<2>());
    points.clear();
    for (const Eigen::Vector2d& p : round_corners(flat, corner_radius, kRoundedSpacingM)) {
      points.emplace_back(
          p.x(), p.y(), ground.height(static_cast<float>(p.x()), static_cast<float>(p.y())) + lift);
    }
  }
  TrajectoryConfig config;
  config.waypoints = points;
  config.start_ns = start_ns;
  YamlMap s = t.map("speed");
  const Range speed{0.0, 40.0, true, false, "m/s"};
  const Range ramp{0.0, 60.0, true, false, "s"};
  config.speed.cruise_speed_mps = s.number("cruise_mps", 1.0, speed);
  config.speed.ramp_duration_s = s.number("ramp_s", 3.0, ramp);
  config.speed.start_standstill_s = s.number("start_standstill_s", 5.0, between(0.0, 3600.0, "s"));
  config.speed.end_standstill_s = s.number("end_standstill_s", 5.0, between(0.0, 3600.0, "s"));
  for (YamlMap c : s.maps("changes")) {
    SpeedChange change;
    change.start_m = c.number("at_m", at_least(0.0, "m"));
    change.speed_mps = c.number("speed_mps", speed);
    change.ramp_s = c.number("ramp_s", config.speed.ramp_duration_s, ramp);
    config.speed.changes.push_back(change);
    c.finish();
  }
  s.finish();
  t.finish();
  try {
    return Trajectory(config);
  } catch (const std::invalid_argument& e) {
    t.fail(t.path(), e.what());
  }
}

MovingObjects read_moving_objects(std::vector<YamlMap> list, const HeightField& ground,
                                  const MaterialTable& materials, core::TimeNs start_ns) {
  std::vector<MovingObject> objects;
  for (YamlMap& m : list) {
    MovingObjectConfig c;
    const bool car = m.choice("kind", 0, {"pedestrian", "car"}) == 1;
    c.kind = car ? ObjectKind::kCar : ObjectKind::kPedestrian;
    c.waypoints = read_points(m, "waypoints", ground, 0.0, false);
    c.mode = m.choice("mode", 0, {"back_and_forth", "loop"}) == 1 ? PathMode::kLoop
                                                                  : PathMode::kBackAndForth;
    if (c.mode == PathMode::kLoop) close_path(c.waypoints);
    c.speed_mps = m.number("speed_mps", car ? 5.0 : 1.2, between(0.0, 40.0, "m/s"));
    const Eigen::Vector3d size0 = car ? kCarSize : kPedestrianSize;
    const auto size =
        m.numbers("size", {size0.x(), size0.y(), size0.z()}, {3},
                  Range{0.0, 100.0, true, false, "m"}, "a size [length, width, height]");
    c.size = Eigen::Vector3d(size[0], size[1], size[2]);
    c.start_offset_m = m.number("start_offset_m", 0.0, at_least(0.0, "m"));
    c.reference_ns = start_ns;
    c.material = read_material(m, materials, "material", car ? "car" : "pedestrian");
    m.finish();
    try {
      objects.emplace_back(c);
    } catch (const std::invalid_argument& e) {
      m.fail(m.path(), e.what());
    }
  }
  return MovingObjects(std::move(objects));
}

SmokeField read_smoke(YamlMap s, core::TimeNs start_ns) {
  SmokeReturnModel model;
  model.early_return_share = s.number("early_return_share", 0.4, between(0.0, 1.0));
  model.min_reflectivity = static_cast<std::uint8_t>(s.integer("min_reflectivity", 1, 0, 255));
  model.max_reflectivity =
      static_cast<std::uint8_t>(s.integer("max_reflectivity", 8, model.min_reflectivity, 255));
  std::vector<YamlMap> list = s.maps("volumes");
  if (list.size() > SmokeField::kMaxVolumes) {
    s.fail(s.path_of("volumes"), std::to_string(list.size()) + " volumes is not allowed (at most " +
                                     std::to_string(SmokeField::kMaxVolumes) + ")");
  }
  std::vector<SmokeVolume> volumes;
  for (YamlMap& v : list) {
    SmokeVolumeConfig c;
    c.shape =
        v.choice("shape", 0, {"ellipsoid", "box"}) == 1 ? PlumeShape::kBox : PlumeShape::kEllipsoid;
    const auto center = v.numbers("center", {}, {3}, kCoordinate, "a position [x, y, z]");
    c.center = Eigen::Vector3d(center[0], center[1], center[2]);
    const auto extent =
        v.numbers("extent", {}, {3}, Range{0.0, 1e4, true, false, "m"}, "an extent [x, y, z]");
    c.extent = Eigen::Vector3d(extent[0], extent[1], extent[2]);
    const auto wind = v.numbers("wind_mps", {0.0, 0.0, 0.0}, {3}, between(-50.0, 50.0, "m/s"),
                                "a velocity [x, y, z]");
    c.wind_mps = Eigen::Vector3d(wind[0], wind[1], wind[2]);
    YamlMap d = v.map("density");
    c.density.start_ns =
        start_ns + seconds_to_ns(d.number("start_s", 0.0, between(-1e6, 1e6, "s")));
    c.density.ramp_up_s = d.number("ramp_up_s", 5.0, between(0.0, 1e6, "s"));
    c.density.hold_s = d.number("hold_s", 20.0, between(0.0, 1e6, "s"));
    c.density.fade_s = d.number("fade_s", 5.0, between(0.0, 1e6, "s"));
    c.density.peak_extinction_per_m =
        d.number("peak_extinction_per_m", 0.5, between(0.0, 100.0, "1/m"));
    d.finish();
    v.finish();
    try {
      volumes.emplace_back(c);
    } catch (const std::invalid_argument& e) {
      v.fail(v.path(), e.what());
    }
  }
  s.finish();
  try {
    return SmokeField(std::move(volumes), model);
  } catch (const std::invalid_argument& e) {
    s.fail(s.path(), e.what());
  }
}

}  // namespace lrodom::sim
