// SPDX-License-Identifier: MIT
/// @file motion/goal.hpp
/// Goals: a single configuration, a set of configurations (e.g. all IK solutions of a grasp: the planner
/// connects to any of them), or a goal sampler that produces goal configurations on demand.
#pragma once

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include <plankton/core/random.hpp>

namespace plankton::motion {

/// A goal region given by explicit configurations and/or a goal sampler (OMPL's GoalStates +
/// GoalLazySamples, without threads). Paths end exactly at one of the goal configurations.
template <class State>
class Goal {
 public:
  /// Draws one goal configuration into `out`; returns false when it could not (e.g. IK failed).
  using SampleFn = std::function<bool(Rng&, State&)>;

  /// Empty goal (planners report invalid_goal).
  Goal() = default;
  /// Single configuration.
  static Goal state(State q) {
    Goal g;
    g.states_.push_back(std::move(q));
    return g;
  }
  /// A set of configurations: reaching any of them solves the problem.
  static Goal states(std::vector<State> qs) {
    Goal g;
    g.states_ = std::move(qs);
    return g;
  }
  /// A goal sampler: planners call it (at most `max_samples` times per solve) to obtain more goal
  /// configurations; `initial` configurations may be given as well.
  static Goal sampler(SampleFn fn, std::size_t max_samples = 100, std::vector<State> initial = {}) {
    Goal g;
    g.states_ = std::move(initial);
    g.sample_ = std::move(fn);
    g.max_samples_ = max_samples;
    return g;
  }

  /// The explicit goal configurations.
  [[nodiscard]] const std::vector<State>& configurations() const noexcept { return states_; }
  /// True when a goal sampler is present.
  [[nodiscard]] bool can_sample() const noexcept { return static_cast<bool>(sample_); }
  /// Maximum number of sampler calls a planner makes per solve.
  [[nodiscard]] std::size_t max_samples() const noexcept { return sample_ ? max_samples_ : 0; }
  /// Draw a goal configuration with the sampler (false when there is none or it failed).
  bool sample(Rng& rng, State& out) const { return sample_ && sample_(rng, out); }
  /// True when there is nothing to reach.
  [[nodiscard]] bool empty() const noexcept { return states_.empty() && !sample_; }

 private:
  std::vector<State> states_;
  SampleFn sample_;
  std::size_t max_samples_ = 0;
};

/// A motion-planning query: start configuration and goal.
template <class State>
struct Problem {
  State start;       ///< start configuration (must be valid)
  Goal<State> goal;  ///< goal configuration(s)
};

/// Query from a start to a single goal configuration.
template <class State>
[[nodiscard]] Problem<State> make_problem(State start, State goal) {
  return Problem<State>{std::move(start), Goal<State>::state(std::move(goal))};
}

}  // namespace plankton::motion
