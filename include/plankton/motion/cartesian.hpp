// SPDX-License-Identifier: MIT
/// @file motion/cartesian.hpp
/// Straight-line Cartesian moves of the TCP (pre-grasp -> grasp, lift, retreat): the line from the current
/// TCP pose to a target pose is cut into small steps (translation linear, rotation by slerp); each step is
/// solved by damped-least-squares IK (Wampler 1986; Nakamura & Hanafusa 1986: dq = J^T (J J^T + lambda^2 I)^-1 e)
/// seeded from the previous step. A step is accepted only if IK converged, the joints are within limits,
/// no joint moved more than `max_joint_step` since the previous step (no IK branch jump), and the checker
/// accepts the joint-space segment from the previous step. Otherwise the move stops with a clear reason.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <plankton/core/pose.hpp>
#include <plankton/core/status.hpp>
#include <plankton/motion/checker.hpp>

namespace plankton::motion {

/// What Cartesian moves need from a robot (the kinematics robots satisfy it): `R::Config`, `tcp(q)` -> Pose
/// (base frame), `jacobian(q)` (6 x dof geometric Jacobian, rows linear then angular velocity, base
/// frame), and position limits `lower()` / `upper()`.
template <class R>
concept CartesianRobot = requires(const R& r, const typename R::Config& q) {
  typename R::Config;
  { r.tcp(q) } -> std::convertible_to<Pose>;
  { r.jacobian(q).rows() } -> std::convertible_to<Eigen::Index>;
  { r.jacobian(q).cols() } -> std::convertible_to<Eigen::Index>;
  { r.lower() } -> std::convertible_to<typename R::Config>;
  { r.upper() } -> std::convertible_to<typename R::Config>;
};

/// A checker that accepts everything (Cartesian moves without collision checking).
struct AlwaysValid {
  /// Always true.
  template <class S>
  bool is_valid(const S&) noexcept {
    return true;
  }
  /// Always true.
  template <class S>
  bool is_motion_valid(const S&, const S&) noexcept {
    return true;
  }
};

/// Settings of cartesian_line().
struct CartesianSettings {
  double max_translation_step = 0.005;  ///< line discretisation: metres per step
  double max_rotation_step = 0.02;      ///< line discretisation: radians per step
  double max_joint_step = 0.1;          ///< continuity bound: max change of any joint between steps (rad)
  double position_tolerance = 1e-4;     ///< IK convergence: TCP position error (m)
  double orientation_tolerance = 1e-3;  ///< IK convergence: TCP orientation error (rad)
  int max_iterations = 100;             ///< DLS iterations per step
  double damping = 0.01;                ///< lambda of the damped least squares
  double max_iteration_step = 0.2;      ///< cap on one DLS update (rad, per joint)
};

/// Why a Cartesian move stopped.
enum class CartesianFailure : std::uint8_t {
  none,           ///< the whole line was followed
  invalid_start,  ///< the start configuration is out of limits or invalid
  unreachable,    ///< IK did not converge at a step (pose outside the workspace or singular)
  joint_limit,    ///< IK needed to leave the joint limits
  joint_jump,     ///< consecutive steps differ by more than max_joint_step (branch change)
  collision,      ///< the checker rejected the state or the segment from the previous step
};

/// Stable lowercase name of a CartesianFailure.
[[nodiscard]] constexpr std::string_view to_string(CartesianFailure f) noexcept {
  switch (f) {
    case CartesianFailure::none: return "none";
    case CartesianFailure::invalid_start: return "invalid_start";
    case CartesianFailure::unreachable: return "unreachable";
    case CartesianFailure::joint_limit: return "joint_limit";
    case CartesianFailure::joint_jump: return "joint_jump";
    case CartesianFailure::collision: return "collision";
  }
  return "unknown";
}

/// Result of a Cartesian move.
template <class Config>
struct CartesianResult {
  Status status = Status::failed;                     ///< solved, or failed / invalid_start with `failure` saying why
  CartesianFailure failure = CartesianFailure::none;  ///< reason when not solved
  std::vector<Config> path;           ///< joint waypoints from the start up to the last accepted step
  double fraction = 0.0;              ///< fraction of the line achieved (1 when solved)
  std::size_t steps = 0;              ///< steps the line was cut into
  std::size_t failed_step = 0;        ///< index of the step that failed (when not solved)
  double max_position_error = 0.0;    ///< largest TCP position error at accepted steps (m)
  double max_orientation_error = 0.0; ///< largest TCP orientation error at accepted steps (rad)
  std::uint64_t ik_iterations = 0;    ///< DLS iterations in total
  /// True when the whole line was followed.
  [[nodiscard]] bool ok() const noexcept { return status == Status::solved; }
};

namespace detail {
/// 6-vector pose error [p_t - p; log(R_t R^T)] in the base frame (matches a base-frame geometric Jacobian).
inline Eigen::Matrix<double, 6, 1> pose_error(const Pose& target, const Pose& current) noexcept {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.axis() * aa.angle();
  if (!e.tail<3>().allFinite()) e.tail<3>().setZero();
  return e;
}
}  // namespace detail

/// Move the TCP of `robot` on the straight line from tcp(start) to `target` (see file comment).
template <class R, class Checker>
  requires CartesianRobot<R>
[[nodiscard]] CartesianResult<typename R::Config> cartesian_line(const R& robot, Checker& checker,
                                                                 const typename R::Config& start, const Pose& target,
                                                                 const CartesianSettings& settings = {}) {
  static_assert(MotionValidator<Checker, typename R::Config>,
                "plankton::motion::cartesian_line requires Checker::is_valid / is_motion_valid on R::Config");
  using Config = typename R::Config;
  CartesianResult<Config> res;
  const Config lo = robot.lower(), hi = robot.upper();
  auto within = [&](const Config& q) { return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all(); };
  if (start.size() != lo.size() || !start.allFinite() || !within(start) || !checker.is_valid(start)) {
    res.status = Status::invalid_start;
    res.failure = CartesianFailure::invalid_start;
    return res;
  }
  res.path.push_back(start);
  const Pose T0 = robot.tcp(start);
  const Eigen::Vector3d dp = target.translation() - T0.translation();
  const Eigen::Quaterniond q0(T0.linear()), q1(target.linear());
  const double angle = q0.angularDistance(q1);
  const auto steps = static_cast<std::size_t>(std::max({1.0, std::ceil(dp.norm() / settings.max_translation_step),
                                                          std::ceil(angle / settings.max_rotation_step)}));
  res.steps = steps;
  Config q = start, prev = start;
  const Eigen::Index n = start.size();
  Eigen::Matrix<double, 6, 6> A;
  const double lambda2 = settings.damping * settings.damping;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(steps);
    Pose Tk = Pose::Identity();
    Tk.translation() = T0.translation() + s * dp;
    Tk.linear() = q0.slerp(s, q1).toRotationMatrix();
    // damped least squares, seeded from the previous step
    bool converged = false, hit_limit = false;
    double ep = 0.0, er = 0.0;
    for (int it = 0; it < settings.max_iterations; ++it) {
      ++res.ik_iterations;
      const Eigen::Matrix<double, 6, 1> e = detail::pose_error(Tk, robot.tcp(q));
      ep = e.head<3>().norm();
      er = e.tail<3>().norm();
      if (ep <= settings.position_tolerance && er <= settings.orientation_tolerance) {
        converged = true;
        break;
      }
      const auto J = robot.jacobian(q);
      A.noalias() = J * J.transpose();
      A.diagonal().array() += lambda2;
      Eigen::Matrix<double, Eigen::Dynamic, 1> dq = J.transpose() * A.ldlt().solve(e);
      const double m = dq.cwiseAbs().maxCoeff();
      if (m > settings.max_iteration_step) dq *= settings.max_iteration_step / m;
      for (Eigen::Index i = 0; i < n; ++i) {
        double v = q[i] + dq[i];
        if (v < lo[i] || v > hi[i]) hit_limit = true;
        q[i] = std::clamp(v, lo[i], hi[i]);
      }
    }
    CartesianFailure why = CartesianFailure::none;
    if (!converged)
      why = hit_limit ? CartesianFailure::joint_limit : CartesianFailure::unreachable;
    else if ((q - prev).cwiseAbs().maxCoeff() > settings.max_joint_step)
      why = CartesianFailure::joint_jump;
    else if (!checker.is_motion_valid(prev, q))
      why = CartesianFailure::collision;
    if (why != CartesianFailure::none) {
      res.status = Status::failed;
      res.failure = why;
      res.failed_step = k;
      res.fraction = static_cast<double>(k - 1) / static_cast<double>(steps);
      return res;
    }
    res.max_position_error = std::max(res.max_position_error, ep);
    res.max_orientation_error = std::max(res.max_orientation_error, er);
    res.path.push_back(q);
    prev = q;
  }
  res.status = Status::solved;
  res.fraction = 1.0;
  return res;
}

/// Translate the TCP by `delta` (base frame) along a straight line, keeping its orientation.
template <class R, class Checker>
  requires CartesianRobot<R>
[[nodiscard]] CartesianResult<typename R::Config> cartesian_translate(const R& robot, Checker& checker,
                                                                      const typename R::Config& start,
                                                                      const Eigen::Vector3d& delta,
                                                                      const CartesianSettings& settings = {}) {
  Pose target = robot.tcp(start);
  target.translation() += delta;
  return cartesian_line(robot, checker, start, target, settings);
}

}  // namespace plankton::motion
