// SPDX-License-Identifier: MIT
/// @file motion/space.hpp
/// Joint (configuration) space: box bounds, optional per-joint weights, weighted Euclidean distance and
/// straight-line interpolation. `N` is the number of joints or `Eigen::Dynamic` (sized at run time).
///
/// The metric is d(a, b) = sqrt(sum_i w_i (a_i - b_i)^2) (w_i = 1 by default). Planners and the
/// nearest-neighbour structures work in "metric coordinates" y_i = sqrt(w_i) x_i, where d is the plain
/// Euclidean distance, so kd-trees and the prolate-hyperspheroid sampler of BIT* stay exact.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>

#include <plankton/core/error.hpp>

namespace plankton::motion {

/// A box-bounded joint space R^N with a weighted Euclidean metric (OMPL's RealVectorStateSpace, weighted).
template <int N>
class JointSpace {
 public:
  /// A configuration: one value per joint (radians or metres).
  using State = Eigen::Matrix<double, N, 1>;
  /// Compile-time dimension (`Eigen::Dynamic` when sized at run time).
  static constexpr int compile_dimension = N;

  /// Space with bounds `lower` <= q <= `upper` and unit weights.
  /// @throws InputError `plankton.motion.space.bounds` when sizes differ, a bound is not finite or lower > upper.
  JointSpace(const State& lower, const State& upper) : JointSpace(lower, upper, State::Ones(lower.size())) {}

  /// Space with bounds and per-joint weights w_i > 0 (distance sqrt(sum w_i dq_i^2)).
  /// @throws InputError `plankton.motion.space.bounds` / `plankton.motion.space.weights` on bad input.
  JointSpace(const State& lower, const State& upper, const State& weights)
      : lower_(lower), upper_(upper), weights_(weights), sqrt_weights_(weights.cwiseSqrt()) {
    if (lower.size() != upper.size() || lower.size() == 0)
      plankton::detail::throw_input_error("plankton.motion.space.bounds", {"<JointSpace>", 0, 0, "upper"},
                                "expected lower and upper bounds of the same non-zero size, got " +
                                    std::to_string(lower.size()) + " and " + std::to_string(upper.size()));
    if (weights.size() != lower.size())
      plankton::detail::throw_input_error("plankton.motion.space.weights", {"<JointSpace>", 0, 0, "weights"},
                                "expected " + std::to_string(lower.size()) + " weights, got " +
                                    std::to_string(weights.size()));
    for (Eigen::Index i = 0; i < lower.size(); ++i) {
      if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
        plankton::detail::throw_input_error("plankton.motion.space.bounds",
                                  {"<JointSpace>", 0, 0, "lower[" + std::to_string(i) + "]"},
                                  "joint " + std::to_string(i) + " bounds must be finite with lower <= upper, got [" +
                                      std::to_string(lower[i]) + ", " + std::to_string(upper[i]) + "]");
      if (!(weights[i] > 0.0) || !std::isfinite(weights[i]))
        plankton::detail::throw_input_error("plankton.motion.space.weights",
                                  {"<JointSpace>", 0, 0, "weights[" + std::to_string(i) + "]"},
                                  "joint weights must be finite and > 0, got " + std::to_string(weights[i]));
    }
  }

  /// Number of joints.
  [[nodiscard]] int dimension() const noexcept { return static_cast<int>(lower_.size()); }
  /// Lower joint bounds.
  [[nodiscard]] const State& lower() const noexcept { return lower_; }
  /// Upper joint bounds.
  [[nodiscard]] const State& upper() const noexcept { return upper_; }
  /// Per-joint metric weights.
  [[nodiscard]] const State& weights() const noexcept { return weights_; }
  /// sqrt of the weights (scale from joint to metric coordinates).
  [[nodiscard]] const State& sqrt_weights() const noexcept { return sqrt_weights_; }

  /// Weighted Euclidean distance d(a, b).
  [[nodiscard]] double distance(const State& a, const State& b) const noexcept {
    return std::sqrt(squared_distance(a, b));
  }
  /// d(a, b)^2 (cheaper; monotone in d).
  [[nodiscard]] double squared_distance(const State& a, const State& b) const noexcept {
    return ((a - b).cwiseProduct(sqrt_weights_)).squaredNorm();
  }
  /// Point a + t (b - a) on the straight segment; t in [0, 1] (t = 0 gives a, t = 1 gives b exactly).
  void interpolate(const State& a, const State& b, double t, State& out) const noexcept {
    if (t >= 1.0) {
      out = b;
      return;
    }
    out = a + t * (b - a);
  }
  /// Returning form of interpolate().
  [[nodiscard]] State interpolate(const State& a, const State& b, double t) const {
    State out(a.size());
    interpolate(a, b, t, out);
    return out;
  }
  /// True when every joint is within bounds (inclusive).
  [[nodiscard]] bool satisfies_bounds(const State& q) const noexcept {
    if (q.size() != lower_.size()) return false;
    return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
  }
  /// Clamp every joint into its bounds.
  void enforce_bounds(State& q) const noexcept { q = q.cwiseMax(lower_).cwiseMin(upper_); }
  /// The diagonal of the bounding box in the metric (largest possible distance).
  [[nodiscard]] double maximum_extent() const noexcept {
    return ((upper_ - lower_).cwiseProduct(sqrt_weights_)).norm();
  }
  /// Metric coordinates y = sqrt(w) .* q written to `out[0..dimension)` (for nearest-neighbour structures).
  void to_metric(const State& q, double* out) const noexcept {
    for (Eigen::Index i = 0; i < q.size(); ++i) out[i] = q[i] * sqrt_weights_[i];
  }
  /// Inverse of to_metric().
  void from_metric(const double* y, State& q) const noexcept {
    for (Eigen::Index i = 0; i < lower_.size(); ++i) q[i] = y[i] / sqrt_weights_[i];
  }
  /// A zero state of the right size.
  [[nodiscard]] State zero() const { return State::Zero(lower_.size()); }

 private:
  State lower_, upper_, weights_, sqrt_weights_;
};

/// A joint space sized at run time.
using DynamicJointSpace = JointSpace<Eigen::Dynamic>;

/// What planners need from a space (JointSpace<N> is the model; any type with this interface works).
template <class S>
concept Space = requires(const S& s, const typename S::State& a, typename S::State& out, double* y) {
  typename S::State;
  { s.dimension() } -> std::convertible_to<int>;
  { s.distance(a, a) } -> std::convertible_to<double>;
  { s.interpolate(a, a, 0.5, out) };
  { s.satisfies_bounds(a) } -> std::convertible_to<bool>;
  { s.lower() } -> std::convertible_to<const typename S::State&>;
  { s.upper() } -> std::convertible_to<const typename S::State&>;
  { s.to_metric(a, y) };
  { s.maximum_extent() } -> std::convertible_to<double>;
};

}  // namespace plankton::motion
