// SPDX-License-Identifier: MIT
/// @file motion/time_parameterization.hpp
/// Time-optimal time parameterisation of a geometric (piecewise-linear) joint path under per-joint
/// velocity and acceleration limits, sampled at a fixed period, starting and ending at rest.
///
/// 1. **Blending.** Corners are replaced by circular arcs (Kunz & Stilman, "Time-optimal trajectory
///    generation for path following with bounded acceleration and velocity", RSS 2012, sec. IV, eqs. 3-9)
///    whose distance from the corner is at most the corner's deviation (`max_deviation`, or per waypoint
///    `corner_deviations`), and which use at most half of each adjacent segment. The resulting path q(s) is
///    parameterised by arc length with a continuous tangent. With a deviation of 0 (or at reversals) the
///    trajectory stops at that corner and follows the polyline exactly.
/// 2. **TOPP-RA** (Pham & Pham, "A new approach to time-optimal path parameterization based on
///    reachability analysis", IEEE T-RO 2018): on a grid s_0..s_K (piece boundaries are grid points, arcs get
///    at least one point per 0.05 rad of turning so the constraints hold between grid points too), with
///    x = sdot^2 and u = sddot constant per stage, x_{k+1} = x_k + 2 Delta_k u_k (eq. 7). The constraints
///    |q'_i| sdot <= v_i and |q'_i u + q''_i x| <= a_i are imposed at both ends of each stage (their
///    "interpolation" discretisation). A backward pass computes the controllable sets K_k = [0, x_k^max]
///    (Alg. 1; each one-step set is the projection of a 2-variable LP, an interval containing 0, whose upper end
///    is computed in closed form: `max_controllable_x`; bisection on x where rounding makes that end infeasible),
///    then a forward pass picks the largest admissible u_k that stays controllable (Alg. 2), which is
///    time-optimal on the grid.
/// 3. **Sampling.** The duration is rounded up to a whole number of periods by slowing down uniformly
///    (which can only lower velocities and accelerations); positions, velocities and accelerations are
///    evaluated exactly on the blended path at t = j * period. Where the path stops at an unblended corner, the
///    parts before and after are timed (and rounded) separately, so the corner itself is a sample. Each sample records its arc length and path
///    piece, so a caller can re-check exactly the samples that leave the input polyline (`first_invalid_sample`
///    with `blends_only`) and locate samples along the input waypoints (`waypoint_arc`).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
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
  /// Per input waypoint (same size as the path, or empty): the deviation allowed at that corner, overriding
  /// `max_deviation`; 0 stops there. The first and last entries are not corners and are ignored.
  std::vector<double> corner_deviations;
  double grid_step = 0.002;       ///< TOPP-RA grid step in arc length (rad); refined per piece
  std::size_t max_grid_points = 20000;  ///< cap on grid points (the step grows on long paths)
  double max_joint_step = 0.05;   ///< bound on any joint's change between two samples (rad); caps v_i <= step / period
  double max_arc_turn = 0.05;     ///< largest turning angle of a blend arc between two grid points (rad)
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
  std::vector<double> arc;         ///< arc length s(t_j) along the blended path
  std::vector<std::uint32_t> piece;  ///< path piece of sample j (index into `piece_is_blend`)
  std::vector<char> piece_is_blend;  ///< per piece: 1 for a corner blend (a circular arc off the input polyline)
  std::vector<double> waypoint_arc;  ///< per input waypoint: its arc length (a blended corner: the blend's middle)
  double max_deviation = 0.0;      ///< largest distance of the blended path from a waypoint corner it rounds
  double max_joint_step = 0.0;     ///< largest |q_i(t_{j+1}) - q_i(t_j)| over samples and joints
  double optimal_duration = 0.0;   ///< duration of the time-optimal profile before rounding to the period
  std::size_t grid_points = 0;     ///< TOPP-RA grid size used
  /// Number of samples.
  [[nodiscard]] std::size_t size() const noexcept { return positions.size(); }
  /// Whether sample j lies on a corner blend (off the input polyline).
  [[nodiscard]] bool on_blend(std::size_t j) const noexcept {
    return j < piece.size() && piece[j] < piece_is_blend.size() && piece_is_blend[piece[j]] != 0;
  }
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

