// SPDX-License-Identifier: MIT
/// @file motion/time_parameterization.hpp
/// Time-optimal time parameterisation of a geometric (piecewise-linear) joint path under per-joint
/// velocity and acceleration limits, sampled at a fixed period, starting and ending at rest.
///
/// 1. **Blending.** Corners are replaced by circular arcs (Kunz & Stilman, "Time-optimal trajectory
///    generation for path following with bounded acceleration and velocity", RSS 2012, sec. IV, eqs. 3-9)
///    whose distance from the corner is at most `max_deviation` (and which use at most half of each
///    adjacent segment). The resulting path q(s) is parameterised by arc length with a continuous tangent.
///    With `max_deviation = 0` (or at reversals) the trajectory stops at the corner and follows the
///    polyline exactly.
/// 2. **TOPP-RA** (Pham & Pham, "A new approach to time-optimal path parameterization based on
///    reachability analysis", IEEE T-RO 2018): on a grid s_0..s_K (piece boundaries are grid points),
///    with x = sdot^2 and u = sddot constant per stage, x_{k+1} = x_k + 2 Delta_k u_k (eq. 7). The
///    constraints |q'_i| sdot <= v_i and |q'_i u + q''_i x| <= a_i are imposed at both ends of each stage
///    (their "interpolation" discretisation). A backward pass computes the controllable sets
///    K_k = [0, x_k^max] (Alg. 1; each one-step set is the projection of a 2-variable LP, solved here by
///    bisection on x, since the set is an interval containing 0), then a forward pass picks the largest
///    admissible u_k that stays controllable (Alg. 2), which is time-optimal on the grid.
/// 3. **Sampling.** The duration is rounded up to a whole number of periods by slowing down uniformly
///    (which can only lower velocities and accelerations); positions, velocities and accelerations are
///    evaluated exactly on the blended path at t = j * period.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/error.hpp>
#include <plankton/core/status.hpp>
#include <plankton/motion/checker.hpp>

