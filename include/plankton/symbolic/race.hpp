// SPDX-License-Identifier: MIT
/// @file symbolic/race.hpp
/// A deterministic race between two searches running on their own threads (the default portfolio's lanes).
///
/// The work of a lane is its number of heuristic evaluations (`detail::timed_eval` counts them for the lane of
/// its thread) plus the relaxed explorations of landmark generation (`detail::charge_lane_work`; one costs about
/// as much as an h_FF evaluation), not its wall time: a lane that ends (with a plan or a proof) after W evaluations publishes W,
/// and the other lane stops as soon as its own count passes W (lane 0 also wins a tie). The winner is the lane
/// that ends with the smaller count, so the result depends only on the two searches' deterministic trajectories,
/// never on the thread scheduling: the same input gives the same plan on one core or two. The loser only
/// decides how long the wait is. Evaluations of h_FF dominate both lanes' time, so wall time is close to the
/// faster lane's (sequential interleaving of the same searches would cost up to twice as much).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>

namespace plankton::symbolic {

/// Two lanes and the evaluation counts at which each ended (shared by both threads).
class EvaluationRace {
 public:
  static constexpr std::uint64_t running = std::numeric_limits<std::uint64_t>::max();  ///< lane not ended

  /// Lane `lane` (0 or 1) ended after `work` evaluations.
  void finish(int lane, std::uint64_t work) noexcept { done_[std::size_t(lane)].store(work, std::memory_order_release); }
  /// The count at which `lane` ended (`running` if it has not).
  [[nodiscard]] std::uint64_t ended_at(int lane) const noexcept {
    return done_[std::size_t(lane)].load(std::memory_order_acquire);
  }
  /// True when `lane`, not ended after `work` evaluations, can no longer win: the other lane ended with fewer
  /// (lane 0 wins ties, so lane 1 is beaten by an equal count too).
  [[nodiscard]] bool beaten(int lane, std::uint64_t work) const noexcept {
    const std::uint64_t other = ended_at(1 - lane);
    return other != running && (other < work || (lane == 1 && other == work));
  }
  /// The winner once both lanes have stopped: the smaller count at its end, lane 0 on ties; -1 if none ended.
  [[nodiscard]] int winner() const noexcept {
    const std::uint64_t a = ended_at(0), b = ended_at(1);
    if (a == running && b == running) return -1;
    return a <= b ? 0 : 1;
  }

 private:
  std::array<std::atomic<std::uint64_t>, 2> done_{running, running};
};

namespace detail {

/// The lane a thread's searches belong to: its live evaluation count and its race (`RaceLaneScope` sets it).
struct RaceLane {
  EvaluationRace* race = nullptr;  ///< the race (nullptr: not racing)
  int lane = 0;                    ///< 0 or 1
  std::uint64_t evaluated = 0;     ///< evaluations of every search this thread ran in the lane so far
};

/// The calling thread's lane (nullptr outside a race).
inline RaceLane*& current_lane() noexcept {
  static thread_local RaceLane* lane = nullptr;
  return lane;
}

/// Count one evaluation for the calling thread's lane.
inline void count_lane_evaluation() noexcept {
  if (RaceLane* l = current_lane()) ++l->evaluated;
}

/// True when the calling thread's lane has lost its race (its searches stop as if out of budget).
[[nodiscard]] inline bool lane_beaten() noexcept {
  const RaceLane* l = current_lane();
  return l && l->race->beaten(l->lane, l->evaluated);
}

/// Thrown by `charge_lane_work` when the lane has lost; caught by the portfolio's lane (never escapes it).
struct LaneBeaten {};

/// Count one unit of work that is not a heuristic evaluation but costs about as much (a relaxed exploration of
/// the landmark generation) and stop the lane's set-up if it has lost: LAMA's set-up comes before its first
/// evaluation, so without this a LAMA lane beaten by a quick FF plan would still generate all its landmarks.
inline void charge_lane_work() {
  count_lane_evaluation();
  if (lane_beaten()) throw LaneBeaten{};
}

/// Makes `lane` the calling thread's lane for the scope's lifetime.
class RaceLaneScope {
 public:
  /// Enter `lane`.
  explicit RaceLaneScope(RaceLane& lane) noexcept : previous_(current_lane()) { current_lane() = &lane; }
  ~RaceLaneScope() { current_lane() = previous_; }
  RaceLaneScope(const RaceLaneScope&) = delete;
  RaceLaneScope& operator=(const RaceLaneScope&) = delete;

 private:
  RaceLane* previous_;
};

}  // namespace detail

}  // namespace plankton::symbolic
