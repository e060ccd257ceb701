// SPDX-License-Identifier: MIT
/// @file keva/plank.hpp
/// Plank sizes (default lab size, KAPLA, KEVA, user sizes), the three abstract orientations of the thesis
/// (horizontal, vertical, sideways) and their classification from a pose, with an angular tolerance.
///
/// A plank's local frame: x along its length, y along its width, z along its thickness, origin at the centre.
#pragma once

#include <plankton/core/error.hpp>
#include <plankton/core/pose.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace plankton::keva {

/// Plank dimensions in metres (length >= width >= thickness > 0).
struct PlankSize {
  double length = 0.11768;    ///< along the local x axis
  double width = 0.02324;     ///< along the local y axis
  double thickness = 0.00775; ///< along the local z axis

  /// Half extents (x, y, z) of the box.
  [[nodiscard]] Vec3 half_extents() const noexcept { return {length / 2, width / 2, thickness / 2}; }
  /// Volume in m^3.
  [[nodiscard]] double volume() const noexcept { return length * width * thickness; }
  /// Extent along local axis i (0 length, 1 width, 2 thickness).
  [[nodiscard]] double extent(int i) const noexcept { return i == 0 ? length : (i == 1 ? width : thickness); }
  /// Equality of all three dimensions within `tol` metres.
  [[nodiscard]] bool approx(const PlankSize& o, double tol = 1e-9) const noexcept {
    return std::abs(length - o.length) <= tol && std::abs(width - o.width) <= tol &&
           std::abs(thickness - o.thickness) <= tol;
  }

  /// The lab's reference files: 117.68 x 23.24 x 7.75 mm (half extents 0.05884 / 0.01162 / 0.003875).
  [[nodiscard]] static PlankSize lab() noexcept { return {0.11768, 0.02324, 0.00775}; }
  /// KAPLA planks: 117 x 23.4 x 7.8 mm.
  [[nodiscard]] static PlankSize kapla() noexcept { return {0.117, 0.0234, 0.0078}; }
  /// Real KEVA planks: 4.5 x 0.75 x 0.25 inch = 114.3 x 19.05 x 6.35 mm.
  [[nodiscard]] static PlankSize keva() noexcept { return {0.1143, 0.01905, 0.00635}; }
  /// A user size in metres; throws `plankton.keva.plank.bad_size` unless length >= width >= thickness > 0.
  [[nodiscard]] static PlankSize custom(double length, double width, double thickness, std::string field = "plank") {
    if (!(thickness > 0) || !(width >= thickness) || !(length >= width) || !std::isfinite(length))
      ::plankton::detail::throw_input_error("plankton.keva.plank.bad_size", SourceLocation{"", 0, 0, std::move(field)},
                                "plank size must satisfy length >= width >= thickness > 0 (got " +
                                    std::to_string(length) + " x " + std::to_string(width) + " x " +
                                    std::to_string(thickness) + " m)");
    return {length, width, thickness};
  }
  /// Preset by name: "default"/"lab", "kapla", "keva"; throws `plankton.keva.plank.unknown_preset`.
  [[nodiscard]] static PlankSize preset(std::string_view name, std::string field = "plank.preset") {
    if (name == "default" || name == "lab") return lab();
    if (name == "kapla") return kapla();
    if (name == "keva") return keva();
    ::plankton::detail::throw_input_error("plankton.keva.plank.unknown_preset", SourceLocation{"", 0, 0, std::move(field)},
                              "unknown plank preset '" + std::string(name) + "' (valid: default, lab, kapla, keva)");
  }
};

/// The thesis' abstract orientation of a plank (chapter 2.1).
enum class Orientation : unsigned char {
  horizontal,  ///< lying flat: thickness axis vertical
  vertical,    ///< standing on its end: length axis vertical
  sideways,    ///< standing on its long edge: width axis vertical
};

/// Stable lowercase name ("horizontal", "vertical", "sideways").
[[nodiscard]] constexpr std::string_view to_string(Orientation o) noexcept {
  switch (o) {
    case Orientation::horizontal: return "horizontal";
    case Orientation::vertical: return "vertical";
    case Orientation::sideways: return "sideways";
  }
  return "horizontal";
}

/// Parse an orientation name; throws `plankton.keva.plank.unknown_orientation` naming `field`.
[[nodiscard]] inline Orientation orientation_from_string(std::string_view s, std::string field = "orientation") {
  if (s == "horizontal") return Orientation::horizontal;
  if (s == "vertical") return Orientation::vertical;
  if (s == "sideways") return Orientation::sideways;
  ::plankton::detail::throw_input_error("plankton.keva.plank.unknown_orientation", SourceLocation{"", 0, 0, std::move(field)},
                            "unknown orientation '" + std::string(s) + "' (valid: horizontal, vertical, sideways)");
}

