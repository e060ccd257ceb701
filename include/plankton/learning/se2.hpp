// SPDX-License-Identifier: MIT
/// @file learning/se2.hpp
/// The SE(2) rigid-body robot of the learning module as a motion-layer space and validity checker:
/// configurations (x, y, theta) in a `motion::JointSpace<3>` (theta in [-pi, pi], not wrapped: the
/// planner turns the other way round instead of crossing +-pi), and an exact rectangle-vs-rectangles
/// checker (separating axis theorem, Gottschalk, Lin & Manocha 1996) that counts its checks.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include <Eigen/Core>

#include <plankton/learning/environment.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::learning {

/// Configuration space of the SE(2) robot: (x, y, theta).
using Se2Space = motion::JointSpace<3>;
/// An SE(2) configuration (x, y, theta).
using Se2State = Se2Space::State;

/// The SE(2) space of `env`: x in [0, width], y in [0, height], theta in [-pi, pi]; theta is weighted by
/// (robot length / 2)^2 so that a unit of distance is about a metre of corner motion.
[[nodiscard]] inline Se2Space make_se2_space(const Environment& env) {
  const double r = 0.5 * env.robot.length;
  return Se2Space(Se2State(0.0, 0.0, -std::numbers::pi), Se2State(env.width, env.height, std::numbers::pi),
                  Se2State(1.0, 1.0, r * r));
}

/// Exact validity of the rectangle robot in an environment: the robot (an oriented rectangle) must lie
/// inside the workspace and overlap no obstacle. Counts checks (a `motion::CountingChecker`).
class Se2Checker {
 public:
  /// Check against `env` (kept by reference).
  explicit Se2Checker(const Environment& env) noexcept : env_(&env) {}

  /// True when configuration q = (x, y, theta) is collision-free and inside the workspace.
  [[nodiscard]] bool is_valid(const Se2State& q) noexcept {
    ++checks_;
    return valid_at(q[0], q[1], q[2]);
  }
  /// Validity without counting (for rendering and tests).
  [[nodiscard]] bool valid_at(double x, double y, double theta) const noexcept {
    const double c = std::cos(theta), s = std::sin(theta);
    const double hl = 0.5 * env_->robot.length, hw = 0.5 * env_->robot.width;
    // half extents of the robot's axis-aligned bounding box
    const double ex = std::abs(c) * hl + std::abs(s) * hw, ey = std::abs(s) * hl + std::abs(c) * hw;
    if (x - ex < 0.0 || x + ex > env_->width || y - ey < 0.0 || y + ey > env_->height) return false;
    for (const Rect& r : env_->obstacles) {
      // axes of the world: AABB overlap
      const double rcx = 0.5 * (r.x0 + r.x1), rcy = 0.5 * (r.y0 + r.y1);
      const double rhx = 0.5 * (r.x1 - r.x0), rhy = 0.5 * (r.y1 - r.y0);
      const double dx = rcx - x, dy = rcy - y;
      if (std::abs(dx) >= ex + rhx || std::abs(dy) >= ey + rhy) continue;
      // axes of the robot: project the obstacle onto the robot's x and y axes
      const double px = std::abs(dx * c + dy * s), py = std::abs(-dx * s + dy * c);
      const double ox = std::abs(c) * rhx + std::abs(s) * rhy, oy = std::abs(s) * rhx + std::abs(c) * rhy;
      if (px >= hl + ox || py >= hw + oy) continue;
      return false;
    }
    return true;
  }
  /// State checks made.
  [[nodiscard]] std::uint64_t checks() const noexcept { return checks_; }
  /// Zero the counter.
  void reset_counters() noexcept { checks_ = 0; }
  /// The environment.
  [[nodiscard]] const Environment& environment() const noexcept { return *env_; }

 private:
  const Environment* env_;
  std::uint64_t checks_ = 0;
};

/// The motion validator used throughout the module: segments discretised at `resolution`
/// (L-infinity over x, y in metres and theta in radians).
using Se2MotionValidator = motion::DiscreteMotionValidator<Se2Space, Se2Checker>;

/// Default motion-check resolution (metres / radians between checked states).
inline constexpr double default_se2_resolution = 0.04;

}  // namespace plankton::learning
