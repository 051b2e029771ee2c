#include "tools/sim/world/shapes.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace lrodom::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The part of the ray inside a convex solid, [in, out], with the surface normal at either end.
// Every shape here is an intersection of slabs and quadrics, each of which gives such a span.
struct Span {
  float in = -kInf;
  float out = kInf;
  Eigen::Vector3f in_normal = Eigen::Vector3f::Zero();
  Eigen::Vector3f out_normal = Eigen::Vector3f::Zero();

  void clip(float t0, const Eigen::Vector3f& n0, float t1, const Eigen::Vector3f& n1) noexcept {
    if (t0 > in) {
      in = t0;
      in_normal = n0;
    }
    if (t1 < out) {
      out = t1;
      out_normal = n1;
    }
  }
};

std::optional<SurfaceHit> first_crossing(const Span& span, float max_distance) noexcept {
  if (span.in > span.out) return std::nullopt;
  if (span.in >= 0.0f) {
    if (span.in <= max_distance) return SurfaceHit{span.in, span.in_normal};
    return std::nullopt;
  }
  if (span.out >= 0.0f && span.out <= max_distance) return SurfaceHit{span.out, span.out_normal};
  return std::nullopt;
}

// Clips the span to lo <= origin + t * direction <= hi along one axis; false if the ray misses the
// slab altogether. normal_axis is the outward normal of the slab's upper face.
bool clip_slab(Span& span, float origin, float direction, float lo, float hi,
               const Eigen::Vector3f& normal_axis) noexcept {
  if (direction == 0.0f) return origin >= lo && origin <= hi;
  float t0 = (lo - origin) / direction;
  float t1 = (hi - origin) / direction;
  if (direction > 0.0f) {
    span.clip(t0, -normal_axis, t1, normal_axis);
  } else {
    std::swap(t0, t1);
    span.clip(t0, normal_axis, t1, -normal_axis);
  }
  return true;
}

// Roots of a t^2 + 2 half_b t + c = 0 in ascending order, in the form that keeps precision when
// the ray starts close to the surface; false if there are none.
bool solve_quadratic(float a, float half_b, float c, float& t0, float& t1) noexcept {
  const float discriminant = half_b * half_b - a * c;
  if (discriminant < 0.0f) return false;
  const float q = -(half_b + std::copysign(std::sqrt(discriminant), half_b));
  if (q == 0.0f) {
    t0 = t1 = 0.0f;
    return true;
  }
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

}  // namespace

OrientedBox make_box(const Eigen::Vector3f& center, const Eigen::Vector3f& size,
                     float yaw) noexcept {
  return {center, 0.5f * size, std::cos(yaw), std::sin(yaw)};
}

