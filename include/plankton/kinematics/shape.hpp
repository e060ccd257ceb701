// SPDX-License-Identifier: MIT
/// @file kinematics/shape.hpp
/// Collision primitives fixed in a link frame (box, capsule, sphere, cylinder) and the per-link description
/// (`LinkInfo`) every robot model exposes to the collision layer.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <plankton/core/pose.hpp>

namespace plankton::kinematics {

/// Kind of a collision primitive.
enum class ShapeType : std::uint8_t {
  box,       ///< box with `half_extents`, centred on the shape frame
  capsule,   ///< segment of `length` along local z (centred) swept by a sphere of `radius`
  sphere,    ///< sphere of `radius` at the shape-frame origin
  cylinder,  ///< cylinder of `radius` and height `length` along local z (centred)
};

/// Stable lowercase name of a shape type ("box", "capsule", ...).
[[nodiscard]] constexpr std::string_view to_string(ShapeType t) noexcept {
  switch (t) {
    case ShapeType::box: return "box";
    case ShapeType::capsule: return "capsule";
    case ShapeType::sphere: return "sphere";
    case ShapeType::cylinder: return "cylinder";
  }
  return "unknown";
}

/// A collision primitive fixed in a link frame.
struct Shape {
  ShapeType type = ShapeType::sphere;  ///< kind of primitive
  Pose origin = Pose::Identity();      ///< shape frame in the link frame (capsule/cylinder axis = local z, centred)
  Vec3 half_extents{0, 0, 0};          ///< box half sizes
  double radius = 0;                   ///< capsule/cylinder/sphere radius
  double length = 0;                   ///< capsule: distance between the cap centres; cylinder: height

  /// Axis-aligned box from its min/max corners in the link frame.
  [[nodiscard]] static Shape box_from_aabb(const Vec3& lo, const Vec3& hi) noexcept {
    Shape s;
    s.type = ShapeType::box;
    s.origin = Pose::Identity();
    s.origin.translation() = 0.5 * (lo + hi);
    s.half_extents = 0.5 * (hi - lo);
    return s;
  }
  /// Capsule through the cap centres `a`, `b` (link frame) with radius `r`; a sphere when a == b.
  [[nodiscard]] static Shape capsule_from_segment(const Vec3& a, const Vec3& b, double r) noexcept {
    Shape s;
    s.radius = r;
    s.origin = Pose::Identity();
    s.origin.translation() = 0.5 * (a + b);
    const Vec3 d = b - a;
    s.length = d.norm();
    if (s.length < 1e-12) {
      s.type = ShapeType::sphere;
      s.length = 0;
      return s;
    }
    s.type = ShapeType::capsule;
    s.origin.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / s.length).toRotationMatrix();
    return s;
  }
  /// Sphere of radius `r` centred at `c` (link frame).
  [[nodiscard]] static Shape sphere_at(const Vec3& c, double r) noexcept {
    Shape s;
    s.type = ShapeType::sphere;
    s.origin = Pose::Identity();
    s.origin.translation() = c;
    s.radius = r;
    return s;
  }
  /// Cylinder of radius `r` and height `h` with its axis along `axis` through centre `c` (link frame).
  [[nodiscard]] static Shape cylinder_at(const Vec3& c, const Vec3& axis, double r, double h) noexcept {
    Shape s;
    s.type = ShapeType::cylinder;
    s.origin = Pose::Identity();
    s.origin.translation() = c;
    s.origin.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
    s.radius = r;
    s.length = h;
    return s;
  }
};

/// One link of a robot model: URDF name, parent link index (-1 for the base) and its collision shapes.
struct LinkInfo {
  std::string_view name;      ///< URDF link name (storage owned by the model, valid for its lifetime)
  int parent = -1;            ///< index of the parent link, -1 for the root
  std::vector<Shape> shapes;  ///< collision primitives in this link's frame (may be empty)
};

}  // namespace plankton::kinematics
