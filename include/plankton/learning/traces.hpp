// SPDX-License-Identifier: MIT
/// @file learning/traces.hpp
/// Motion traces: random valid start/goal queries in an environment solved by plankton's RRT-Connect
/// (uniform sampling) and shortened by shortcutting (`motion::simplify_path`). The traces are the
/// "observed solution paths" from which criticality is measured.
#pragma once

#include <cstdint>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/learning/environment.hpp>
#include <plankton/learning/se2.hpp>
#include <plankton/motion/goal.hpp>
#include <plankton/motion/path_simplify.hpp>
#include <plankton/motion/rrt_connect.hpp>

namespace plankton::learning {

/// One solved query.
struct Trace {
  Se2State start = Se2State::Zero();  ///< query start
  Se2State goal = Se2State::Zero();   ///< query goal
  std::vector<Se2State> path;    ///< shortcut solution path start..goal
};

/// Settings of generate_traces().
struct TraceSettings {
  int queries = 50;                  ///< queries attempted per environment
  double seconds_per_query = 2.0;    ///< wall-time budget of one RRT-Connect solve
  std::uint64_t iterations_per_query = 200000;  ///< iteration budget of one solve
  double resolution = default_se2_resolution;   ///< motion-check resolution
  motion::SimplifySettings simplify{};          ///< shortcutting
  int max_draws = 10000;             ///< attempts to draw one valid random configuration
};

/// The traces of one environment.
struct TraceSet {
  std::vector<Trace> traces;  ///< solved queries
  int attempted = 0;          ///< queries attempted
  int unsolved = 0;           ///< queries RRT-Connect did not solve within the budget (not in `traces`)
};

/// A uniformly random valid configuration (false after `max_draws` failed attempts).
[[nodiscard]] inline bool random_valid_state(const Se2Space& space, Se2Checker& checker, Rng& rng, Se2State& out,
                                             int max_draws = 10000) noexcept {
  motion::UniformSampler<Se2Space> sampler(space);
  for (int k = 0; k < max_draws; ++k) {
    sampler.sample(rng, out);
    if (checker.valid_at(out[0], out[1], out[2])) return true;
  }
  return false;
}

/// Solve `settings.queries` random valid queries in `env` with RRT-Connect + shortcutting (seeded).
[[nodiscard]] inline TraceSet generate_traces(const Environment& env, const TraceSettings& settings, std::uint64_t seed) {
  const Se2Space space = make_se2_space(env);
  Se2Checker checker(env);
  Se2MotionValidator validator(space, checker, settings.resolution);
  motion::RrtConnect<Se2Space, Se2MotionValidator> planner(space, validator);
  Rng rng(seed);
  TraceSet out;
  Budget budget;
  budget.seconds = settings.seconds_per_query;
  budget.iterations = settings.iterations_per_query;
  for (int q = 0; q < settings.queries; ++q) {
    Se2State a, b;
    if (!random_valid_state(space, checker, rng, a, settings.max_draws) ||
        !random_valid_state(space, checker, rng, b, settings.max_draws))
      break;  // (almost) no free space
    ++out.attempted;
    const std::uint64_t qseed = rng();
    auto res = planner.solve(motion::make_problem(a, b), budget, qseed);
    if (res.status != Status::solved) {
      ++out.unsolved;
      continue;
    }
    motion::simplify_path(space, validator, res.path, settings.simplify, Budget{}, qseed ^ 0x51ULL);
    out.traces.push_back({a, b, std::move(res.path)});
  }
  return out;
}

}  // namespace plankton::learning
