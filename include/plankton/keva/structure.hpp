// SPDX-License-Identifier: MIT
/// @file keva/structure.hpp
/// A target structure: named planks of one size with poses in the structure frame (z = 0 is the table
/// surface, z up), plus the per-plank geometry queries the validation and the abstract model need.
#pragma once

#include <plankton/core/error.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/keva/plank.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace plankton::keva {

/// A 2-D point (x, y) in the table plane.
using Vec2 = Eigen::Vector2d;

/// Axis-aligned bounding box of a structure in metres.
struct Bounds {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());   ///< lower corner
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());  ///< upper corner
  /// Grow to include `p`.
  void add(const Vec3& p) noexcept {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  /// Extent (max - min), zero for an empty box.
  [[nodiscard]] Vec3 size() const noexcept { return (max - min).cwiseMax(Vec3::Zero()); }
};

/// Named planks of one size; the planks' order is their index everywhere (support graphs, orders, PDDL).
struct Structure {
  std::string name = "structure";  ///< free text (library name, file stem)
  PlankSize size{};                ///< the plank model every plank uses
  std::vector<Plank> planks;       ///< the planks, poses of their centres

  /// Number of planks.
  [[nodiscard]] std::size_t count() const noexcept { return planks.size(); }
  /// Index of the plank called `name`, if any.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view plank) const noexcept {
    for (std::size_t i = 0; i < planks.size(); ++i)
      if (planks[i].name == plank) return i;
    return std::nullopt;
  }
  /// Add a plank (the caller keeps names unique; `validate_names` checks).
  Structure& add(std::string plank, const Pose& pose) {
    planks.push_back(Plank{std::move(plank), pose});
    return *this;
  }
  /// Add a plank by orientation, yaw (rad) and centre position.
  Structure& add(std::string plank, Orientation o, double yaw, const Vec3& centre) {
    Pose T = Pose::Identity();
    T.linear() = canonical_rotation(o, yaw);
    T.translation() = centre;
    return add(std::move(plank), T);
  }
  /// The 8 corners of plank i in the structure frame.
  [[nodiscard]] std::array<Vec3, 8> corners(std::size_t i) const noexcept {
    const Vec3 h = size.half_extents();
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k)
      c[static_cast<std::size_t>(k)] =
          planks[i].pose * Vec3((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
    return c;
  }
  /// Bounding box of all planks.
  [[nodiscard]] Bounds bounds() const noexcept {
    Bounds b;
    for (std::size_t i = 0; i < planks.size(); ++i)
      for (const Vec3& p : corners(i)) b.add(p);
    return b;
  }
  /// Lowest point of plank i.
  [[nodiscard]] double bottom(std::size_t i) const noexcept {
    double z = std::numeric_limits<double>::infinity();
    for (const Vec3& p : corners(i)) z = std::min(z, p.z());
    return z;
  }
  /// Highest point of plank i.
  [[nodiscard]] double top(std::size_t i) const noexcept {
    double z = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : corners(i)) z = std::max(z, p.z());
    return z;
  }
  /// Orientation of plank i (throws `plankton.keva.plank.tilted` if it is tilted beyond `tolerance`).
  [[nodiscard]] Orientation orientation(std::size_t i, double tolerance = default_tilt_tolerance) const {
    return orientation_of(planks[i].pose, planks[i].name, tolerance);
  }
  /// Throws `plankton.keva.structure.empty` for zero planks, `.duplicate_name` / `.empty_name` for bad names.
  void validate_names(const std::string& file = {}) const {
    if (planks.empty())
      ::plankton::detail::throw_input_error("plankton.keva.structure.empty", SourceLocation{file, 0, 0, "planks"},
                                "the structure has no planks");
    std::unordered_map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < planks.size(); ++i) {
      const std::string field = "planks[" + std::to_string(i) + "].name";
      if (planks[i].name.empty())
        ::plankton::detail::throw_input_error("plankton.keva.structure.empty_name", SourceLocation{file, 0, 0, field},
                                  "plank " + std::to_string(i) + " has an empty name");
      auto [it, fresh] = seen.emplace(planks[i].name, i);
      if (!fresh)
        ::plankton::detail::throw_input_error("plankton.keva.structure.duplicate_name", SourceLocation{file, 0, 0, field},
                                  "plank name '" + planks[i].name + "' is used by planks " +
                                      std::to_string(it->second) + " and " + std::to_string(i));
      const Vec3 t = planks[i].pose.translation();
      if (!t.allFinite() || !planks[i].pose.linear().allFinite())
        ::plankton::detail::throw_input_error("plankton.keva.structure.not_finite", SourceLocation{file, 0, 0, field},
                                  "plank '" + planks[i].name + "' has a non-finite pose");
    }
  }
};

}  // namespace plankton::keva