/// How corner w1 (between segments w0 -> w1 and w1 -> w2) is rounded with deviation `delta`.
enum class CornerKind : std::uint8_t { straight, stop, blend };

/// The Kunz-Stilman blend of corner w1 (RSS 2012, eqs. 3-9): a circular arc at most `delta` from the corner, using
/// at most half of each adjacent segment; `l` receives the length cut from both segments and `dev` the arc's
/// distance from the corner. `straight`: collinear (no blend needed); `stop`: not blended (delta <= 0, a reversal,
/// a degenerate arc), the trajectory stops at the corner.
inline CornerKind corner_blend_piece(const Eigen::VectorXd& w0, const Eigen::VectorXd& w1, const Eigen::VectorXd& w2,
                                     double delta, PathPiece& b, double& l, double& dev) {
  const Eigen::VectorXd d1 = w1 - w0, d2 = w2 - w1;
  const double n1 = d1.norm(), n2 = d2.norm();
  if (!(n1 > 0.0) || !(n2 > 0.0)) return CornerKind::stop;
  const Eigen::VectorXd y1 = d1 / n1, y2 = d2 / n2;
  const double alpha = std::acos(std::clamp(y1.dot(y2), -1.0, 1.0));
  if (alpha < 1e-9) return CornerKind::straight;
  if (delta <= 0.0 || alpha > std::numbers::pi - 1e-6) return CornerKind::stop;
  l = std::min({0.5 * n1, 0.5 * n2, delta * std::sin(alpha / 2) / (1.0 - std::cos(alpha / 2))});
  const double r = l / std::tan(alpha / 2);
  if (!(r > 1e-12)) return CornerKind::stop;
  b = PathPiece{};
  b.arc = true;
  b.r = r;
  b.c = w1 + (y2 - y1).normalized() * (r / std::cos(alpha / 2));
  b.x = (w1 - l * y1 - b.c).normalized();
  b.y = y1;
  b.length = alpha * r;
  dev = r / std::cos(alpha / 2) - r;
  return CornerKind::blend;
}

/// Build lines and Kunz-Stilman blends from waypoints (duplicates removed), with deviation `delta[i]` at
/// corner i. Returns the largest deviation; `warc[i]` receives waypoint i's arc length.
inline double build_pieces(const std::vector<Eigen::VectorXd>& w, const std::vector<double>& delta,
                           std::vector<PathPiece>& pieces, std::vector<double>& warc) {
  pieces.clear();
  const std::size_t m = w.size();
  warc.assign(m, 0.0);
  if (m < 2) return 0.0;
  // blend at each interior waypoint: distance l cut from both neighbouring segments
  std::vector<double> cut(m, 0.0);
  std::vector<PathPiece> blends(m);
  std::vector<bool> stop(m, false);
  double max_dev = 0.0;
  for (std::size_t i = 1; i + 1 < m; ++i) {
    double l = 0.0, dev = 0.0;
    const CornerKind k = corner_blend_piece(w[i - 1], w[i], w[i + 1], delta[i], blends[i], l, dev);
    stop[i] = k == CornerKind::stop;
    if (k != CornerKind::blend) continue;
    cut[i] = l;
    max_dev = std::max(max_dev, dev);
  }
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const Eigen::VectorXd d = w[i + 1] - w[i];
    const double n = d.norm();
    PathPiece line;
    line.dir = d / n;
    line.p = w[i] + cut[i] * line.dir;
    line.length = std::max(0.0, n - cut[i] - cut[i + 1]);
    line.stop_after = stop[i + 1];
    s += line.length;
    if (line.length > 0.0) pieces.push_back(std::move(line));
    else if (stop[i + 1] && !pieces.empty()) pieces.back().stop_after = true;
    if (i + 1 < m - 1 && cut[i + 1] > 0.0) {
      warc[i + 1] = s + 0.5 * blends[i + 1].length;
      s += blends[i + 1].length;
      pieces.push_back(std::move(blends[i + 1]));
    } else {
      warc[i + 1] = s;
    }
  }
  return max_dev;
}

/// Constraint alpha * u + beta * x in [-a, a] (one joint, one end of a stage).
struct StageConstraint {
  double alpha, beta, a;
};

