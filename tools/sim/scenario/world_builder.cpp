#include "tools/sim/scenario/world_builder.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "tools/sim/scenario/wall_builder.hpp"

namespace lrodom::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
const Range kAnyCoordinate = between(-1e5, 1e5, "m");
const Range kPositiveLength = Range{0.0, 1e4, true, false, "m"};

Ground read_ground(YamlMap g, const MaterialTable& materials) {
  Ground ground;
  ground.surface.base_height = static_cast<float>(g.number("base_height_m", 0.0, kAnyCoordinate));
  ground.surface.slope_x = static_cast<float>(g.number("slope_x", 0.0, between(-0.3, 0.3)));
  ground.surface.slope_y = static_cast<float>(g.number("slope_y", 0.0, between(-0.3, 0.3)));
  for (YamlMap w : g.maps("waves")) {
    const double amplitude = w.number("amplitude_m", between(0.0, 20.0, "m"));
    // 0 leaves the height constant along that axis; short waves would make walls, not slopes.
    const Range wavelength{0.0, 1e5, false, false, "m (0: flat along this axis, else >= 1 m)"};
    const double lx = w.number("wavelength_x_m", 0.0, wavelength);
    const double ly = w.number("wavelength_y_m", 0.0, wavelength);
    const double phase_deg = w.number("phase_deg", 0.0, between(-360.0, 360.0, "deg"));
    for (const auto& [key, l] :
         {std::pair{"wavelength_x_m", lx}, std::pair{"wavelength_y_m", ly}}) {
      if (l != 0.0 && l < 1.0) {
        w.fail(w.path_of(key),
               format_number(l) + " is not allowed (" + wavelength.describe() + ")");
      }
    }
    if (lx == 0.0 && ly == 0.0) {
      w.fail(w.path(), "a wave needs wavelength_x_m or wavelength_y_m (or both) > 0");
    }
    const auto wavenumber = [](double l) {
      return l == 0.0 ? 0.0f : static_cast<float>(2.0 * std::numbers::pi / l);
    };
    ground.surface.waves.push_back(HeightWave{static_cast<float>(amplitude), wavenumber(lx),
                                              wavenumber(ly),
                                              static_cast<float>(phase_deg * kRadPerDeg)});
    w.finish();
  }
  ground.material = read_material(g, materials, "material", "asphalt");
  g.finish();
  return ground;
}

// The position of a primitive: `xy` stands it on the ground (z = ground height + lift), the
// absolute key (`center` or `base`) places it freely. Exactly one of the two.
Eigen::Vector3f place(YamlMap& m, const HeightField& ground, const char* absolute_key,
                      double lift) {
  const auto xy = m.optional_numbers("xy", {2}, kAnyCoordinate, "a ground position [x, y]");
  const auto abs = m.optional_numbers(absolute_key, {3}, kAnyCoordinate, "a position [x, y, z]");
  if (xy.has_value() == abs.has_value()) {
    m.fail(m.path(),
           std::string("needs exactly one of xy (standing on the ground) and ") + absolute_key);
  }
  if (abs) return Eigen::Vector3d((*abs)[0], (*abs)[1], (*abs)[2]).cast<float>();
  const float x = static_cast<float>((*xy)[0]);
  const float y = static_cast<float>((*xy)[1]);
  return {x, y, ground.height(x, y) + static_cast<float>(lift)};
}

Eigen::Vector3f read_size(YamlMap& m, const char* key) {
  const auto v = m.numbers(key, {}, {3}, kPositiveLength, "a size [x, y, z]");
  return Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
}

float read_yaw(YamlMap& m) {
  return static_cast<float>(m.number("yaw_deg", 0.0, between(-360.0, 360.0, "deg")) * kRadPerDeg);
}

Eigen::Vector2f read_step(YamlMap& m) {
  const auto v = m.numbers("step", {}, {2}, between(-1e3, 1e3, "m"), "a step [dx, dy]");
  return Eigen::Vector2d(v[0], v[1]).cast<float>();
}

