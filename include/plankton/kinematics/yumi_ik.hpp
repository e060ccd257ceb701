// SPDX-License-Identifier: MIT
/// @file kinematics/yumi_ik.hpp
/// IK of one YuMi arm with `yumi_joint_7_*` (ABB axis 7, chain position 3) as the free joint.
///
/// What this solver is (and is not): YuMi has no closed form for any single free joint (KINEMATICS.md §1.4;
/// Elias & Wen 2025 solve the 6R left after locking j7 with IK-Geo's `IK_4_6_intersecting`, a 1-D search over q5
/// with closed-form subproblems). plankton does **not** implement that subproblem scheme yet. It sweeps the free
/// joint j7 on a grid that starts at the seed and alternates outward; at each j7 value the remaining 6R is solved
/// by a projected Levenberg-Marquardt iteration (6 x 6, square, so Newton converges quadratically near a solution)
/// seeded by continuation (the solutions found at the neighbouring j7 value), by the caller's seed and by random
/// restarts. Every solution is polished to |e| < 1e-11 and FK-verified. `ik_near` (first solution) does not
/// sweep: it runs the unlocked 7-DOF iteration from the seed (the nearest solution when the seed is close) and
/// then from random restarts, which succeeds more often per attempt than the locked 6R. `ik_all` sweeps; if the
/// sweep finds nothing, unlocked random restarts use the rest of the budget.
#pragma once

#include <cmath>
#include <vector>

#include <plankton/kinematics/fetch_ik.hpp>
#include <plankton/kinematics/ik.hpp>
#include <plankton/kinematics/yumi.hpp>

namespace plankton::kinematics {

/// Free-joint (j7) sweep + locked 6R Levenberg-Marquardt IK for a `YumiArm` (kept by reference).
class YumiIk : public IkSolverBase<YumiIk, YumiArm> {
 public:
  using IkSolverBase<YumiIk, YumiArm>::ik_all;  // (target, options); ik_near comes from the base too
  using Config = YumiArm::Config;  ///< 7 joints, chain order
  using Result = IkResult<7>;      ///< result type
  static constexpr int free_index = 2;                     ///< chain position of yumi_joint_7_*
  static constexpr double default_resolution = 0.1;        ///< j7 sweep step (rad)
  static constexpr int restarts_per_cell = 2;              ///< random restarts at each j7 value

  /// Solver for `robot`.
  explicit YumiIk(const YumiArm& robot) noexcept : r_(robot) {}

  /// Solutions over the j7 sweep (or at `o.free_value`), nearest to `seed` first, within the budget.
  [[nodiscard]] Result ik_all(const Pose& target, const Config& seed, const IkOptions& o = {}) const noexcept {
    Result res;
    BudgetClock clock = o.budget.start();
    if (!valid_target(target)) {
      res.status = Status::invalid_goal;
      return res;
    }
    detail::SolutionSink<YumiArm> sink(r_, target, seed, o, res);
    Rng rng(o.seed);
    bool exhausted = false;
    if (o.first_only && !o.free_value) {
      // First solution: unlocked 7-DOF iterations from the seed, then from random restarts. (Measured: an
      // unlocked restart succeeds more often than a locked one, so the j7 sweep is kept for ik_all.)
      for (std::uint64_t attempt = 0; !sink.full(); ++attempt) {
        if (attempt > 0 && (clock.expired_now() || attempt >= o.budget.iterations)) {
          exhausted = true;
          break;
        }
        Config q = attempt == 0 ? seed : r_.random_config(rng);
        r_.clamp(q);
        ++res.stats.attempts;
        if (detail::lm_solve(r_, target, q, o.max_iterations, -1, res.stats)) sink.offer(q);
      }
      sink.finish(exhausted);
      res.stats.seconds = clock.elapsed();
      return res;
    }
    const double lo = r_.lower()[free_index], hi = r_.upper()[free_index];
    const double step = o.free_resolution > 0 ? o.free_resolution : default_resolution;
    const int n = o.free_value ? 1 : static_cast<int>(std::ceil((hi - lo) / step)) + 1;
    const double h = n > 1 ? (hi - lo) / (n - 1) : 0.0;
    const int c = n > 1 ? static_cast<int>(std::lround((std::clamp(seed[free_index], lo, hi) - lo) / h)) : 0;
    // Cells c, c+1, c-1, c+2, c-2, ...: the upward and downward walks each continue their own solutions.
    std::vector<Config> up_prev, down_prev, cur;
    for (int k = 0; k <= 2 * n && !sink.full(); ++k) {
      const int idx = k == 0 ? c : (k % 2 == 1 ? c + (k + 1) / 2 : c - k / 2);
      if (idx < 0 || idx >= n) continue;
      const double v = o.free_value ? *o.free_value : lo + idx * h;
      std::vector<Config>& prev = idx >= c ? up_prev : down_prev;
      cur.clear();
      auto attempt = [&](Config q) {
        q[free_index] = v;
        r_.clamp(q);
        ++res.stats.attempts;
        if (!detail::lm_solve(r_, target, q, o.max_iterations, free_index, res.stats)) return;
        sink.offer(q);
        for (const auto& x : cur)
          if ((x - q).cwiseAbs().maxCoeff() < o.distinct_tolerance) return;
        cur.push_back(q);
      };
      for (const auto& p : prev) attempt(p);
      if (!sink.full()) attempt(seed);
      for (int rr = 0; rr < restarts_per_cell && !sink.full(); ++rr) attempt(r_.random_config(rng));
      prev = cur;
      if (idx == c) down_prev = cur;
      if (clock.expired_now()) {
        exhausted = true;
        break;
      }
    }
    // The sweep is exhausted without a solution: unlocked 7-DOF restarts for the rest of the budget.
    while (res.solutions.empty() && !exhausted && !o.free_value) {
      if (clock.expired_now() || res.stats.attempts >= o.budget.iterations) {
        exhausted = true;
        break;
      }
      Config q = r_.random_config(rng);
      ++res.stats.attempts;
      if (detail::lm_solve(r_, target, q, o.max_iterations, -1, res.stats)) sink.offer(q);
    }
    sink.finish(exhausted);
    res.stats.seconds = clock.elapsed();
    return res;
  }
  /// The model.
  [[nodiscard]] const YumiArm& robot() const noexcept { return r_; }

 private:
  const YumiArm& r_;
};

/// The best IK solver plankton has for `robot`: analytic for Fetch.
[[nodiscard]] inline FetchIk make_ik(const Fetch& robot) { return FetchIk(robot); }
/// The best IK solver plankton has for `robot`: the j7 sweep for a YuMi arm.
[[nodiscard]] inline YumiIk make_ik(const YumiArm& robot) noexcept { return YumiIk(robot); }
/// The best IK solver plankton has for `robot`: numeric for any other chain.
template <int N>
[[nodiscard]] NumericIk<SerialChain<N>> make_ik(const SerialChain<N>& robot) noexcept {
  return NumericIk<SerialChain<N>>(robot);
}

}  // namespace plankton::kinematics