namespace plankton::motion {

/// Settings of time_parameterize().
struct TimeParameterizationSettings {
  double period = 0.004;          ///< sample period in seconds (250 Hz: YuMi EGM / ros_control rates)
  double max_deviation = 0.02;    ///< max distance (rad, Euclidean) of a corner blend from the corner; 0: stop at corners
  double grid_step = 0.002;       ///< TOPP-RA grid step in arc length (rad); refined per piece
  std::size_t max_grid_points = 20000;  ///< cap on grid points (the step grows on long paths)
  double max_joint_step = 0.05;   ///< bound on any joint's change between two samples (rad); caps v_i <= step / period
};

/// A trajectory sampled at a fixed period: t_j = j * period, j = 0..size()-1; starts and ends at rest.
template <class State>
struct Trajectory {
  Status status = Status::failed;  ///< solved, or invalid_input (see message)
  double period = 0.0;             ///< sample period (s)
  double duration = 0.0;           ///< (size() - 1) * period
  std::vector<State> positions;    ///< q(t_j)
  std::vector<State> velocities;   ///< qdot(t_j)
  std::vector<State> accelerations;  ///< qddot(t_j) (of the stage containing t_j)
  double max_deviation = 0.0;      ///< largest distance of the blended path from a waypoint corner it rounds
  double max_joint_step = 0.0;     ///< largest |q_i(t_{j+1}) - q_i(t_j)| over samples and joints
  double optimal_duration = 0.0;   ///< duration of the time-optimal profile before rounding to the period
  std::size_t grid_points = 0;     ///< TOPP-RA grid size used
  /// Number of samples.
  [[nodiscard]] std::size_t size() const noexcept { return positions.size(); }
};

namespace detail {

/// One piece of the blended path: a line or a circular arc, parameterised by arc length.
struct PathPiece {
  bool arc = false;
  double length = 0.0;
  bool stop_after = false;     // the tangent is discontinuous at the end: x must be 0 there
  Eigen::VectorXd p, dir;      // line: start, unit direction
  Eigen::VectorXd c, x, y;     // arc: centre and unit axes (c + r (x cos(s/r) + y sin(s/r)))
  double r = 0.0;
  void eval(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const {
    if (!arc) {
      q = p + s * dir;
      dq = dir;
      ddq.setZero(dir.size());
    } else {
      const double a = s / r, ca = std::cos(a), sa = std::sin(a);
      q = c + r * (x * ca + y * sa);
      dq = -x * sa + y * ca;
      ddq = -(x * ca + y * sa) / r;
    }
  }
};

/// Build lines and Kunz-Stilman blends from waypoints (duplicates removed). Returns the largest deviation.
inline double build_pieces(const std::vector<Eigen::VectorXd>& w, double delta, std::vector<PathPiece>& pieces) {
  pieces.clear();
  const std::size_t m = w.size();
  if (m < 2) return 0.0;
  // blend at each interior waypoint: distance l cut from both neighbouring segments
  std::vector<double> cut(m, 0.0);
  std::vector<PathPiece> blends(m);
  std::vector<bool> stop(m, false);
  double max_dev = 0.0;
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const Eigen::VectorXd d1 = w[i] - w[i - 1], d2 = w[i + 1] - w[i];
    const double n1 = d1.norm(), n2 = d2.norm();
    const Eigen::VectorXd y1 = d1 / n1, y2 = d2 / n2;
    const double cosang = std::clamp(y1.dot(y2), -1.0, 1.0);
    const double alpha = std::acos(cosang);
    if (alpha < 1e-9) continue;  // collinear: tangent continuous, no blend needed
    if (delta <= 0.0 || alpha > std::numbers::pi - 1e-6) {
      stop[i] = true;
      continue;
    }
    // Kunz & Stilman 2012, eqs. (3)-(9)
    const double l = std::min({0.5 * n1, 0.5 * n2, delta * std::sin(alpha / 2) / (1.0 - std::cos(alpha / 2))});
    const double r = l / std::tan(alpha / 2);
    if (!(r > 1e-12)) {
      stop[i] = true;
      continue;
    }
    PathPiece b;
    b.arc = true;
    b.r = r;
    b.c = w[i] + (y2 - y1).normalized() * (r / std::cos(alpha / 2));
    b.x = (w[i] - l * y1 - b.c).normalized();
    b.y = y1;
    b.length = alpha * r;
    blends[i] = std::move(b);
    cut[i] = l;
    max_dev = std::max(max_dev, r / std::cos(alpha / 2) - r);
  }
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const Eigen::VectorXd d = w[i + 1] - w[i];
    const double n = d.norm();
    PathPiece line;
    line.dir = d / n;
    line.p = w[i] + cut[i] * line.dir;
    line.length = std::max(0.0, n - cut[i] - cut[i + 1]);
    line.stop_after = stop[i + 1];
    if (line.length > 0.0) pieces.push_back(std::move(line));
    else if (stop[i + 1] && !pieces.empty()) pieces.back().stop_after = true;
    if (i + 1 < m - 1 && cut[i + 1] > 0.0) pieces.push_back(std::move(blends[i + 1]));
  }
  return max_dev;
}

/// Constraint alpha * u + beta * x in [-a, a] (one joint, one end of a stage).
struct StageConstraint {
  double alpha, beta, a;
};

/// Feasible u interval for a given x under the constraints and x + 2 delta u in [0, hi].
inline bool u_interval(const std::vector<StageConstraint>& cs, double x, double delta, double hi, double& ulo,
                       double& uhi) noexcept {
  ulo = -x / (2.0 * delta);
  uhi = (hi - x) / (2.0 * delta);
  for (const StageConstraint& c : cs) {
    const double lo = -c.a - c.beta * x, up = c.a - c.beta * x;
    if (std::abs(c.alpha) < 1e-12) {
      if (lo > 1e-12 || up < -1e-12) return false;
      continue;
    }
    double l = lo / c.alpha, h = up / c.alpha;
    if (c.alpha < 0) std::swap(l, h);
    ulo = std::max(ulo, l);
    uhi = std::min(uhi, h);
  }
  return ulo <= uhi;
}

}  // namespace detail