std::size_t read_count(YamlMap& m) {
  return static_cast<std::size_t>(m.integer("count", 1, 1, 10'000));
}

// Where the i-th member of a row stands: the first one's xy plus i steps, on the ground.
Eigen::Vector3f row_member(const Eigen::Vector3f& first, const Eigen::Vector2f& step, std::size_t i,
                           const HeightField& ground, float lift, bool on_ground) {
  const Eigen::Vector2f xy = first.head<2>() + static_cast<float>(i) * step;
  const float z = on_ground ? ground.height(xy.x(), xy.y()) + lift : first.z();
  return {xy.x(), xy.y(), z};
}

void read_boxes(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                std::vector<Solid>& solids) {
  for (YamlMap b : world.maps("boxes")) {
    const Eigen::Vector3f size = read_size(b, "size");
    const Eigen::Vector3f center = place(b, ground, "center", size.z() / 2.0f);
    const float yaw = read_yaw(b);
    solids.push_back(
        Solid{make_box(center, size, yaw), read_material(b, materials, "material", "concrete")});
    b.finish();
  }
  for (YamlMap r : world.maps("box_rows")) {
    const Eigen::Vector3f size = read_size(r, "size");
    const bool on_ground = r.has("xy");
    const Eigen::Vector3f first = place(r, ground, "center", size.z() / 2.0f);
    const Eigen::Vector2f step = read_step(r);
    const std::size_t count = read_count(r);
    const float yaw = read_yaw(r);
    const Material material = read_material(r, materials, "material", "car");
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3f c = row_member(first, step, i, ground, size.z() / 2.0f, on_ground);
      solids.push_back(Solid{make_box(c, size, yaw), material});
    }
    r.finish();
  }
}

void read_cylinders(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                    std::vector<Solid>& solids) {
  for (YamlMap c : world.maps("cylinders")) {
    const float radius = static_cast<float>(c.number("radius", kPositiveLength));
    const float height = static_cast<float>(c.number("height", kPositiveLength));
    const Eigen::Vector3f base = place(c, ground, "base", 0.0);
    solids.push_back(Solid{Cylinder{base, radius, height},
                           read_material(c, materials, "material", "pole_metal")});
    c.finish();
  }
  for (YamlMap r : world.maps("cylinder_rows")) {
    const float radius = static_cast<float>(r.number("radius", kPositiveLength));
    const float height = static_cast<float>(r.number("height", kPositiveLength));
    const bool on_ground = r.has("xy");
    const Eigen::Vector3f first = place(r, ground, "base", 0.0);
    const Eigen::Vector2f step = read_step(r);
    const std::size_t count = read_count(r);
    const Material material = read_material(r, materials, "material", "pole_metal");
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3f b = row_member(first, step, i, ground, 0.0f, on_ground);
      solids.push_back(Solid{Cylinder{b, radius, height}, material});
    }
    r.finish();
  }
}

void read_ellipsoids(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                     std::vector<Solid>& solids) {
  for (YamlMap e : world.maps("ellipsoids")) {
    const Eigen::Vector3f radii = read_size(e, "radii");
    const Eigen::Vector3f center = place(e, ground, "center", radii.z());
    solids.push_back(
        Solid{Ellipsoid{center, radii}, read_material(e, materials, "material", "foliage")});
    e.finish();
  }
}

// A tree is a trunk (cylinder) with a crown (ellipsoid) centred on the trunk's top.
void read_trees(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                std::vector<Solid>& solids) {
  for (YamlMap t : world.maps("trees")) {
    const Eigen::Vector3f base = place(t, ground, "base", 0.0);
    const float radius = static_cast<float>(t.number("trunk_radius", 0.2, kPositiveLength));
    const float height = static_cast<float>(t.number("trunk_height", 3.0, kPositiveLength));
    const auto r =
        t.numbers("crown_radii", {2.5, 2.5, 2.0}, {3}, kPositiveLength, "radii [x, y, z]");
    const Material trunk = read_material(t, materials, "trunk_material", "tree_bark");
    const Material crown = read_material(t, materials, "crown_material", "foliage");
    solids.push_back(Solid{Cylinder{base, radius, height}, trunk});
    const Eigen::Vector3f top = base + Eigen::Vector3f(0.0f, 0.0f, height);
    solids.push_back(Solid{Ellipsoid{top, Eigen::Vector3d(r[0], r[1], r[2]).cast<float>()}, crown});
    t.finish();
  }
}

}  // namespace

WorldParts read_world(YamlMap world, const MaterialTable& materials) {
  WorldParts parts{read_ground(world.map("ground"), materials), {}};
  const HeightField& ground = parts.ground.surface;
  read_boxes(world, ground, materials, parts.solids);
  read_cylinders(world, ground, materials, parts.solids);
  read_ellipsoids(world, ground, materials, parts.solids);
  read_trees(world, ground, materials, parts.solids);
  read_walls(world, ground, materials, parts.solids);
  world.finish();
  return parts;
}

}  // namespace lrodom::sim
