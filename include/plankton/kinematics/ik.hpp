// SPDX-License-Identifier: MIT
/// @file kinematics/ik.hpp
/// Inverse kinematics vocabulary (options, result struct, verification) and the generic numeric solver:
/// damped least squares / Levenberg-Marquardt with joint limits and seeded random restarts under a budget.
///
/// Step: dq = J^T (J J^T + lambda^2 I)^-1 e (Wampler 1986; Nakamura & Hanafusa 1986), e = [p* - p; log(R* R^T)]
/// in the base frame (geometric Jacobian rows: linear, angular). lambda follows the Levenberg-Marquardt rule
/// (Marquardt 1963): shrink after a step that lowers |e|, grow and retry otherwise. After each step q is clamped
/// into the limits (projected LM, as TRAC-IK's KDL-NR-JL variant does). Restarts draw uniform configurations
/// from `plankton::Rng` until the `plankton::Budget` runs out. Every returned solution is within limits and
/// FK-verified to the tolerances in `IkOptions`; duplicates (max-norm closer than `distinct_tolerance`) are merged.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <plankton/core/budget.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/status.hpp>
#include <plankton/kinematics/robot.hpp>

namespace plankton::kinematics {

/// Options shared by every IK solver.
struct IkOptions {
  Budget budget = Budget::of_seconds(0.005);  ///< wall-time / iteration budget of one call
  std::size_t max_solutions = 64;             ///< stop collecting after this many distinct solutions
  bool first_only = false;                    ///< return as soon as one verified solution is found
  double position_tolerance = 1e-6;           ///< FK verification: |p - p*| (m)
  double orientation_tolerance = 1e-6;        ///< FK verification: rotation angle between R and R* (rad)
  double distinct_tolerance = 1e-5;           ///< two solutions closer than this (max-norm) are one
  std::uint64_t seed = 1;                     ///< RNG seed of restarts (same seed, same answer)
  double free_resolution = 0;                 ///< free-joint sweep step (rad); 0 = the solver's default
  std::optional<double> free_value;           ///< solve only at this free-joint value (Fetch pan, YuMi j7)
  std::optional<double> torso;                ///< Fetch: solve only at this torso height (m)
  int torso_samples = 0;                      ///< Fetch: torso values in the sweep; 0 = the solver's default
  int max_iterations = 80;                    ///< numeric: iterations per attempt
  /// Analytic solvers with a numeric fallback (YuMi): random restarts after a complete free-joint sweep found
  /// nothing. Default: the rest of the budget. A small value makes unreachable poses cheap to reject.
  std::uint64_t fallback_attempts = std::numeric_limits<std::uint64_t>::max();
};

/// Counters of one IK call.
struct IkStats {
  std::uint64_t attempts = 0;     ///< numeric attempts / analytic free-parameter cells tried
  std::uint64_t iterations = 0;   ///< numeric iterations in total
  std::uint64_t candidates = 0;   ///< candidate configurations checked (before limits/verification)
  double seconds = 0;             ///< wall time of the call
};

/// Result of an IK call: status (solved if at least one solution), solutions sorted by distance to the seed.
template <int N>
struct IkResult {
  using Config = Eigen::Matrix<double, N, 1>;  ///< configuration type
  Status status = Status::failed;              ///< solved / budget_exhausted / unsolvable / failed / invalid_goal
  std::vector<Config> solutions;               ///< distinct verified solutions, nearest to the seed first
  IkStats stats;                               ///< counters
  /// True if there is at least one solution.
  [[nodiscard]] bool ok() const noexcept { return !solutions.empty(); }
};

/// Robots the IK layer works with: a `Robot` that also gives TCP + Jacobian in one pass and limit helpers
/// (every `SerialChain` does).
template <class R>
concept IkRobot = Robot<R> && requires(const R& r, const typename R::Config& q, typename R::Config& qm, Pose& T,
                                       typename R::Jacobian& J, Rng& rng) {
  { r.tcp_and_jacobian(q, T, J) } noexcept;
  { r.within_limits(q, 1e-9) } -> std::convertible_to<bool>;
  r.clamp(qm);
  { r.random_config(rng) } -> std::convertible_to<typename R::Config>;
  { r.num_dof() } -> std::convertible_to<int>;
};

/// 6-vector pose error [p* - p; log(R* R^T)] (base frame).
[[nodiscard]] inline Eigen::Matrix<double, 6, 1> pose_error(const Pose& T, const Pose& target) noexcept {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - T.translation();
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(target.linear() * T.linear().transpose()));
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

/// True if `T` matches `target` to the verification tolerances.
[[nodiscard]] inline bool pose_matches(const Pose& T, const Pose& target, const IkOptions& o) noexcept {
  return translation_distance(T, target) <= o.position_tolerance &&
         rotation_distance(T, target) <= o.orientation_tolerance;
}

/// True if every entry of `target` is finite and its rotation part is orthonormal (a valid goal).
[[nodiscard]] inline bool valid_target(const Pose& target) noexcept {
  if (!target.matrix().allFinite()) return false;
  return (target.linear().transpose() * target.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-6;
}

namespace detail {

/// Collects verified, distinct, in-limit solutions; sorts them by distance to the seed at the end.
template <class R>
class SolutionSink {
 public:
  using Config = typename R::Config;
  SolutionSink(const R& r, const Pose& target, const Config& seed, const IkOptions& o, IkResult<R::dof>& out)
      : r_(r), target_(target), seed_(seed), o_(o), out_(out) {}
  /// Verify and add `q`; returns true if it was new.
  bool offer(const Config& q) noexcept {
    ++out_.stats.candidates;
    if (!q.allFinite() || !r_.within_limits(q, 1e-12)) return false;
    if (!pose_matches(r_.tcp(q), target_, o_)) return false;
    for (const auto& s : out_.solutions)
      if ((s - q).cwiseAbs().maxCoeff() < o_.distinct_tolerance) return false;
    out_.solutions.push_back(q);
    return true;
  }
  /// Enough solutions collected.
  [[nodiscard]] bool full() const noexcept {
    return out_.solutions.size() >= (o_.first_only ? std::size_t{1} : o_.max_solutions);
  }
  /// Sort by distance to the seed and set the status.
  void finish(bool exhausted) noexcept {
    std::sort(out_.solutions.begin(), out_.solutions.end(),
              [&](const Config& a, const Config& b) { return (a - seed_).squaredNorm() < (b - seed_).squaredNorm(); });
    const std::size_t cap = o_.first_only ? std::size_t{1} : o_.max_solutions;
    if (out_.solutions.size() > cap) out_.solutions.resize(cap);
    out_.status = out_.solutions.empty() ? (exhausted ? Status::budget_exhausted : Status::failed) : Status::solved;
  }

 private:
  const R& r_;
  const Pose& target_;
  Config seed_;
  const IkOptions& o_;
  IkResult<R::dof>& out_;
};

/// Projected Levenberg-Marquardt from `q` (in place). `locked` (may be -1) is a configuration index kept fixed.
/// Returns true when |e| < 1e-11 (then `q` is a solution to machine precision).
template <class R>
bool lm_solve(const R& r, const Pose& target, typename R::Config& q, int max_iterations, int locked,
              IkStats& stats) noexcept {
  using Config = typename R::Config;
  typename R::Jacobian J(6, r.num_dof());
  Pose T;
  r.tcp_and_jacobian(q, T, J);
  Eigen::Matrix<double, 6, 1> e = pose_error(T, target);
  double err = e.norm();
  double lambda2 = 1e-4;
  Config trial = q;
  for (int it = 0; it < max_iterations; ++it) {
    ++stats.iterations;
    if (err < 1e-11) return true;
    if (locked >= 0) J.col(locked).setZero();
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += lambda2;
    const Eigen::Matrix<double, 6, 1> y = A.partialPivLu().solve(e);
    trial = q + J.transpose() * y;
    r.clamp(trial);
    const Pose Tt = r.tcp(trial);
    const Eigen::Matrix<double, 6, 1> et = pose_error(Tt, target);
    const double errt = et.norm();
    if (errt < err) {
      q = trial;
      e = et;
      err = errt;
      lambda2 = std::max(lambda2 * 0.1, 1e-14);
      r.tcp_and_jacobian(q, T, J);
    } else {
      lambda2 = std::min(lambda2 * 10.0, 1e2);
      if (lambda2 >= 1e2 && err > 1e-6) return false;  // stuck (limit or local minimum)
    }
  }
  return err < 1e-11;
}

}  // namespace detail

/// The overloads every IK solver shares (CRTP): `Derived` implements `ik_all(target, seed, options)` and
/// `robot()`; this base adds `ik_all(target, options)` (seeded at the middle of the joint limits) and
/// `ik_near(target, seed, options)` (first solution only). Derived classes write `using IkSolverBase::ik_all;`.
template <class Derived, class Robot>
class IkSolverBase {
 public:
  using Config = typename Robot::Config;  ///< configuration type
  using Result = IkResult<Robot::dof>;    ///< result type

  /// `ik_all` seeded at the middle of the joint limits.
  [[nodiscard]] Result ik_all(const Pose& target, const IkOptions& o = {}) const noexcept {
    const Robot& r = self().robot();
    return self().ik_all(target, Config((r.lower() + r.upper()) / 2), o);
  }
  /// The first solution (`o.first_only`), searched from `seed` as the solver's `ik_all` does.
  [[nodiscard]] Result ik_near(const Pose& target, const Config& seed, IkOptions o = {}) const noexcept {
    o.first_only = true;
    return self().ik_all(target, seed, o);
  }

 private:
  [[nodiscard]] const Derived& self() const noexcept { return static_cast<const Derived&>(*this); }
};

/// Generic numeric IK for any `IkRobot` (the fallback for every `SerialChain`, and the benchmark baseline).
template <IkRobot R>
class NumericIk : public IkSolverBase<NumericIk<R>, R> {
 public:
  using IkSolverBase<NumericIk<R>, R>::ik_all;
  using Config = typename R::Config;  ///< configuration type
  using Result = IkResult<R::dof>;    ///< result type

  /// Solver for `robot` (kept by reference: it must outlive the solver).
  explicit NumericIk(const R& robot) noexcept : r_(robot) {}

  /// All distinct solutions found within the budget (random restarts after the seed), nearest to `seed` first.
  [[nodiscard]] Result ik_all(const Pose& target, const Config& seed, const IkOptions& o = {}) const noexcept {
    Result res;
    BudgetClock clock = o.budget.start();
    if (!valid_target(target) || seed.size() != r_.num_dof()) {
      res.status = Status::invalid_goal;
      return res;
    }
    detail::SolutionSink<R> sink(r_, target, seed, o, res);
    Rng rng(o.seed);
    bool exhausted = false;
    for (std::uint64_t attempt = 0;; ++attempt) {
      if (clock.expired_now() || attempt >= o.budget.iterations) {
        exhausted = true;
        break;
      }
      Config q = attempt == 0 ? seed : r_.random_config(rng);
      if (attempt == 0) r_.clamp(q);
      ++res.stats.attempts;
      if (detail::lm_solve(r_, target, q, o.max_iterations, -1, res.stats)) sink.offer(q);
      if (sink.full()) break;
    }
    sink.finish(exhausted);
    res.stats.seconds = clock.elapsed();
    return res;
  }
  /// The model.
  [[nodiscard]] const R& robot() const noexcept { return r_; }

 private:
  const R& r_;
};

}  // namespace plankton::kinematics