/// The constraints of every stage, stored flat: stage k's are [first[k], first[k + 1]).
struct StageConstraints {
  std::vector<StageConstraint> all;   // every stage's constraints, stage after stage
  std::vector<std::size_t> first;     // index of each stage's first constraint (size K + 1)
  /// Constraints of stage k.
  [[nodiscard]] const StageConstraint* begin(std::size_t k) const noexcept { return all.data() + first[k]; }
  [[nodiscard]] const StageConstraint* end(std::size_t k) const noexcept { return all.data() + first[k + 1]; }
};

/// Feasible u interval for a given x under the constraints [cb, ce) and x + 2 delta u in [0, hi].
inline bool u_interval(const StageConstraint* cb, const StageConstraint* ce, double x, double delta, double hi, double& ulo,
                       double& uhi) noexcept {
  ulo = -x / (2.0 * delta);
  uhi = (hi - x) / (2.0 * delta);
  for (const StageConstraint* it = cb; it != ce; ++it) {
    const StageConstraint& c = *it;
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

/// The one-step set's upper end in closed form: the largest x in [0, x_cap] for which some u satisfies the
/// constraints [cb, ce) and 0 <= x + 2 delta u <= hi. Every constraint bounds u from below or above by a line in x,
/// so x is feasible iff each lower line lies below each upper line; each pair with a positive slope difference
/// caps x (Pham & Pham 2018 project the 2-variable LP; this is the same projection, exact). Returns a negative
/// value when the feasible set does not contain 0 (the caller then keeps 0, as the bisection did).
inline double max_controllable_x(const StageConstraint* cb, const StageConstraint* ce, double delta, double hi,
                                 double x_cap) noexcept {
  constexpr std::size_t max_lines = 64;
  double lp[max_lines], lq[max_lines], up[max_lines], uq[max_lines];  // u >= lp x + lq, u <= up x + uq
  std::size_t nl = 0, nu = 0;
  const double inv = 1.0 / (2.0 * delta);
  lp[nl] = -inv, lq[nl++] = 0.0;       // x_{k+1} >= 0
  up[nu] = -inv, uq[nu++] = hi * inv;  // x_{k+1} <= hi
  double x = x_cap;
  for (const StageConstraint* it = cb; it != ce; ++it) {
    const StageConstraint& c = *it;
    if (std::abs(c.alpha) < 1e-12) {  // no u: |beta x| <= a
      if (std::abs(c.beta) > 0.0) x = std::min(x, (c.a + 1e-12) / std::abs(c.beta));
      continue;
    }
    if (nl == max_lines || nu == max_lines) return -1.0;  // more joints than the buffers: the caller bisects
    const double slope = -c.beta / c.alpha, a = std::abs(c.a / c.alpha);
    lp[nl] = slope, lq[nl++] = -a;
    up[nu] = slope, uq[nu++] = a;
  }
  for (std::size_t i = 0; i < nl; ++i)
    for (std::size_t j = 0; j < nu; ++j) {
      const double d = lp[i] - up[j], rhs = uq[j] - lq[i];  // need d x <= rhs
      if (rhs < 0.0 && d <= 0.0) return -1.0;                // 0 is not feasible
      if (d > 0.0) x = std::min(x, rhs / d);
    }
  return x;
}

/// The TOPP-RA grid over the pieces: arc length per grid point, piece and local parameter per stage, and the
/// grid points where the path must be at rest.
struct TimeGrid {
  std::vector<double> s;                // arc length of grid point k
  std::vector<std::uint32_t> piece_of;  // piece of stage k (grid k -> k+1)
  std::vector<double> s_local;          // local parameter of grid point k within piece_of[k]
  std::vector<bool> stop_at;            // x must be 0 at grid point k
  [[nodiscard]] std::size_t stages() const noexcept { return s.size() - 1; }
};

/// Grid with piece boundaries as grid points, step `ds`, arcs refined to `max_turn` rad per stage.
inline TimeGrid make_grid(std::span<const PathPiece> pieces, double ds, double max_turn) {
  TimeGrid g;
  g.s.push_back(0.0);
  g.stop_at.push_back(true);
  double s0 = 0.0;
  for (std::uint32_t pi = 0; pi < pieces.size(); ++pi) {
    const PathPiece& pc = pieces[pi];
    double steps = std::max(1.0, std::ceil(pc.length / ds));
    if (pc.arc && max_turn > 0.0) steps = std::max(steps, std::ceil(pc.length / (pc.r * max_turn)));
    const auto n = static_cast<std::size_t>(steps);
    for (std::size_t j = 0; j < n; ++j) {
      g.piece_of.push_back(pi);
      g.s_local.push_back(pc.length * static_cast<double>(j) / static_cast<double>(n));
      g.s.push_back(s0 + pc.length * static_cast<double>(j + 1) / static_cast<double>(n));
      g.stop_at.push_back(false);
    }
    s0 += pc.length;
    if (pc.stop_after) g.stop_at.back() = true;
  }
  g.stop_at.back() = true;
  return g;
}

/// Per-stage constraints (both ends, on the stage's piece; joints that do not move on it are left out) and the
/// velocity / centripetal bounds x <= xmax.
inline void stage_constraints(std::span<const PathPiece> pieces, const TimeGrid& g, const Eigen::VectorXd& v,
                              const Eigen::VectorXd& a, StageConstraints& cons, std::vector<double>& xmax) {
  const std::size_t K = g.stages();
  const Eigen::Index n = v.size();
  constexpr double inf = std::numeric_limits<double>::infinity();
  cons.all.clear();
  cons.all.reserve(K * 2 * static_cast<std::size_t>(v.size()));
  cons.first.assign(1, 0);
  xmax.assign(K + 1, inf);
  Eigen::VectorXd q(n), dq(n), ddq(n), dq1(n), ddq1(n);
  auto vel_bound = [&](double d, double vi) { return std::abs(d) > 1e-12 ? (vi / std::abs(d)) * (vi / std::abs(d)) : inf; };
  for (std::size_t k = 0; k < K; ++k) {
    const auto& pc = pieces[g.piece_of[k]];
    const double delta = g.s[k + 1] - g.s[k];
    pc.eval(g.s_local[k], q, dq, ddq);
    pc.eval(g.s_local[k] + delta, q, dq1, ddq1);
    auto push = [&](double alpha, double beta, double ai) {
      if (std::abs(alpha) > 1e-15 || std::abs(beta) > 1e-15) cons.all.push_back({alpha, beta, ai});
    };
    for (Eigen::Index i = 0; i < n; ++i) {
      push(dq[i], ddq[i], a[i]);                            // at s_k: q' u + q'' x_k
      push(dq1[i] + 2.0 * delta * ddq1[i], ddq1[i], a[i]);  // at s_{k+1}: q' u + q'' (x_k + 2 delta u)
      // velocity: x <= (v / |q'|)^2 at both ends, and the centripetal bound x <= a / |q''| (u = 0 feasible)
      xmax[k] = std::min(xmax[k], vel_bound(dq[i], v[i]));
      xmax[k + 1] = std::min(xmax[k + 1], vel_bound(dq1[i], v[i]));
      if (std::abs(ddq[i]) > 1e-12) xmax[k] = std::min(xmax[k], a[i] / std::abs(ddq[i]));
      if (std::abs(ddq1[i]) > 1e-12) xmax[k + 1] = std::min(xmax[k + 1], a[i] / std::abs(ddq1[i]));
    }
    cons.first.push_back(cons.all.size());
  }
  for (std::size_t k = 0; k <= K; ++k)
    if (g.stop_at[k]) xmax[k] = 0.0;
}

/// TOPP-RA Alg. 1 then Alg. 2: controllable sets backwards, then the greedy forward pass; returns x_k = sdot^2
/// at the grid points and u_k per stage.
inline void topp_ra_passes(const TimeGrid& g, const StageConstraints& cons, const std::vector<double>& xmax,
                           std::vector<double>& x, std::vector<double>& u) {
  const std::size_t K = g.stages();
  std::vector<double> hi(K + 1, 0.0);
  for (std::size_t kk = K; kk-- > 0;) {
    const double delta = g.s[kk + 1] - g.s[kk];
    double ulo, uhi;
    double lo_x = 0.0, hi_x = std::isinf(xmax[kk]) ? 1e12 : xmax[kk];
    // closed form first (kept only when feasible after rounding), the bisection where it is not
    const double exact = max_controllable_x(cons.begin(kk), cons.end(kk), delta, hi[kk + 1], hi_x) * (1.0 - 1e-12);
    if (detail::u_interval(cons.begin(kk), cons.end(kk), hi_x, delta, hi[kk + 1], ulo, uhi)) {
      lo_x = hi_x;
    } else if (exact >= 0.0 && detail::u_interval(cons.begin(kk), cons.end(kk), exact, delta, hi[kk + 1], ulo, uhi)) {
      lo_x = exact;
    } else {
      for (int it = 0; it < 80 && hi_x - lo_x > 1e-10 * std::max(1e-3, hi_x); ++it) {
        const double mid = 0.5 * (lo_x + hi_x);
        if (detail::u_interval(cons.begin(kk), cons.end(kk), mid, delta, hi[kk + 1], ulo, uhi)) lo_x = mid;
        else hi_x = mid;
      }
    }
    hi[kk] = lo_x;
  }
  x.assign(K + 1, 0.0);
  u.assign(K, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const double delta = g.s[k + 1] - g.s[k];
    double ulo, uhi;
    const double xk = std::min(x[k], hi[k]);
    x[k] = xk;
    // numerically marginal: fall back to the most decelerating admissible choice
    if (!detail::u_interval(cons.begin(k), cons.end(k), xk, delta, hi[k + 1], ulo, uhi)) uhi = std::max(-xk / (2.0 * delta), ulo);
    x[k + 1] = std::clamp(xk + 2.0 * delta * uhi, 0.0, hi[k + 1]);
    u[k] = (x[k + 1] - xk) / (2.0 * delta);
  }
}

/// Validate the inputs of time_parameterize and return the waypoints without repeats, with the deviation at
/// each and each input waypoint's index among them.
template <class State>
std::vector<Eigen::VectorXd> checked_waypoints(const std::vector<State>& path, const State& vmax, const State& amax,
                                               const TimeParameterizationSettings& settings, std::vector<double>& dev,
                                               std::vector<std::size_t>& index_of) {
  using plankton::detail::throw_input_error;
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
  const bool per_corner = !settings.corner_deviations.empty();
  if (per_corner && settings.corner_deviations.size() != path.size())
    throw_input_error("plankton.motion.time.deviations", {"<time_parameterize>", 0, 0, "corner_deviations"},
                      "expected " + std::to_string(path.size()) + " corner deviations (one per waypoint), got " +
                          std::to_string(settings.corner_deviations.size()));
  std::vector<Eigen::VectorXd> w;
  dev.clear();
  index_of.assign(path.size(), 0);
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (path[k].size() != n || !path[k].allFinite())
      throw_input_error("plankton.motion.time.path", {"<time_parameterize>", 0, 0, "path[" + std::to_string(k) + "]"},
                        "waypoint has " + std::to_string(path[k].size()) + " finite values, expected " + std::to_string(n));
    const double d = per_corner ? settings.corner_deviations[k] : settings.max_deviation;
    Eigen::VectorXd q = path[k];
    if (w.empty() || (q - w.back()).norm() > 1e-12) {
      w.push_back(std::move(q));
      dev.push_back(d);
    } else {
      dev.back() = std::min(dev.back(), d);  // repeated waypoint: the stricter deviation
    }
    index_of[k] = w.size() - 1;
  }
  return w;
}

/// Sample the profile (x, u on grid g over `pieces`, which are pieces [p0, ...) of the path starting at arc length
/// s0) at the period, rounded up to whole periods (see the file comment), ending at rest at `last`. The first
/// sample is left out when `skip_first` (it is the previous part's last).
template <class State>
void sample_profile(std::span<const PathPiece> pieces, const TimeGrid& g, const std::vector<double>& x,
                    const std::vector<double>& u, const std::vector<double>& t, const Eigen::VectorXd& last,
                    std::uint32_t p0, double s0, bool skip_first, Trajectory<State>& traj) {
  const std::size_t K = g.stages();
  const Eigen::Index n = last.size();
  const double period = traj.period;
  const auto samples = static_cast<std::size_t>(std::ceil(t[K] / period - 1e-9));
  const double scale = samples > 0 ? (static_cast<double>(samples) * period) / t[K] : 1.0;  // >= 1
  traj.duration += static_cast<double>(samples) * period;
  Eigen::VectorXd q(n), dq(n), ddq(n);
  std::size_t k = 0;
  for (std::size_t j = skip_first ? 1 : 0; j < samples; ++j) {
    const double tj = static_cast<double>(j) * period / scale;  // time on the optimal profile
    while (k + 1 < K && t[k + 1] <= tj) ++k;
    const double tau = tj - t[k];
    const double sd0 = std::sqrt(x[k]);
    const double sl = std::clamp(sd0 * tau + 0.5 * u[k] * tau * tau, 0.0, g.s[k + 1] - g.s[k]);
    const double sdot = std::max(0.0, sd0 + u[k] * tau);
    const auto& pc = pieces[g.piece_of[k]];
    pc.eval(g.s_local[k] + sl, q, dq, ddq);
    traj.positions.push_back(q);
    traj.velocities.push_back(dq * (sdot / scale));
    traj.accelerations.push_back((ddq * (sdot * sdot) + dq * u[k]) / (scale * scale));
    traj.arc.push_back(s0 + g.s[k] + sl);
    traj.piece.push_back(p0 + g.piece_of[k]);
  }
  traj.positions.push_back(last);
  traj.velocities.push_back(State::Zero(n));
  traj.accelerations.push_back(State::Zero(n));
  traj.arc.push_back(s0 + g.s[K]);
  traj.piece.push_back(p0 + g.piece_of[K - 1]);
}

/// Time-parameterise pieces [p0, p1) of the path (rest to rest; they start at arc length s0) and append the
/// samples; false when the limits do not let the path move.
template <class State>
bool time_part(const std::vector<PathPiece>& all, std::uint32_t p0, std::uint32_t p1, double s0, const Eigen::VectorXd& last,
               const Eigen::VectorXd& v, const Eigen::VectorXd& a, double ds, const TimeParameterizationSettings& settings,
               Trajectory<State>& traj) {
  const std::span<const PathPiece> pieces(all.data() + p0, p1 - p0);
  const TimeGrid g = make_grid(pieces, ds, settings.max_arc_turn);
  const std::size_t K = g.stages();
  traj.grid_points += K + 1;
  StageConstraints cons;
  std::vector<double> xmax, x, u;
  stage_constraints(pieces, g, v, a, cons, xmax);
  topp_ra_passes(g, cons, xmax, x, u);
  // stage times (constant u per stage: delta = (sqrt(x_k) + sqrt(x_k+1)) / 2 * dt)
  std::vector<double> t(K + 1, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const double sd = std::sqrt(x[k]) + std::sqrt(x[k + 1]);
    if (!(sd > 0.0)) return false;  // cannot move (degenerate limits)
    t[k + 1] = t[k] + 2.0 * (g.s[k + 1] - g.s[k]) / sd;
  }
  traj.optimal_duration += t[K];
  sample_profile(pieces, g, x, u, t, last, p0, s0, !traj.positions.empty(), traj);
  return true;
}

}  // namespace detail

