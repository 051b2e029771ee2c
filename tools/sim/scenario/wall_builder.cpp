#include "tools/sim/scenario/wall_builder.hpp"

#include <cmath>
#include <string>

#include "tools/sim/scenario/rounded_polyline.hpp"
#include "tools/sim/world/shapes.hpp"

namespace lrodom::sim {
namespace {

const Range kCoordinate = between(-1e5, 1e5, "m");
const Range kPositiveLength = Range{0.0, 1e4, true, false, "m"};

Eigen::Vector2d left_of(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// The polyline moved sideways by `offset` (positive: to the left of its direction), each vertex
// along the bisector of its two segments so that parallel segments stay `offset` apart.
std::vector<Eigen::Vector2d> offset_line(const std::vector<Eigen::Vector2d>& line, double offset) {
  std::vector<Eigen::Vector2d> out(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d before = (line[i] - line[i == 0 ? 0 : i - 1]).normalized();
    const Eigen::Vector2d after = (line[i + 1 < line.size() ? i + 1 : i] - line[i]).normalized();
    const Eigen::Vector2d n_before = left_of(i == 0 ? after : before);
    const Eigen::Vector2d n_after = left_of(i + 1 == line.size() ? before : after);
    const Eigen::Vector2d bisector = (n_before + n_after).normalized();
    out[i] = line[i] + bisector * (offset / bisector.dot(n_after));
  }
  return out;
}

double turn_at(const std::vector<Eigen::Vector2d>& line, std::size_t i) {
  if (i == 0 || i + 1 >= line.size()) return 0.0;
  const Eigen::Vector2d a = line[i] - line[i - 1];
  const Eigen::Vector2d b = line[i + 1] - line[i];
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
}

// Boxes `every` metres along the line from `first`, each yawed along the line there.
void read_fixtures(YamlMap& wall, const std::vector<Eigen::Vector2d>& line,
                   const HeightField& ground, const MaterialTable& materials,
                   std::vector<Solid>& solids) {
  for (YamlMap f : wall.maps("fixtures")) {
    const double every = f.number("every_m", Range{0.0, 1e4, true, false, "m"});
    const double first = f.number("first_m", 0.0, at_least(0.0, "m"));
    const auto v = f.numbers("size", {}, {3}, kPositiveLength, "a size [along, across, height]");
    const Eigen::Vector3f size = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
    const double across = f.number("across_m", 0.0, kCoordinate);
    const double bottom = f.number("bottom_m", 0.0, kCoordinate);
    const Material material = read_material(f, materials, "material", "metal");
    double at = first;
    double segment_start = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d d = line[i + 1] - line[i];
      const double length = d.norm();
      const Eigen::Vector2d dir = d / length;
      for (; at <= segment_start + length; at += every) {
        const Eigen::Vector2d xy = line[i] + dir * (at - segment_start) + left_of(dir) * across;
        const float z = ground.height(static_cast<float>(xy.x()), static_cast<float>(xy.y())) +
                        static_cast<float>(bottom) + size.z() / 2.0f;
        const Eigen::Vector3f centre(static_cast<float>(xy.x()), static_cast<float>(xy.y()), z);
        const float yaw = static_cast<float>(std::atan2(dir.y(), dir.x()));
        solids.push_back(Solid{make_box(centre, size, yaw), material});
      }
      segment_start += length;
    }
    f.finish();
  }
}

}  // namespace

void read_walls(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                std::vector<Solid>& solids) {
  for (YamlMap w : world.maps("walls")) {
    YAML::Node list = w.sequence("points");
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto p = read_numbers(w, list[i], w.path_of("points") + "[" + std::to_string(i) + "]",
                                  {2}, kCoordinate, "a ground point [x, y]");
      if (!points.empty() && (Eigen::Vector2d(p[0], p[1]) - points.back()).norm() < 1e-3) {
        w.fail(w.path_of("points"), "repeats point " + std::to_string(i));
      }
      points.emplace_back(p[0], p[1]);
    }
    if (points.size() < 2) {
      w.fail(w.path_of("points"), "has " + std::to_string(points.size()) + " points (at least 2)");
    }
    const double radius = w.number("corner_radius_m", 0.0, between(0.0, 1e4, "m"));
    const double segment = w.number("segment_m", 4.0, between(0.1, 100.0, "m"));
    const double offset = w.number("offset_m", 0.0, between(-1e3, 1e3, "m"));
    const float height = static_cast<float>(w.number("height", kPositiveLength));
    const float thickness = static_cast<float>(w.number("thickness", 0.3, kPositiveLength));
    const float bottom = static_cast<float>(w.number("bottom_m", 0.0, kCoordinate));
    const Material material = read_material(w, materials, "material", "concrete");
    const std::vector<Eigen::Vector2d> line =
        offset_line(round_corners(points, radius, segment), offset);
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d d = line[i + 1] - line[i];
      // Each end reaches past its vertex far enough to close the joint's outer wedge.
      const double reach =
          0.5 * thickness *
          (std::tan(turn_at(line, i) / 2.0) + std::tan(turn_at(line, i + 1) / 2.0));
      const Eigen::Vector2d mid = 0.5 * (line[i] + line[i + 1]);
      const float z = ground.height(static_cast<float>(mid.x()), static_cast<float>(mid.y())) +
                      bottom + height / 2.0f;
      const Eigen::Vector3f size(static_cast<float>(d.norm() + reach), thickness, height);
      const Eigen::Vector3f centre(static_cast<float>(mid.x()), static_cast<float>(mid.y()), z);
      solids.push_back(
          Solid{make_box(centre, size, static_cast<float>(std::atan2(d.y(), d.x()))), material});
    }
    read_fixtures(w, line, ground, materials, solids);
    w.finish();
  }
}

}  // namespace lrodom::sim
