// SPDX-License-Identifier: MIT
/// @file motion/checker.hpp
/// Validity-checker concepts (OMPL's StateValidityChecker / MotionValidator split, as concepts) and a
/// discretised motion validator that turns any state checker into a motion validator.
///
/// Checkers are taken as non-const references so they can keep counters and scratch space; planners call
/// them through a reference and never copy them.
///
/// **Motion-validity convention:** `is_motion_valid(a, b)` answers whether every state of the straight
/// segment a -> b is valid *except `a`*, which the caller guarantees to be valid already (OMPL's
/// `checkMotion(s1, s2)` convention). `b` IS checked (and checked first). Planners check start and goal
/// states with `is_valid` before they plan.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <utility>

#include <plankton/core/error.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::motion {

/// A state validity checker: `c.is_valid(s)` is true when `s` is collision-free (and otherwise admissible).
template <class C, class State>
concept StateValidityChecker = requires(C& c, const State& s) {
  { c.is_valid(s) } -> std::same_as<bool>;
};

/// A motion validator: also checks whole straight segments. `is_motion_valid(a, b)` must check every
/// state of the segment except `a` (assumed valid), including `b`.
template <class C, class State>
concept MotionValidator = StateValidityChecker<C, State> && requires(C& c, const State& a, const State& b) {
  { c.is_motion_valid(a, b) } -> std::same_as<bool>;
};

/// A checker that counts the state checks it made (`checks()`); planners report deltas of it.
template <class C>
concept CountingChecker = requires(const C& c) {
  { c.checks() } -> std::convertible_to<std::uint64_t>;
};

/// Number of state checks made so far by `c` if it counts them, else 0.
template <class C>
[[nodiscard]] std::uint64_t checks_of(const C& c) noexcept {
  if constexpr (CountingChecker<C>)
    return static_cast<std::uint64_t>(c.checks());
  else
    return 0;
}

/// Number of discretisation intervals of segment a -> b at joint resolution `resolution`:
/// ceil(max_i |b_i - a_i| / resolution), at least 1 (L-infinity: no joint moves more than `resolution`
/// between two checked states); capped at 2^30.
template <class State>
[[nodiscard]] std::int64_t segment_steps(const State& a, const State& b, double resolution) noexcept {
  const double m = (b - a).cwiseAbs().maxCoeff();
  const double n = std::ceil(m / resolution);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(n, 1073741824.0)));
}

/// Visit the interior indices 1..n-1 of a segment discretised into n intervals in bisection order (the
/// order of OMPL's DiscreteMotionValidator: the midpoint, then the midpoints of both halves, ...), stopping
/// as soon as `f(i)` returns false. Returns false if some `f(i)` did. Allocation-free: level L visits
/// i = floor(j n / 2^L) for odd j, skipping values equal to a neighbouring (coarser) boundary; every index
/// is visited exactly once. `n` is at most 2^30.
template <class F>
[[nodiscard]] bool for_each_bisection_index(std::int64_t n, F&& f) noexcept(noexcept(f(std::int64_t{1}))) {
  if (n <= 1) return true;
  for (std::int64_t denom = 2; denom / 2 < n; denom *= 2) {
    for (std::int64_t j = 1; j < denom; j += 2) {
      const std::int64_t i = j * n / denom;
      if (i == (j - 1) * n / denom || i == (j + 1) * n / denom) continue;  // already visited (or an endpoint)
      if (!f(i)) return false;
    }
  }
  return true;
}

/// Turns a state checker into a motion validator by discretising segments (VAMP/OMPL style).
///
/// A segment a -> b is cut into n = segment_steps(a, b, resolution) intervals; `b` is checked first, then
/// the interior points in bisection order (collisions in the middle of a segment are found early).
/// Counts state checks (`checks()`), motion checks and rejected motions.
template <class Space, class Checker>
  requires StateValidityChecker<Checker, typename Space::State>
class DiscreteMotionValidator {
 public:
  /// The configuration type.
  using State = typename Space::State;

  /// Wrap `checker` (kept by reference) for `space` with a joint-space `resolution` (rad per check).
  /// @throws InputError `plankton.motion.checker.resolution` when resolution is not finite and > 0.
  DiscreteMotionValidator(const Space& space, Checker& checker, double resolution)
      : space_(&space), checker_(&checker), resolution_(resolution), tmp_(space.lower()) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
      plankton::detail::throw_input_error("plankton.motion.checker.resolution", {"<DiscreteMotionValidator>", 0, 0, "resolution"},
                                "resolution must be finite and > 0, got " + std::to_string(resolution));
  }

  /// Check one state (counted).
  [[nodiscard]] bool is_valid(const State& s) noexcept(noexcept(std::declval<Checker&>().is_valid(s))) {
    ++checks_;
    return checker_->is_valid(s);
  }

  /// Check the segment a -> b, excluding `a`, including `b` (checked first), interior in bisection order.
  [[nodiscard]] bool is_motion_valid(const State& a, const State& b) noexcept(
      noexcept(std::declval<Checker&>().is_valid(a))) {
    ++motion_checks_;
    if (!is_valid(b)) {
      ++motion_rejections_;
      return false;
    }
    const std::int64_t n = segment_steps(a, b, resolution_);
    const double inv = 1.0 / static_cast<double>(n);
    const bool ok = for_each_bisection_index(n, [&](std::int64_t i) {
      space_->interpolate(a, b, static_cast<double>(i) * inv, tmp_);
      return is_valid(tmp_);
    });
    if (!ok) ++motion_rejections_;
    return ok;
  }

  /// Joint-space resolution (rad between checked states along a segment, L-infinity).
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  /// Change the resolution (must be > 0).
  void set_resolution(double r) noexcept { resolution_ = r > 0.0 ? r : resolution_; }
  /// State checks made (including those inside motion checks).
  [[nodiscard]] std::uint64_t checks() const noexcept { return checks_; }
  /// Motion (segment) checks made.
  [[nodiscard]] std::uint64_t motion_checks() const noexcept { return motion_checks_; }
  /// Motion checks that found an invalid state.
  [[nodiscard]] std::uint64_t motion_rejections() const noexcept { return motion_rejections_; }
  /// Zero all counters.
  void reset_counters() noexcept { checks_ = motion_checks_ = motion_rejections_ = 0; }
  /// The wrapped state checker.
  [[nodiscard]] Checker& state_checker() noexcept { return *checker_; }

 private:
  const Space* space_;
  Checker* checker_;
  double resolution_;
  State tmp_;
  std::uint64_t checks_ = 0, motion_checks_ = 0, motion_rejections_ = 0;
};

/// True when every waypoint and every segment of `path` is valid (first waypoint checked with is_valid).
template <class Checker, class Path>
[[nodiscard]] bool is_path_valid(Checker& checker, const Path& path) {
  if (path.empty()) return false;
  if (!checker.is_valid(path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!checker.is_motion_valid(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace plankton::motion