std::optional<SurfaceHit> intersect(const OrientedBox& box, const Ray& ray,
                                    float max_distance) noexcept {
  const float c = box.cos_yaw;
  const float s = box.sin_yaw;
  // The slab test runs in the box frame, reached by turning the world by -yaw about z.
  const Eigen::Vector3f rel = ray.origin - box.center;
  const Eigen::Vector3f o(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
  const Eigen::Vector3f& d_world = ray.direction;
  const Eigen::Vector3f d(c * d_world.x() + s * d_world.y(), -s * d_world.x() + c * d_world.y(),
                          d_world.z());
  Span span;
  for (int axis = 0; axis < 3; ++axis) {
    if (!clip_slab(span, o[axis], d[axis], -box.half_size[axis], box.half_size[axis],
                   Eigen::Vector3f::Unit(axis))) {
      return std::nullopt;
    }
  }
  std::optional<SurfaceHit> hit = first_crossing(span, max_distance);
  if (hit) {
    const Eigen::Vector3f n = hit->normal;
    hit->normal = Eigen::Vector3f(c * n.x() - s * n.y(), s * n.x() + c * n.y(), n.z());
  }
  return hit;
}

std::optional<SurfaceHit> intersect(const Cylinder& cylinder, const Ray& ray,
                                    float max_distance) noexcept {
  const Eigen::Vector3f& o = ray.origin;
  const Eigen::Vector3f& d = ray.direction;
  const float ox = o.x() - cylinder.base.x();
  const float oy = o.y() - cylinder.base.y();
  const float r2 = cylinder.radius * cylinder.radius;
  Span span;
  if (!clip_slab(span, o.z(), d.z(), cylinder.base.z(), cylinder.base.z() + cylinder.height,
                 Eigen::Vector3f::UnitZ())) {
    return std::nullopt;
  }
  const float a = d.x() * d.x() + d.y() * d.y();
  const float c = ox * ox + oy * oy - r2;
  if (a == 0.0f) {
    // A vertical ray never crosses the mantle: it is inside the infinite cylinder or not.
    if (c > 0.0f) return std::nullopt;
  } else {
    float t0 = 0.0f;
    float t1 = 0.0f;
    if (!solve_quadratic(a, ox * d.x() + oy * d.y(), c, t0, t1)) return std::nullopt;
    const auto mantle_normal = [&](float t) {
      return Eigen::Vector3f((ox + t * d.x()) / cylinder.radius, (oy + t * d.y()) / cylinder.radius,
                             0.0f);
    };
    span.clip(t0, mantle_normal(t0), t1, mantle_normal(t1));
  }
  return first_crossing(span, max_distance);
}

std::optional<SurfaceHit> intersect(const Ellipsoid& ellipsoid, const Ray& ray,
                                    float max_distance) noexcept {
  // Scaled by the radii the ellipsoid is the unit sphere; ray parameters stay the same.
  const Eigen::Vector3f rel = ray.origin - ellipsoid.center;
  const Eigen::Vector3f o = rel.cwiseQuotient(ellipsoid.radii);
  const Eigen::Vector3f d = ray.direction.cwiseQuotient(ellipsoid.radii);
  float t0 = 0.0f;
  float t1 = 0.0f;
  if (!solve_quadratic(d.squaredNorm(), o.dot(d), o.squaredNorm() - 1.0f, t0, t1)) {
    return std::nullopt;
  }
  // The gradient of |x / r|^2 points outward.
  const Eigen::Vector3f inv_r2 = ellipsoid.radii.cwiseProduct(ellipsoid.radii).cwiseInverse();
  const auto normal = [&](float t) {
    return (rel + t * ray.direction).cwiseProduct(inv_r2).normalized().eval();
  };
  if (t0 >= 0.0f) {
    if (t0 <= max_distance) return SurfaceHit{t0, normal(t0)};
    return std::nullopt;
  }
  if (t1 >= 0.0f && t1 <= max_distance) return SurfaceHit{t1, normal(t1)};
  return std::nullopt;
}

std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray,
                                    float max_distance) noexcept {
  return std::visit([&](const auto& s) { return intersect(s, ray, max_distance); }, shape);
}

namespace {

Aabb bounds_of(const OrientedBox& box) noexcept {
  const float c = std::abs(box.cos_yaw);
  const float s = std::abs(box.sin_yaw);
  const Eigen::Vector3f& h = box.half_size;
  const Eigen::Vector3f extent(c * h.x() + s * h.y(), s * h.x() + c * h.y(), h.z());
  return {box.center - extent, box.center + extent};
}

Aabb bounds_of(const Cylinder& cylinder) noexcept {
  const Eigen::Vector3f r(cylinder.radius, cylinder.radius, 0.0f);
  return {cylinder.base - r, cylinder.base + r + Eigen::Vector3f(0.0f, 0.0f, cylinder.height)};
}

Aabb bounds_of(const Ellipsoid& ellipsoid) noexcept {
  return {ellipsoid.center - ellipsoid.radii, ellipsoid.center + ellipsoid.radii};
}

}  // namespace

Aabb bounds(const Shape& shape) noexcept {
  return std::visit([](const auto& s) { return bounds_of(s); }, shape);
}

}  // namespace lrodom::sim
