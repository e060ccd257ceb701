// SPDX-License-Identifier: MIT
/// @file motion/result.hpp
/// What a planner returns: status, path, cost and statistics (VAMP's PlanningResult, OMPL's PlannerStatus).
#pragma once

#include <cstdint>
#include <vector>

#include <plankton/core/status.hpp>

namespace plankton::motion {

/// Planner statistics (all counts are for one solve()).
struct PlannerStats {
  std::uint64_t iterations = 0;     ///< main-loop iterations (RRT-Connect: samples; BIT*: edges processed)
  std::uint64_t states = 0;         ///< states stored in the tree(s) (and sample set) at the end
  std::uint64_t state_checks = 0;   ///< is_valid calls the planner made directly
  std::uint64_t motion_checks = 0;  ///< is_motion_valid calls the planner made
  std::uint64_t checks = 0;         ///< state checks counted by the checker (CountingChecker), else state_checks
  std::uint64_t batches = 0;        ///< BIT*: sampling batches; RRT-Connect: 0
  std::uint64_t goal_samples = 0;   ///< goal configurations obtained from a goal sampler
  std::uint64_t candidate_paths = 0;  ///< lazy RRT-Connect: tree connections whose edges were then validated
  std::uint64_t invalid_edges = 0;    ///< lazy RRT-Connect: unchecked tree edges found invalid (subtree removed)
  std::int64_t sample_ns = 0;       ///< time spent sampling
  std::int64_t nearest_ns = 0;      ///< time spent in nearest-neighbour queries and insertions
  std::int64_t check_ns = 0;        ///< time spent in the checker
  std::int64_t total_ns = 0;        ///< wall time of solve()
};

/// One point of an anytime planner's cost trace.
struct CostSample {
  double seconds = 0.0;  ///< time since solve() started
  double cost = 0.0;     ///< best solution cost at that time
};

/// The outcome of a planner call.
template <class State>
struct PlannerResult {
  Status status = Status::failed;  ///< solved / approximate / budget_exhausted / cancelled / invalid_start / invalid_goal
  std::vector<State> path;         ///< waypoints start..goal (empty unless has_solution(status))
  double cost = 0.0;               ///< path length in the space metric (infinity without a path)
  std::size_t goal_index = 0;      ///< goal reached: index into Goal::configurations(), or size() + k for the k-th sampled goal
  PlannerStats stats;              ///< statistics
  std::vector<CostSample> trace;   ///< anytime planners: best cost each time it improved
  /// True for solved or approximate.
  [[nodiscard]] bool ok() const noexcept { return has_solution(status); }
};

/// Length of a path in the metric of `space`.
template <class Space, class Path>
[[nodiscard]] double path_length(const Space& space, const Path& path) noexcept {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) c += space.distance(path[i - 1], path[i]);
  return c;
}

}  // namespace plankton::motion
