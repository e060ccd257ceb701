// SPDX-License-Identifier: MIT
/// @file motion/detail/planner_common.hpp
/// Shared helpers of the planners: start/goal validation, phase timing.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include <plankton/core/status.hpp>
#include <plankton/motion/goal.hpp>

namespace plankton::motion::detail {

/// Adds the elapsed time of a scope to a nanosecond counter (when enabled).
class PhaseTimer {
 public:
  /// Start timing into `acc` if `on`.
  PhaseTimer(std::int64_t& acc, bool on) noexcept : acc_(on ? &acc : nullptr) {
    if (acc_) t0_ = std::chrono::steady_clock::now();
  }
  ~PhaseTimer() {
    if (acc_) acc_[0] += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0_).count();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  std::int64_t* acc_;
  std::chrono::steady_clock::time_point t0_{};
};

/// True when `q` has the space's dimension, is finite and within bounds.
template <class Space, class State>
[[nodiscard]] bool admissible(const Space& space, const State& q) noexcept {
  return q.size() == space.dimension() && q.allFinite() && space.satisfies_bounds(q);
}

}  // namespace plankton::motion::detail
