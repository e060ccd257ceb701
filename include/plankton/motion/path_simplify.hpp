// SPDX-License-Identifier: MIT
/// @file motion/path_simplify.hpp
/// Path post-processing that keeps validity: random shortcutting between points anywhere on the path
/// (Geraerts & Overmars, "Creating high-quality paths for motion planning", IJRR 2007, sec. 3.1 "partial"
/// shortcuts at arbitrary path parameters) and greedy redundant-waypoint removal. Every change is
/// accepted only after `is_motion_valid` of the new segment and only when it makes the path strictly
/// shorter, so the result is valid (under the checker) and never longer. Endpoints are kept bit-exact.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/result.hpp>

namespace plankton::motion {

/// Settings of simplify_path().
struct SimplifySettings {
  std::size_t shortcut_attempts = 100;   ///< random shortcut attempts (0 disables shortcutting)
  std::size_t max_failures_in_row = 30;  ///< stop shortcutting after this many useless attempts in a row
  bool remove_redundant = true;          ///< greedy removal of waypoints whose neighbours connect directly
  double min_gain = 1e-9;                ///< a change must shorten the path by more than this
};

/// Outcome of simplify_path().
struct SimplifyResult {
  Status status = Status::solved;     ///< solved; budget_exhausted when the budget cut it short (path still valid)
  double length_before = 0.0;         ///< path length on entry
  double length_after = 0.0;          ///< path length on return (<= length_before)
  std::uint64_t shortcuts = 0;        ///< accepted shortcuts
  std::uint64_t removed = 0;          ///< waypoints removed as redundant
  std::uint64_t motion_checks = 0;    ///< is_motion_valid calls made
  std::int64_t total_ns = 0;          ///< wall time
};

/// Shorten `path` in place by random shortcutting and redundant-waypoint removal (see file comment).
/// The input path must be valid; each new waypoint was checked with `is_valid` and each new segment with
/// `is_motion_valid`.
template <class Space, class Checker>
SimplifyResult simplify_path(const Space& space, Checker& checker, std::vector<typename Space::State>& path,
                             const SimplifySettings& settings = {}, const Budget& budget = {},
                             std::uint64_t seed = 1) {
  static_assert(MotionValidator<Checker, typename Space::State>,
                "plankton::motion::simplify_path requires Checker::is_motion_valid(const State&, const State&) -> bool");
  using State = typename Space::State;
  SimplifyResult r;
  Stopwatch watch;
  BudgetClock clock = budget.start();
  Rng rng(seed);
  r.length_before = path_length(space, path);
  std::vector<double> cum;  // cumulative arc length at each waypoint
  auto recompute = [&] {
    cum.assign(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i) cum[i] = cum[i - 1] + space.distance(path[i - 1], path[i]);
  };
  // segment index and parameter of arc length s
  auto locate = [&](double s, std::size_t& seg, double& t) {
    seg = static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin());
    seg = std::clamp<std::size_t>(seg, 1, path.size() - 1) - 1;
    const double len = cum[seg + 1] - cum[seg];
    t = len > 0.0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
  };
  State p1 = space.lower(), p2 = space.lower();
  std::size_t fails = 0;
  std::uint64_t it = 0;
  if (path.size() >= 3) {
    for (std::size_t a = 0; a < settings.shortcut_attempts && fails < settings.max_failures_in_row; ++a) {
      if (clock.exhausted(it++)) {
        r.status = Status::budget_exhausted;
        break;
      }
      recompute();
      const double total = cum.back();
      double s1 = rng.uniform(0.0, total), s2 = rng.uniform(0.0, total);
      if (s1 > s2) std::swap(s1, s2);
      std::size_t i, j;
      double t1, t2;
      locate(s1, i, t1);
      locate(s2, j, t2);
      if (j <= i) {  // both on one segment: nothing to gain
        ++fails;
        continue;
      }
      space.interpolate(path[i], path[i + 1], t1, p1);
      space.interpolate(path[j], path[j + 1], t2, p2);
      // length of the part replaced: p1 -> path[i+1] -> ... -> path[j] -> p2
      const double old_len = (cum[i + 1] - s1) + (cum[j] - cum[i + 1]) + (s2 - cum[j]);
      const double new_len = space.distance(p1, p2);
      if (old_len - new_len <= settings.min_gain) {
        ++fails;
        continue;
      }
      // p1 lies on a checked segment but maybe between two checked states: check it too
      ++r.motion_checks;
      if ((t1 > 0.0 && !checker.is_valid(p1)) || !checker.is_motion_valid(p1, p2)) {
        ++fails;
        continue;
      }
      // replace path[i+1..j] by p1, p2 (dropping either when it coincides with a kept waypoint)
      std::vector<State> np;
      np.reserve(path.size() + 2);
      for (std::size_t k = 0; k <= i; ++k) np.push_back(path[k]);
      if (space.distance(p1, path[i]) > 0.0) np.push_back(p1);
      if (space.distance(p2, path[j + 1]) > 0.0) np.push_back(p2);
      for (std::size_t k = j + 1; k < path.size(); ++k) np.push_back(path[k]);
      path.swap(np);
      ++r.shortcuts;
      fails = 0;
    }
  }
  if (settings.remove_redundant) {
    for (std::size_t i = 1; i + 1 < path.size();) {
      if (clock.exhausted(it++)) {
        r.status = Status::budget_exhausted;
        break;
      }
      ++r.motion_checks;
      if (checker.is_motion_valid(path[i - 1], path[i + 1])) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
        ++r.removed;
      } else {
        ++i;
      }
    }
  }
  r.length_after = path_length(space, path);
  r.total_ns = watch.nanoseconds();
  return r;
}

/// Subdivide every segment so that no joint moves more than `max_step` between consecutive waypoints
/// (for re-checking, display or dense execution). The result contains the original waypoints.
template <class Space>
[[nodiscard]] std::vector<typename Space::State> densify_path(const Space& space,
                                                              const std::vector<typename Space::State>& path,
                                                              double max_step) {
  std::vector<typename Space::State> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const std::int64_t n = segment_steps(path[i - 1], path[i], max_step);
    for (std::int64_t k = 1; k <= n; ++k)
      out.push_back(space.interpolate(path[i - 1], path[i], static_cast<double>(k) / static_cast<double>(n)));
  }
  return out;
}

}  // namespace plankton::motion