/// Time-parameterise the piecewise-linear `path` under per-joint `vmax` and `amax` (see file comment).
/// @throws InputError `plankton.motion.time.limits` for non-positive/mismatched limits and
///         `plankton.motion.time.path` for an empty path or wrong-sized waypoints,
///         `plankton.motion.time.period` for a non-positive period.
template <class State>
[[nodiscard]] Trajectory<State> time_parameterize(const std::vector<State>& path, const State& vmax, const State& amax,
                                                  const TimeParameterizationSettings& settings = {}) {
  using plankton::detail::throw_input_error;
  Trajectory<State> traj;
  traj.period = settings.period;
  if (!(settings.period > 0.0) || !std::isfinite(settings.period))
    throw_input_error("plankton.motion.time.period", {"<time_parameterize>", 0, 0, "period"},
                      "period must be finite and > 0, got " + std::to_string(settings.period));
  if (path.empty())
    throw_input_error("plankton.motion.time.path", {"<time_parameterize>", 0, 0, "path"}, "the path is empty");
  const Eigen::Index n = path.front().size();
  if (vmax.size() != n || amax.size() != n)
    throw_input_error("plankton.motion.time.limits", {"<time_parameterize>", 0, 0, "vmax"},
                      "expected " + std::to_string(n) + " velocity and acceleration limits, got " +
                          std::to_string(vmax.size()) + " and " + std::to_string(amax.size()));
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(vmax[i] > 0.0) || !(amax[i] > 0.0) || !std::isfinite(vmax[i]) || !std::isfinite(amax[i]))
      throw_input_error("plankton.motion.time.limits", {"<time_parameterize>", 0, 0, "joint " + std::to_string(i)},
                        "velocity and acceleration limits must be finite and > 0");
  // waypoints without repeats
  std::vector<Eigen::VectorXd> w;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (path[k].size() != n || !path[k].allFinite())
      throw_input_error("plankton.motion.time.path", {"<time_parameterize>", 0, 0, "path[" + std::to_string(k) + "]"},
                        "waypoint has " + std::to_string(path[k].size()) + " finite values, expected " + std::to_string(n));
    Eigen::VectorXd q = path[k];
    if (w.empty() || (q - w.back()).norm() > 1e-12) w.push_back(std::move(q));
  }
  // velocity cap from the joint-step bound between samples
  Eigen::VectorXd v = vmax, a = amax;
  if (settings.max_joint_step > 0.0) v = v.cwiseMin(settings.max_joint_step / settings.period);

  auto emit_rest = [&](const Eigen::VectorXd& q) {
    traj.positions.push_back(q);
    traj.velocities.push_back(State::Zero(n));
    traj.accelerations.push_back(State::Zero(n));
  };
  if (w.size() < 2) {
    emit_rest(w.front());
    traj.status = Status::solved;
    return traj;
  }
  std::vector<detail::PathPiece> pieces;
  traj.max_deviation = detail::build_pieces(w, settings.max_deviation, pieces);

  // --- grid: piece boundaries are grid points ---
  double total = 0.0;
  for (const auto& p : pieces) total += p.length;
  double ds = settings.grid_step > 0.0 ? settings.grid_step : total / 1000.0;
  ds = std::max(ds, total / static_cast<double>(std::max<std::size_t>(settings.max_grid_points, 2)));
  std::vector<double> s_grid;           // arc length of grid point k
  std::vector<std::uint32_t> piece_of;  // piece of stage k (grid k -> k+1)
  std::vector<double> s_local;          // local parameter of grid point k within piece_of[k]
  std::vector<bool> stop_at;            // x must be 0 at grid point k
  s_grid.push_back(0.0);
  stop_at.push_back(true);
  double s0 = 0.0;
  for (std::uint32_t pi = 0; pi < pieces.size(); ++pi) {
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(pieces[pi].length / ds)));
    for (std::size_t j = 0; j < steps; ++j) {
      piece_of.push_back(pi);
      s_local.push_back(pieces[pi].length * static_cast<double>(j) / static_cast<double>(steps));
      s_grid.push_back(s0 + pieces[pi].length * static_cast<double>(j + 1) / static_cast<double>(steps));
      stop_at.push_back(false);
    }
    s0 += pieces[pi].length;
    if (pieces[pi].stop_after) stop_at.back() = true;
  }
  stop_at.back() = true;
  const std::size_t K = s_grid.size() - 1;  // stages
  traj.grid_points = K + 1;

  // --- per-stage constraints (both ends, evaluated on the stage's piece) ---
  std::vector<std::vector<detail::StageConstraint>> cons(K);
  std::vector<double> xmax(K + 1, std::numeric_limits<double>::infinity());
  Eigen::VectorXd q(n), dq(n), ddq(n), dq1(n), ddq1(n);
  for (std::size_t k = 0; k < K; ++k) {
    const auto& pc = pieces[piece_of[k]];
    const double delta = s_grid[k + 1] - s_grid[k];
    pc.eval(s_local[k], q, dq, ddq);
    pc.eval(s_local[k] + delta, q, dq1, ddq1);
    auto& cs = cons[k];
    cs.reserve(static_cast<std::size_t>(2 * n));
    for (Eigen::Index i = 0; i < n; ++i) {
      cs.push_back({dq[i], ddq[i], a[i]});                          // at s_k: q' u + q'' x_k
      cs.push_back({dq1[i] + 2.0 * delta * ddq1[i], ddq1[i], a[i]});  // at s_{k+1}: q' u + q'' (x_k + 2 delta u)
      // velocity: x <= (v / |q'|)^2 at both ends, and the centripetal bound x <= a / |q''| (u = 0 feasible)
      const double vk = std::abs(dq[i]) > 1e-12 ? v[i] / std::abs(dq[i]) : std::numeric_limits<double>::infinity();
      const double vk1 = std::abs(dq1[i]) > 1e-12 ? v[i] / std::abs(dq1[i]) : std::numeric_limits<double>::infinity();
      xmax[k] = std::min(xmax[k], vk * vk);
      xmax[k + 1] = std::min(xmax[k + 1], vk1 * vk1);
      if (std::abs(ddq[i]) > 1e-12) xmax[k] = std::min(xmax[k], a[i] / std::abs(ddq[i]));
      if (std::abs(ddq1[i]) > 1e-12) xmax[k + 1] = std::min(xmax[k + 1], a[i] / std::abs(ddq1[i]));
    }
  }
  for (std::size_t k = 0; k <= K; ++k)
    if (stop_at[k]) xmax[k] = 0.0;

  // --- backward pass: controllable sets K_k = [0, hi_k] (TOPP-RA Alg. 1) ---
  std::vector<double> hi(K + 1, 0.0);
  hi[K] = 0.0;
  for (std::size_t kk = K; kk-- > 0;) {
    const double delta = s_grid[kk + 1] - s_grid[kk];
    double ulo, uhi;
    double lo_x = 0.0, hi_x = xmax[kk];
    if (std::isinf(hi_x)) hi_x = 1e12;
    if (detail::u_interval(cons[kk], hi_x, delta, hi[kk + 1], ulo, uhi)) {
      lo_x = hi_x;
    } else {
      for (int it = 0; it < 80 && hi_x - lo_x > 1e-12 * std::max(1.0, hi_x); ++it) {
        const double mid = 0.5 * (lo_x + hi_x);
        if (detail::u_interval(cons[kk], mid, delta, hi[kk + 1], ulo, uhi))
          lo_x = mid;
        else
          hi_x = mid;
      }
    }
    hi[kk] = lo_x;
  }
  // --- forward pass: greedy largest u staying controllable (TOPP-RA Alg. 2) ---
  std::vector<double> x(K + 1, 0.0), u(K, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const double delta = s_grid[k + 1] - s_grid[k];
    double ulo, uhi;
    const double xk = std::min(x[k], hi[k]);
    x[k] = xk;
    if (!detail::u_interval(cons[k], xk, delta, hi[k + 1], ulo, uhi)) {
      // numerically marginal: fall back to the most decelerating admissible choice
      uhi = std::max(-xk / (2.0 * delta), ulo);
    }
    u[k] = uhi;
    x[k + 1] = std::clamp(xk + 2.0 * delta * uhi, 0.0, hi[k + 1]);
    u[k] = (x[k + 1] - xk) / (2.0 * delta);
  }
  // --- stage times (constant u per stage: delta = (sqrt(x_k) + sqrt(x_k+1)) / 2 * dt) ---
  std::vector<double> t(K + 1, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const double delta = s_grid[k + 1] - s_grid[k];
    const double sd = std::sqrt(x[k]) + std::sqrt(x[k + 1]);
    if (!(sd > 0.0)) {
      traj.status = Status::failed;  // cannot move (degenerate limits)
      return traj;
    }
    t[k + 1] = t[k] + 2.0 * delta / sd;
  }
  traj.optimal_duration = t[K];
  const auto samples = static_cast<std::size_t>(std::ceil(t[K] / settings.period - 1e-9));
  const double scale = samples > 0 ? (static_cast<double>(samples) * settings.period) / t[K] : 1.0;  // >= 1
  traj.duration = static_cast<double>(samples) * settings.period;
  traj.positions.reserve(samples + 1);
  traj.velocities.reserve(samples + 1);
  traj.accelerations.reserve(samples + 1);
  std::size_t k = 0;
  for (std::size_t j = 0; j <= samples; ++j) {
    if (j == samples) {
      emit_rest(w.back());
      break;
    }
    const double tj = static_cast<double>(j) * settings.period / scale;  // time on the optimal profile
    while (k + 1 < K && t[k + 1] <= tj) ++k;
    const double tau = tj - t[k];
    const double sd0 = std::sqrt(x[k]);
    double sl = sd0 * tau + 0.5 * u[k] * tau * tau;
    sl = std::clamp(sl, 0.0, s_grid[k + 1] - s_grid[k]);
    const double sdot = std::max(0.0, sd0 + u[k] * tau);
    const auto& pc = pieces[piece_of[k]];
    pc.eval(s_local[k] + sl, q, dq, ddq);
    traj.positions.push_back(q);
    traj.velocities.push_back(dq * (sdot / scale));
    traj.accelerations.push_back((ddq * (sdot * sdot) + dq * u[k]) / (scale * scale));
  }
  traj.positions.front() = w.front();
  for (std::size_t j = 1; j < traj.positions.size(); ++j)
    traj.max_joint_step =
        std::max(traj.max_joint_step, (traj.positions[j] - traj.positions[j - 1]).cwiseAbs().maxCoeff());
  traj.status = Status::solved;
  return traj;
}

/// Check a sampled trajectory with a motion validator: first sample with is_valid, then each consecutive
/// pair with is_motion_valid. Returns the index of the first invalid sample, or size() when all are valid
/// (blends leave the checked path by up to Trajectory::max_deviation, so re-check before executing).
template <class Checker, class State>
[[nodiscard]] std::size_t first_invalid_sample(Checker& checker, const Trajectory<State>& traj) {
  if (traj.positions.empty()) return 0;
  if (!checker.is_valid(traj.positions.front())) return 0;
  for (std::size_t j = 1; j < traj.positions.size(); ++j)
    if (!checker.is_motion_valid(traj.positions[j - 1], traj.positions[j])) return j;
  return traj.positions.size();
}

}  // namespace plankton::motion