/// Points along the blend that `time_parameterize` puts at corner `b` (between the segments a -> b and b -> c)
/// with deviation `delta`, at most `step` apart along the arc, both ends included; empty when the corner is not
/// blended (collinear, a stop). For checking a blend before timing a path.
template <class State>
[[nodiscard]] std::vector<State> corner_blend(const State& a, const State& b, const State& c, double delta, double step) {
  detail::PathPiece arc;
  double l = 0.0, dev = 0.0;
  std::vector<State> out;
  if (detail::corner_blend_piece(a, b, c, delta, arc, l, dev) != detail::CornerKind::blend) return out;
  const auto n = static_cast<int>(std::max(1.0, std::ceil(arc.length / std::max(step, 1e-9))));
  Eigen::VectorXd q, dq, ddq;
  for (int k = 0; k <= n; ++k) {
    arc.eval(arc.length * k / n, q, dq, ddq);
    out.push_back(q);
  }
  return out;
}

/// Time-parameterise the piecewise-linear `path` under per-joint `vmax` and `amax` (see file comment).
/// @throws InputError `plankton.motion.time.limits` for non-positive/mismatched limits and
///         `plankton.motion.time.path` for an empty path or wrong-sized waypoints,
///         `plankton.motion.time.period` for a non-positive period, `plankton.motion.time.deviations` for a
///         `corner_deviations` list of the wrong size.
template <class State>
[[nodiscard]] Trajectory<State> time_parameterize(const std::vector<State>& path, const State& vmax, const State& amax,
                                                  const TimeParameterizationSettings& settings = {}) {
  Trajectory<State> traj;
  traj.period = settings.period;
  std::vector<double> dev;
  std::vector<std::size_t> index_of;
  const std::vector<Eigen::VectorXd> w = detail::checked_waypoints(path, vmax, amax, settings, dev, index_of);
  const Eigen::Index n = path.front().size();
  // velocity cap from the joint-step bound between samples
  Eigen::VectorXd v = vmax, a = amax;
  if (settings.max_joint_step > 0.0) v = v.cwiseMin(settings.max_joint_step / settings.period);
  if (w.size() < 2) {
    traj.positions.push_back(w.front());
    traj.velocities.push_back(State::Zero(n));
    traj.accelerations.push_back(State::Zero(n));
    traj.arc.push_back(0.0);
    traj.piece.push_back(0);
    traj.waypoint_arc.assign(path.size(), 0.0);
    traj.status = Status::solved;
    return traj;
  }
  std::vector<detail::PathPiece> pieces;
  std::vector<double> warc;
  traj.max_deviation = detail::build_pieces(w, dev, pieces, warc);
  for (const auto& p : pieces) traj.piece_is_blend.push_back(p.arc ? 1 : 0);
  for (std::size_t k = 0; k < path.size(); ++k) traj.waypoint_arc.push_back(warc[index_of[k]]);
  double total = 0.0;
  for (const auto& p : pieces) total += p.length;
  double ds = settings.grid_step > 0.0 ? settings.grid_step : total / 1000.0;
  ds = std::max(ds, total / static_cast<double>(std::max<std::size_t>(settings.max_grid_points, 2)));
  // the path stops where a corner is not blended: each part between stops is timed on its own, so that the stop
  // is a sample (consecutive samples never cut an unblended corner)
  std::uint32_t p0 = 0;
  double s0 = 0.0;
  for (std::uint32_t p = 0; p < pieces.size(); ++p) {
    if (!pieces[p].stop_after && p + 1 < pieces.size()) continue;
    Eigen::VectorXd end = w.back(), dq(n), ddq(n);
    if (p + 1 < pieces.size()) pieces[p].eval(pieces[p].length, end, dq, ddq);
    if (!detail::time_part(pieces, p0, p + 1, s0, end, v, a, ds, settings, traj)) {
      traj.status = Status::failed;
      return traj;
    }
    s0 = traj.arc.back();
    p0 = p + 1;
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
/// With `blends_only`, only what leaves the input polyline is checked: samples on a corner blend and every
/// pair of consecutive samples that are not on the same straight piece (the chord of a blend); the
/// straight pieces are parts of the input segments, which the caller has checked already. `begin`, `end`:
/// check only the samples j in [begin, end) (and the motions into them from j - 1), e.g. one part of a path
/// with its own checker; returns `end` when they are valid.
template <class Checker, class State>
[[nodiscard]] std::size_t first_invalid_sample(Checker& checker, const Trajectory<State>& traj, bool blends_only = false,
                                               std::size_t begin = 0, std::size_t end = static_cast<std::size_t>(-1)) {
  end = std::min(end, traj.positions.size());
  if (begin >= end) return end;
  if (begin == 0 && !blends_only && !checker.is_valid(traj.positions.front())) return 0;
  for (std::size_t j = std::max<std::size_t>(begin, 1); j < end; ++j) {
    if (blends_only && j < traj.piece.size() && traj.piece[j] == traj.piece[j - 1] && !traj.on_blend(j)) continue;
    if (!checker.is_motion_valid(traj.positions[j - 1], traj.positions[j])) return j;
  }
  return end;
}

}  // namespace plankton::motion