/// Local axis (0 length, 1 width, 2 thickness) that is vertical in an orientation.
[[nodiscard]] constexpr int vertical_axis(Orientation o) noexcept {
  return o == Orientation::vertical ? 0 : (o == Orientation::sideways ? 1 : 2);
}

/// Result of classifying a pose (noexcept; `ok` false when the plank is tilted beyond the tolerance).
struct Classification {
  bool ok = false;                              ///< true when one axis is within the tolerance of vertical
  Orientation orientation = Orientation::horizontal;  ///< the orientation (meaningful when ok)
  double tilt = 0;                              ///< angle (rad) between the closest axis and the vertical
  int axis = 2;                                 ///< local axis closest to vertical
};

/// Default angular tolerance of the classification: 5 degrees.
inline constexpr double default_tilt_tolerance = 5.0 * 3.14159265358979323846 / 180.0;

/// Classify the rotation of a plank pose: the local axis closest to the world z axis decides.
[[nodiscard]] inline Classification classify(const Pose& pose, double tolerance = default_tilt_tolerance) noexcept {
  const Eigen::Matrix3d R = pose.linear();
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(R(2, i)) > std::abs(R(2, best))) best = i;
  Classification c;
  c.axis = best;
  c.tilt = std::acos(std::clamp(std::abs(R(2, best)), 0.0, 1.0));
  c.ok = c.tilt <= tolerance;
  c.orientation = best == 0 ? Orientation::vertical : (best == 1 ? Orientation::sideways : Orientation::horizontal);
  return c;
}

/// Orientation of a plank pose; throws `plankton.keva.plank.tilted` (naming `plank` and the angle) when tilted.
[[nodiscard]] inline Orientation orientation_of(const Pose& pose, const std::string& plank,
                                                double tolerance = default_tilt_tolerance) {
  const Classification c = classify(pose, tolerance);
  if (!c.ok) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "plank '%s' is tilted: its %s axis is %.2f deg from vertical (tolerance %.2f deg), so it is "
                  "neither horizontal, vertical nor sideways",
                  plank.c_str(), c.axis == 0 ? "length" : (c.axis == 1 ? "width" : "thickness"),
                  c.tilt * 180.0 / 3.14159265358979323846, tolerance * 180.0 / 3.14159265358979323846);
    ::plankton::detail::throw_input_error("plankton.keva.plank.tilted", SourceLocation{"", 0, 0, plank}, buf);
  }
  return c.orientation;
}

/// The canonical rotation of an orientation turned by `yaw` (rad) about the world z axis:
/// horizontal = Rz(yaw); sideways = Rz(yaw) Rx(90 deg) (width up); vertical = Rz(yaw) Ry(-90 deg) (length up).
[[nodiscard]] inline Eigen::Matrix3d canonical_rotation(Orientation o, double yaw) noexcept {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  constexpr double half_pi = 1.57079632679489661923;
  switch (o) {
    case Orientation::horizontal: return Rz;
    case Orientation::sideways: return Rz * Eigen::AngleAxisd(half_pi, Vec3::UnitX()).toRotationMatrix();
    case Orientation::vertical: return Rz * Eigen::AngleAxisd(-half_pi, Vec3::UnitY()).toRotationMatrix();
  }
  return Rz;
}

/// The rotation with the classified axis made exactly vertical (its sign kept), the others made horizontal.
/// This is how loaded planks are "snapped" before contacts are computed (a plank within the tolerance).
[[nodiscard]] inline Eigen::Matrix3d snap_rotation(const Eigen::Matrix3d& R, int vertical) noexcept {
  const int a = (vertical + 1) % 3, b = (vertical + 2) % 3;  // cyclic: col_b = col_vertical x col_a
  Eigen::Matrix3d S;
  const double s = R(2, vertical) >= 0 ? 1.0 : -1.0;
  S.col(vertical) = Vec3(0, 0, s);
  Vec3 h(R(0, a), R(1, a), 0.0);
  if (h.norm() < 1e-12) {  // cannot happen within the tolerance; keep a valid frame regardless
    h = Vec3(R(0, b), R(1, b), 0.0).cross(Vec3(0, 0, s));
  }
  S.col(a) = h.normalized();
  S.col(b) = S.col(vertical).cross(S.col(a));
  return S;
}

/// A named plank: the pose of its centre (local axes: length, width, thickness) in the structure frame.
struct Plank {
  std::string name;            ///< unique within a structure
  Pose pose = Pose::Identity();  ///< T_structure_plank
};

}  // namespace plankton::keva
