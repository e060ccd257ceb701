// SPDX-License-Identifier: MIT
/// @file tamp/trajectory.hpp
/// Timed whole-robot joint trajectories for `result.json`: samples at a fixed control period (t_k = k * period),
/// positions and velocities, and the settings of their time parameterisation (tamp/timing.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/error.hpp>
#include <plankton/motion/time_parameterization.hpp>

namespace plankton::tamp {

/// One sample of a timed trajectory.
struct TrajectoryPoint {
  double t = 0;          ///< time since the start (s)
  Eigen::VectorXd q;     ///< joint positions (whole robot)
  Eigen::VectorXd qd;    ///< joint velocities
};

/// Settings of the execution-grade time parameterisation of a build (tamp/timing.hpp).
struct TimingSettings {
  double speed_scale = 1.0;       ///< fraction of the robot's velocity limits used, in (0, 1]
  double accel_scale = 1.0;       ///< fraction of the robot's acceleration limits used, in (0, 1]
  double control_period = 0.0;    ///< sample period (s); 0: the robot's (`RobotSetup::control_period`)
  double free_deviation = 0.1;    ///< corner blends of free-space motions: largest distance from the corner (rad)
  double line_deviation = 0.0005; ///< corner blends on and at the ends of straight-line moves (rad)
  double line_tolerance = 0.001;  ///< the TCP stays this close to a straight-line move's segment (m)
  /// TOPP-RA runs at this fraction of the declared limits: the numerical headroom that keeps finite differences of
  /// the sampled velocities within the declared acceleration limits.
  double limit_margin = 0.99;
  int max_repairs = 60;           ///< per move: blends made smaller (collision, line deviation) before giving up
  double grid_step = 0.005;       ///< TOPP-RA grid step along the path (rad; arcs are refined, `motion::time_parameterize`)
};

/// Check a scale of TimingSettings: in (0, 1]. @throws InputError `plankton.tamp.timing.scale`.
inline void check_timing(const TimingSettings& s) {
  auto check = [](double v, const char* name) {
    if (!(v > 0.0 && v <= 1.0))
      plankton::detail::throw_input_error("plankton.tamp.timing.scale", {"<timing>", 0, 0, name},
                                          std::string(name) + " must be in (0, 1], got " + std::to_string(v));
  };
  check(s.speed_scale, "speed_scale");
  check(s.accel_scale, "accel_scale");
  if (!(s.control_period >= 0.0) || s.control_period > 1.0)
    plankton::detail::throw_input_error("plankton.tamp.timing.period", {"<timing>", 0, 0, "control_period"},
                                        "control_period must be in (0, 1] s (0: the robot's), got " + std::to_string(s.control_period));
}

/// A timed trajectory sampled at a fixed period: points[k].t = k * period.
struct Trajectory {
  std::vector<TrajectoryPoint> points;  ///< samples
  double period = 0.0;                  ///< sample period (s)
  /// Time of the last sample (0 when empty).
  [[nodiscard]] double duration() const noexcept { return points.empty() ? 0.0 : points.back().t; }

  /// Start at rest at `q` (only when empty).
  void start(const Eigen::VectorXd& q) {
    if (points.empty()) points.push_back({0.0, q, Eigen::VectorXd::Zero(q.size())});
  }

  /// Append the samples of `m` (same period; its first sample is the last point, at rest, and is not repeated).
  void append(const motion::Trajectory<Eigen::VectorXd>& m) {
    if (m.positions.empty()) return;
    start(m.positions.front());
    for (std::size_t j = 1; j < m.positions.size(); ++j)
      points.push_back({static_cast<double>(points.size()) * period, m.positions[j], m.velocities[j]});
  }
  /// Append the samples of `m`, moving them out of it.
  void append(motion::Trajectory<Eigen::VectorXd>&& m) {
    if (m.positions.empty()) return;
    start(m.positions.front());
    for (std::size_t j = 1; j < m.positions.size(); ++j)
      points.push_back({static_cast<double>(points.size()) * period, std::move(m.positions[j]), std::move(m.velocities[j])});
  }
};

}  // namespace plankton::tamp
